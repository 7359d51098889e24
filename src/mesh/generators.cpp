// Mesh generators (see generators.h). Spheres and the torus are structured; the disk
// and annulus are built from concentric rings whose point counts are rounded from
// 2 pi r / h (so valences vary, as in an unstructured mesh), then relaxed by Laplacian
// smoothing and Delaunay flips until every angle is well above 25 degrees (graded meshes:
// above 20 degrees, with 4 rounds of 1/h-weighted smoothing; more rounds measured worse
// at the fixed rims, e.g. 24 rounds: 17-19 degrees at grading 0.25).

#include <Eigen/Geometry>

#include "memshell/mesh/generators.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/edge_flips.h"

namespace memshell::mesh {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double kMaxGrading = max_edge_length_grading;

// Builds a TriangleMesh from plain arrays.
TriangleMesh assemble(const std::vector<Eigen::Vector3d>& points,
                      const std::vector<std::array<int, 3>>& tris, std::string source) {
  TriangleMesh m;
  m.positions = VertexData<Eigen::Vector3d>(points.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < points.size(); ++i) m.positions[m.vertex(i)] = points[i];
  m.faces = FaceData<Face>(tris.size());
  for (std::size_t f = 0; f < tris.size(); ++f)
    m.faces[m.face(f)] = {VertexId(tris[f][0]), VertexId(tris[f][1]), VertexId(tris[f][2])};
  m.source = std::move(source);
  return m;
}

std::string describe(const std::string& name,
                     std::initializer_list<std::pair<const char*, double>> args) {
  std::ostringstream os;
  os << name << "(";
  bool first = true;
  for (const auto& [key, value] : args) {
    os << (first ? "" : ", ") << key << "=" << value;
    first = false;
  }
  os << ")";
  return os.str();
}

void require(bool ok, const std::string& what, const std::string& generator) {
  if (!ok) throw InputError(generator + ": " + what);
}

// A ring of points: vertex ids and their angles, increasing from phase.
struct Ring {
  std::vector<int> ids;
  std::vector<double> angles;  // unwrapped, angles[k] = phase + 2 pi k / n
};

Ring make_ring(std::vector<Eigen::Vector3d>& points, int n, double phase,
               const std::function<Eigen::Vector3d(double)>& place) {
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double angle = phase + 2 * pi * k / n;
    ring.ids.push_back(static_cast<int>(points.size()));
    ring.angles.push_back(angle);
    points.push_back(place(angle));
  }
  return ring;
}

// Triangulates the strip between rings a and b (both counter-clockwise in angle) by
// advancing, at each step, along the ring whose next point has the smaller angle.
// Triangles (a_j, b_i, b_i+1) and (a_j, b_i, a_j+1) face "a-to-b cross angle"; reverse
// them with flip (the tube, where a-to-b is +z and z x e_theta = -e_r).
void zip(const Ring& a, const Ring& b, bool flip, std::vector<std::array<int, 3>>& tris) {
  const int na = static_cast<int>(a.ids.size()), nb = static_cast<int>(b.ids.size());
  auto angle = [](const Ring& r, int k) {
    const int n = static_cast<int>(r.ids.size());
    return r.angles[k % n] + 2 * pi * (k / n);
  };
  auto id = [](const Ring& r, int k) { return r.ids[k % r.ids.size()]; };
  // Both rings start near angle 0 (phases lie in [0, 2 pi / n)), so a_0 b_0 is an edge.
  int i = 0, j = 0;
  while (i < nb || j < na) {
    const bool advance_a = (j < na) && (i >= nb || angle(a, j + 1) < angle(b, i + 1));
    std::array<int, 3> t = advance_a ? std::array<int, 3>{id(a, j), id(b, i), id(a, j + 1)}
                                     : std::array<int, 3>{id(a, j), id(b, i), id(b, i + 1)};
    if (flip) std::swap(t[1], t[2]);
    tris.push_back(t);
    (advance_a ? j : i)++;
  }
}

// Edge length that grows linearly in the radius, from h0 at r0 (centre or inner rim) to
// h1 at r1 (outer rim): h(r) = h0 + (h1 - h0) (r - r0) / (r1 - r0). Uniform when h1 == h0.
struct RadialGrading {
  double r0, r1, h0, h1;
  bool graded() const { return h1 != h0; }
  double slope() const { return (h1 - h0) / (r1 - r0); }
  double at(double r) const { return h0 + slope() * (r - r0); }

  // Ring radii r_0 = r0 < r_1 < ... < r_m = r1. Uniform: spacing sqrt(3)/2 h (strip
  // triangles near-equilateral with sides h). Graded: the spacing follows
  // dr/dk = sqrt(3)/2 h(r), whose solution for linear h makes h(r_k) grow geometrically,
  // h(r_k) = h0 rho^k, so r_k = r0 + (r1 - r0) (rho^k - 1) / (rho^m - 1) with
  // rho^m = h1/h0 and m = ln(h1/h0) / (sqrt(3)/2 slope) rounded.
  std::vector<double> ring_radii() const {
    const double c = std::sqrt(3.0) / 2;
    const double width = r1 - r0;
    std::vector<double> r;
    if (!graded()) {
      const int m = std::max(1, static_cast<int>(std::lround(width / (c * h0))));
      for (int k = 0; k <= m; ++k) r.push_back(r0 + width * k / m);
      return r;
    }
    const int m = std::max(1, static_cast<int>(std::lround(std::log(h1 / h0) / (c * slope()))));
    const double rho_m = h1 / h0;
    for (int k = 0; k <= m; ++k)
      r.push_back(k == m ? r1 : r0 + width * (std::pow(rho_m, double(k) / m) - 1) / (rho_m - 1));
    return r;
  }
};

// Moves interior vertices of a flat mesh towards the average of their neighbours and
// restores the Delaunay property, a few rounds: this evens out the rounding of ring sizes;
// boundary vertices stay on their circles. On a graded mesh the average is weighted by 1/h
// at the edge midpoints: at rest sum_j (x_j - x)/h_ij = 0, so neighbouring edges are in
// proportion to h (in 1D d_right/d_left = h_right/h_left), where uniform Laplacian
// smoothing would erase the grading. grading == nullptr: uniform weights.
void relax_planar(TriangleMesh& m, int rounds, const RadialGrading* grading,
                  bool keep_boundary_stars) {
  for (int round = 0; round < rounds; ++round) {
    delaunay_flips(m, 100, keep_boundary_stars);
    const Connectivity c(m);
    VertexData<Eigen::Vector3d> next = m.positions;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const VertexId vid = m.vertex(v);
      if (c.is_boundary_vertex(vid) || c.is_isolated(vid)) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weights = 0;
      for (VertexId w : c.one_ring(vid)) {
        const double r = (0.5 * (m.positions[vid] + m.positions[w])).head<2>().norm();
        const double weight =
            grading ? 1.0 / grading->at(std::clamp(r, grading->r0, grading->r1)) : 1.0;
        sum += weight * m.positions[w];
        weights += weight;
      }
      next[vid] = sum / weights;
    }
    m.positions = std::move(next);
  }
  delaunay_flips(m, 100, keep_boundary_stars);
}

// Checks the outer edge length of a graded disk/annulus (0: uniform) and returns it.
double outer_edge_length_of(double h, double outer_edge_length, double width,
                            const std::string& name) {
  require(outer_edge_length >= 0, "outer_edge_length must be >= 0 (0: uniform)", name);
  const double h1 = outer_edge_length == 0 ? h : outer_edge_length;
  require(h1 <= width, "outer_edge_length must be at most the width of the surface", name);
  // Faster growth distorts the triangles at the rims (generators.h).
  require(std::abs(h1 - h) <= kMaxGrading * width,
          "edge length grades too fast: |outer_edge_length - edge_length| must be <= " +
              std::to_string(kMaxGrading) + " x width",
          name);
  return h1;
}

}  // namespace

TriangleMesh icosphere(double radius, int level) {
  const std::string name = describe("icosphere", {{"radius", radius}, {"level", level}});
  require(radius > 0, "radius must be positive", name);
  require(level >= 0 && level <= 8, "level must be in 0..8", name);
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> p{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& x : p) x.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const int id = static_cast<int>(p.size());
      p.push_back((p[a] + p[b]).normalized());
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> g;
    g.reserve(4 * f.size());
    for (const auto& [a, b, c] : f) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      g.push_back({a, ab, ca});
      g.push_back({b, bc, ab});
      g.push_back({c, ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  // Outward orientation, independent of the orientation of the face table above.
  for (auto& tri : f) {
    const Eigen::Vector3d n = (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]);
    if (n.dot(p[tri[0]] + p[tri[1]] + p[tri[2]]) < 0) std::swap(tri[1], tri[2]);
  }
  for (auto& x : p) x *= radius;
  return assemble(p, f, name);
}

TriangleMesh cube_sphere(double radius, int n) {
  const std::string name = describe("cube_sphere", {{"radius", radius}, {"n", n}});
  require(radius > 0, "radius must be positive", name);
  require(n >= 1 && n <= 512, "n must be in 1..512", name);
  std::map<std::array<int, 3>, int> lattice;
  std::vector<Eigen::Vector3d> p;
  auto vertex = [&](const std::array<int, 3>& q) {
    auto it = lattice.find(q);
    if (it != lattice.end()) return it->second;
    Eigen::Vector3d x;
    // Equiangular map: equal angles subtended by grid lines, so cells are near-uniform.
    for (int d = 0; d < 3; ++d) x[d] = std::tan(pi / 4 * (2.0 * q[d] / n - 1.0));
    const int id = static_cast<int>(p.size());
    p.push_back(radius * x.normalized());
    lattice.emplace(q, id);
    return id;
  };
  std::vector<std::array<int, 3>> f;
  for (int d = 0; d < 3; ++d) {
    for (int side = 0; side < 2; ++side) {
      // (u, v, d) right-handed on the + side, so quads in (u, v) are outward; swapped on -.
      int u = (d + 1) % 3, v = (d + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          auto at = [&](int a, int b) {
            std::array<int, 3> q{};
            q[d] = side * n;
            q[u] = a;
            q[v] = b;
            return vertex(q);
          };
          const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), e = at(i, j + 1);
          // One face (-x) with the other diagonal: the cube corners then get valences
          // 3, 4 (x3), 5 (x3), 6, so Loop tests see n = 3, 4, 5 extraordinary vertices.
          if (!(d == 0 && side == 0)) {
            f.push_back({a, b, c});
            f.push_back({a, c, e});
          } else {
            f.push_back({a, b, e});
            f.push_back({b, c, e});
          }
        }
      }
    }
  }
  return assemble(p, f, name);
}

TriangleMesh disk(double radius, double target_edge_length, double outer_edge_length,
                  bool regular_rims) {
  const double h = target_edge_length;
  std::string name =
      outer_edge_length == 0
          ? describe("disk", {{"radius", radius}, {"target_edge_length", h}})
          : describe("disk", {{"radius", radius},
                              {"target_edge_length", h},
                              {"outer_edge_length", outer_edge_length}});
  if (regular_rims) name.insert(name.size() - 1, ", regular_rims");
  require(radius > 0, "radius must be positive", name);
  require(h > 0 && h <= radius, "target_edge_length must be in (0, radius]", name);
  require(radius / h <= 2000, "target_edge_length too small for the radius", name);
  const RadialGrading grading{0.0, radius, h, outer_edge_length_of(h, outer_edge_length, radius, name)};
  const std::vector<double> radii = grading.ring_radii();
  const int m = static_cast<int>(radii.size()) - 1;
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  std::vector<std::array<int, 3>> f;
  Ring previous;
  auto natural_count = [&](int k) {
    return std::max(k == 1 ? 5 : 6,
                    static_cast<int>(std::lround(2 * pi * radii[k] / grading.at(radii[k]))));
  };
  for (int k = 1; k <= m; ++k) {
    const double r = radii[k];
    // regular_rims: the ring inside the rim has the rim's count, so the rim strip is
    // regular and every rim vertex gets 3 faces (control valence 6).
    const int count = regular_rims && m >= 3 && k == m - 1 ? natural_count(m) : natural_count(k);
    // Stagger consecutive rings by half a spacing (as in a hexagonal lattice).
    const double phase = (k % 2) * pi / count;
    Ring ring = make_ring(p, count, phase, [r](double a) {
      return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0);
    });
    if (k == 1) {
      for (int i = 0; i < count; ++i) f.push_back({0, ring.ids[i], ring.ids[(i + 1) % count]});
    } else {
      zip(previous, ring, false, f);
    }
    previous = std::move(ring);
  }
  TriangleMesh mesh = assemble(p, f, name);
  relax_planar(mesh, grading.graded() ? 4 : 8, grading.graded() ? &grading : nullptr,
               regular_rims);
  mesh.named_loops.emplace_back("outer", VertexId(previous.ids.front()));
  return mesh;
}

TriangleMesh annulus(double inner, double outer, double target_edge_length,
                     double outer_edge_length, bool regular_rims) {
  const double h = target_edge_length;
  std::string name =
      outer_edge_length == 0
          ? describe("annulus", {{"inner", inner}, {"outer", outer}, {"target_edge_length", h}})
          : describe("annulus", {{"inner", inner},
                                 {"outer", outer},
                                 {"target_edge_length", h},
                                 {"outer_edge_length", outer_edge_length}});
  if (regular_rims) name.insert(name.size() - 1, ", regular_rims");
  require(inner > 0 && outer > inner, "radii must satisfy 0 < inner < outer", name);
  require(h > 0 && h <= outer - inner, "target_edge_length must be in (0, outer - inner]", name);
  require(outer / h <= 2000, "target_edge_length too small for the radius", name);
  const RadialGrading grading{inner, outer, h,
                              outer_edge_length_of(h, outer_edge_length, outer - inner, name)};
  const std::vector<double> radii = grading.ring_radii();
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  Ring previous, first;
  const std::size_t last = radii.size() - 1;
  auto natural_count = [&](std::size_t k) {
    return std::max(6, static_cast<int>(std::lround(2 * pi * radii[k] / grading.at(radii[k]))));
  };
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    // regular_rims: the rings next to the rims have the rims' counts (3 faces per rim vertex).
    int count = natural_count(k);
    if (regular_rims && last >= 3 && k == 1) count = natural_count(0);
    if (regular_rims && last >= 3 && k == last - 1) count = natural_count(last);
    const double phase = (k % 2) * pi / count;
    Ring ring = make_ring(p, count, phase, [r](double a) {
      return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0);
    });
    if (k == 0) first = ring;
    if (k > 0) zip(previous, ring, false, f);
    previous = std::move(ring);
  }
  TriangleMesh mesh = assemble(p, f, name);
  relax_planar(mesh, grading.graded() ? 4 : 8, grading.graded() ? &grading : nullptr,
               regular_rims);
  mesh.named_loops.emplace_back("inner", VertexId(first.ids.front()));
  mesh.named_loops.emplace_back("outer", VertexId(previous.ids.front()));
  return mesh;
}

TriangleMesh tube(double radius, double length, double target_edge_length) {
  const double h = target_edge_length;
  const std::string name =
      describe("tube", {{"radius", radius}, {"length", length}, {"target_edge_length", h}});
  require(radius > 0 && length > 0, "radius and length must be positive", name);
  require(h > 0, "target_edge_length must be positive", name);
  require(radius / h <= 2000 && length / h <= 20000, "target_edge_length too small", name);
  const int n = std::max(3, static_cast<int>(std::lround(2 * pi * radius / h)));
  const double chord = 2 * radius * std::sin(pi / n);
  const int m = std::max(1, static_cast<int>(std::lround(length / (std::sqrt(3.0) / 2 * chord))));
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> f;
  Ring previous, first;
  for (int k = 0; k <= m; ++k) {
    const double z = length * k / m;
    Ring ring = make_ring(p, n, (k % 2) * pi / n, [radius, z](double a) {
      return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z);
    });
    if (k == 0) first = ring;
    if (k > 0) zip(previous, ring, true, f);
    previous = std::move(ring);
  }
  TriangleMesh mesh = assemble(p, f, name);
  mesh.named_loops.emplace_back("bottom", VertexId(first.ids.front()));
  mesh.named_loops.emplace_back("top", VertexId(previous.ids.front()));
  return mesh;
}

TriangleMesh torus(double R, double r, int n_major, int n_minor) {
  const std::string name =
      describe("torus", {{"R", R}, {"r", r}, {"n_major", n_major}, {"n_minor", n_minor}});
  require(r > 0 && R > r, "radii must satisfy 0 < r < R", name);
  require(n_major >= 3 && n_minor >= 3 && n_major <= 4096 && n_minor <= 4096,
          "n_major and n_minor must be in 3..4096", name);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n_major; ++i) {
    const double theta = 2 * pi * i / n_major;
    for (int j = 0; j < n_minor; ++j) {
      const double phi = 2 * pi * j / n_minor;
      const double rho = R + r * std::cos(phi);
      p.emplace_back(rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi));
    }
  }
  auto id = [&](int i, int j) { return (i % n_major) * n_minor + (j % n_minor); };
  // e_theta x d/dphi = outward normal, so (i, j) -> (i+1, j) -> (i+1, j+1) is outward.
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < n_major; ++i) {
    for (int j = 0; j < n_minor; ++j) {
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return assemble(p, f, name);
}

}  // namespace memshell::mesh
