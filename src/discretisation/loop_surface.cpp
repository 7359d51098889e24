// LoopSurface: assembly of the discretisation and the limit-surface services.
#include "memshell/discretisation/loop_surface.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include <Eigen/SparseLU>

#include "memshell/core/error.h"
#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/mesh/connectivity.h"

namespace memshell::discretisation {
namespace {

using mesh::Connectivity;
using mesh::VertexId;

constexpr double ev_nudge = 1e-3;  // see vertex_curvatures()

Eigen::MatrixX3d to_matrix(const mesh::VertexData<Eigen::Vector3d>& p) {
  Eigen::MatrixX3d M(static_cast<Eigen::Index>(p.size()), 3);
  for (std::size_t i = 0; i < p.size(); ++i) M.row(i) = p.raw()[i].transpose();
  return M;
}

SurfacePoint<double> point_at(const Patch& patch, const Eigen::MatrixX3d& pts,
                              const Eigen::Vector2d& xi, Eigen::MatrixXd& scratch) {
  loop_basis(patch.valence, xi[0], xi[1], scratch);
  return surface_point(make_jet<double>(pts, scratch));
}

}  // namespace

FitMode parse_fit_mode(const std::string& name) {
  if (name == "interpolate") return FitMode::interpolate;
  if (name == "control") return FitMode::control;
  if (name == "quasi") return FitMode::quasi_interpolate;
  if (name == "normal") return FitMode::normal_interpolate;
  throw InputError("fit mode must be 'interpolate', 'control' or 'quasi', got '" + name + "'", "",
                   "--fit");
}

const char* to_string(FitMode mode) {
  switch (mode) {
    case FitMode::interpolate:
      return "interpolate";
    case FitMode::control:
      return "control";
    case FitMode::quasi_interpolate:
      return "quasi";
    case FitMode::normal_interpolate:
      return "normal";
  }
  return "?";
}

LoopSurface::~LoopSurface() = default;
LoopSurface::LoopSurface(LoopSurface&&) noexcept = default;
LoopSurface& LoopSurface::operator=(LoopSurface&&) noexcept = default;

LoopSurface::LoopSurface(const mesh::TriangleMesh& input, const LoopSurfaceOptions& options)
    : control_(std::make_unique<ControlMesh>(build_control_mesh(input, options.control))),
      rule_(triangle_rule(options.quadrature)),
      fit_(options.fit) {
  const ControlMesh& cm = *control_;
  conn_ = std::make_unique<Connectivity>(cm.mesh);
  for (std::size_t f = 0; f < cm.mesh.face_count(); ++f) {
    const mesh::FaceId fid = cm.mesh.face(f);
    if (cm.integrated[fid]) patches_.push_back(gather_patch(cm, *conn_, fid));
  }
  elements_ = build_element_bases(patches_, rule_, options.rings, tables_);
  if (!cm.closed) {
    boundary_ = build_boundary_bases(cm, *conn_, patches_, gauss_legendre(options.boundary_quadrature),
                                     tables_);
  }

  // Limit masks at the input vertices (control point i is input vertex i's image).
  const int n_in = static_cast<int>(cm.input_vertex_count);
  const int n_c = static_cast<int>(cm.mesh.vertex_count());
  std::vector<Eigen::Triplet<double>> tp, t1, t2;
  for (int i = 0; i < n_in; ++i) {
    const std::vector<VertexId> ring = conn_->one_ring(VertexId(i));
    if (ring.empty()) continue;  // isolated vertex: no limit point
    const int n = static_cast<int>(ring.size());
    const LimitMask m = loop_limit_mask(n);
    tp.emplace_back(i, i, m.position[0]);
    t1.emplace_back(i, i, m.tangent1[0]);
    t2.emplace_back(i, i, m.tangent2[0]);
    for (int k = 0; k < n; ++k) {
      tp.emplace_back(i, ring[k].value, m.position[1 + k]);
      t1.emplace_back(i, ring[k].value, m.tangent1[1 + k]);
      t2.emplace_back(i, ring[k].value, m.tangent2[1 + k]);
    }
  }
  L_.resize(n_in, n_c);
  T1_.resize(n_in, n_c);
  T2_.resize(n_in, n_c);
  L_.setFromTriplets(tp.begin(), tp.end());
  T1_.setFromTriplets(t1.begin(), t1.end());
  T2_.setFromTriplets(t2.begin(), t2.end());
  fit(input);
}

namespace {

/// Unit normals at the input vertices from the limit tangent masks T1, T2 (n_in x n_control)
/// applied to control points X (n_control x 3); a degenerate vertex gets the zero vector.
Eigen::MatrixX3d normals_from_tangent_masks(const Eigen::SparseMatrix<double>& T1,
                                            const Eigen::SparseMatrix<double>& T2,
                                            const Eigen::MatrixX3d& X) {
  const Eigen::MatrixX3d A = T1 * X, B = T2 * X;
  Eigen::MatrixX3d N(A.rows(), 3);
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    const Eigen::Vector3d n = A.row(i).transpose().cross(B.row(i).transpose());
    const double len = n.norm();
    N.row(i) = (len > 0 ? Eigen::Vector3d(n / len) : n).transpose();
  }
  return N;
}

/// Solves the (unsymmetric, hence SparseLU not CHOLMOD) fit system M x = b; MeshError
/// naming the mesh if M is singular.
template <class Rhs>
Rhs solve_fit_system(const Eigen::SparseMatrix<double>& M, const Rhs& b, const char* what,
                     const std::string& source) {
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.analyzePattern(M);
  lu.factorize(M);
  if (lu.info() != Eigen::Success) {
    throw MeshError(std::string(what) + " by limit masks is singular (" + lu.lastErrorMessage() +
                        "); try --fit control",
                    source);
  }
  return lu.solve(b);
}

}  // namespace

Eigen::MatrixX3d LoopSurface::normal_fit_correction(const mesh::TriangleMesh& input,
                                                    const Eigen::MatrixX3d& P) const {
  // Unknowns: t_i (Y_i = P_i + t_i n_i) at interior vertices, the full offset Y_i - P_i at
  // boundary vertices. Equations: n_i . (A Y - P)_i = 0 at interior vertices, (A Y - P)_i = 0
  // at boundary vertices (the limit rim passes through the rim vertices). Written as
  // Y = P + Q c and C (A Y - P) = 0, the square system is (C A3 Q) c = C (I - A3) P with
  // A3 = A (x) I_3 acting on the flattened (3 n_in) positions.
  const Eigen::SparseMatrix<double> A = L_ * control_->from_input;
  // The net normals: those of the control fit's limit surface (Y = P).
  const Eigen::MatrixX3d N = normals_from_tangent_masks(T1_, T2_, control_->from_input * P);
  const mesh::Connectivity conn(input);
  const int n = static_cast<int>(P.rows());
  std::vector<int> first(n + 1, 0);  // first unknown of vertex i
  std::vector<char> boundary(n, 0);
  for (int i = 0; i < n; ++i) {
    boundary[i] = conn.is_boundary_vertex(mesh::VertexId(i)) ? 1 : 0;
    first[i + 1] = first[i] + (boundary[i] ? 3 : 1);
  }
  // Row/column basis of vertex i: the normal, or the three axes.
  auto basis = [&](int i, int k) -> Eigen::Vector3d {
    return boundary[i] ? Eigen::Vector3d::Unit(k) : Eigen::Vector3d(N.row(i));
  };
  std::vector<Eigen::Triplet<double>> tb;
  for (int col = 0; col < A.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it) {
      const int i = static_cast<int>(it.row()), j = static_cast<int>(it.col());
      for (int a = 0; a < first[i + 1] - first[i]; ++a)
        for (int b = 0; b < first[j + 1] - first[j]; ++b)
          tb.emplace_back(first[i] + a, first[j] + b, it.value() * basis(i, a).dot(basis(j, b)));
    }
  }
  Eigen::SparseMatrix<double> B(first[n], first[n]);
  B.setFromTriplets(tb.begin(), tb.end());
  const Eigen::MatrixX3d R = P - A * P;
  Eigen::VectorXd rhs(first[n]);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < first[i + 1] - first[i]; ++a) rhs(first[i] + a) = basis(i, a).dot(R.row(i));
  const Eigen::VectorXd c = solve_fit_system(B, rhs, "normal interpolation", input.source);
  Eigen::MatrixX3d D = Eigen::MatrixX3d::Zero(n, 3);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < first[i + 1] - first[i]; ++a) D.row(i) += c(first[i] + a) * basis(i, a).transpose();
  return D;
}

void LoopSurface::fit(const mesh::TriangleMesh& input) {
  const Eigen::MatrixX3d P = to_matrix(input.positions);
  Eigen::MatrixX3d Y = P;
  if (fit_ == FitMode::interpolate) {
    const Eigen::SparseMatrix<double> A = L_ * control_->from_input;
    Y = solve_fit_system(A, P, "interpolation", input.source);
  } else if (fit_ == FitMode::normal_interpolate) {
    Y = P + normal_fit_correction(input, P);
  } else if (fit_ == FitMode::quasi_interpolate) {
    // One Richardson step Y = P + (P - A P) (loop_surface.h): residual (I - A)^2 P.
    const Eigen::SparseMatrix<double> A = L_ * control_->from_input;
    Y = 2.0 * P - A * P;
  }
  X_ = control_->from_input * Y;
  fit_residual_ = P.rows() > 0 ? (L_ * X_ - P).rowwise().norm().maxCoeff() : 0.0;
  double edge_sum = 0.0;
  for (const mesh::Face& f : input.faces) {
    for (int k = 0; k < 3; ++k) edge_sum += (input.positions[f[k]] - input.positions[f[(k + 1) % 3]]).norm();
  }
  const double mean_edge = input.face_count() > 0 ? edge_sum / (3.0 * input.face_count()) : 1.0;
  fit_amplification_ = P.rows() > 0 ? (Y - P).rowwise().norm().maxCoeff() / mean_edge : 0.0;
}

std::string fit_quality_warning(const LoopSurface& surface) {
  const double a = surface.fit_amplification();
  const double limit = surface.fit_mode() == FitMode::interpolate ? 0.3 : 1.0;
  if (!(a > limit)) return {};
  return std::string("the ") + to_string(surface.fit_mode()) + " fit moved control points by " +
         std::to_string(a) + " mean edge lengths (ill-conditioned on this mesh); " +
         (surface.fit_mode() == FitMode::interpolate ? "use the default fit \"normal\""
                                                      : "consider the fit \"control\"");
}

void LoopSurface::set_control_points(const Eigen::MatrixX3d& X) {
  if (X.rows() != X_.rows()) {
    throw Error("set_control_points: expected " + std::to_string(X_.rows()) + " rows, got " +
                std::to_string(X.rows()));
  }
  X_ = X;
}

Eigen::MatrixX3d LoopSurface::element_points(const ElementBasis& e) const {
  Eigen::MatrixX3d pts(static_cast<Eigen::Index>(e.controls.size()), 3);
  for (std::size_t i = 0; i < e.controls.size(); ++i) pts.row(i) = X_.row(e.controls[i].value);
  return pts;
}

Eigen::MatrixX3d LoopSurface::limit_positions() const { return L_ * X_; }

Eigen::MatrixX3d LoopSurface::limit_normals() const {
  return normals_from_tangent_masks(T1_, T2_, X_);
}

void LoopSurface::vertex_curvatures(Eigen::VectorXd& H, Eigen::VectorXd& K) const {
  const Eigen::Index n_in = static_cast<Eigen::Index>(control_->input_vertex_count);
  H.setZero(n_in);
  K.setZero(n_in);
  Eigen::VectorXi count = Eigen::VectorXi::Zero(n_in);
  Eigen::MatrixXd scratch;
  const Eigen::Vector2d centroid(1.0 / 3.0, 1.0 / 3.0);
  for (const Patch& p : patches_) {
    const Eigen::MatrixX3d pts = [&] {
      Eigen::MatrixX3d m(static_cast<Eigen::Index>(p.controls.size()), 3);
      for (std::size_t i = 0; i < p.controls.size(); ++i) m.row(i) = X_.row(p.controls[i].value);
      return m;
    }();
    const mesh::Face& F = control_->mesh.faces[p.face];
    for (int j = 0; j < 3; ++j) {
      const VertexId v = F[(p.rotation + j) % 3];
      if (v.value >= n_in) continue;
      Eigen::Vector2d xi = corner_parameter(j);
      if (j == 0 && p.valence != 6) xi = (1.0 - ev_nudge) * xi + ev_nudge * centroid;
      const SurfacePoint<double> sp = point_at(p, pts, xi, scratch);
      H[v.value] += sp.H;
      K[v.value] += sp.K;
      ++count[v.value];
    }
  }
  for (Eigen::Index i = 0; i < n_in; ++i) {
    if (count[i] > 0) {
      H[i] /= count[i];
      K[i] /= count[i];
    }
  }
}

LimitMesh LoopSurface::limit_mesh(int splits) const {
  if (splits < 1) throw InputError("limit mesh needs splits >= 1", "", "splits");
  LimitMesh out;
  std::map<std::vector<std::pair<int, int>>, int> index;  // welded node -> vertex
  std::vector<Eigen::Vector3d> pos, nrm;
  std::vector<double> hs, ks;
  Eigen::MatrixXd scratch;
  const Eigen::Vector2d centroid(1.0 / 3.0, 1.0 / 3.0);
  const int s = splits;
  std::vector<int> local((s + 1) * (s + 2) / 2);
  auto node = [s](int i, int j) { return j * (s + 1) - j * (j - 1) / 2 + i; };
  for (const Patch& p : patches_) {
    Eigen::MatrixX3d pts(static_cast<Eigen::Index>(p.controls.size()), 3);
    for (std::size_t i = 0; i < p.controls.size(); ++i) pts.row(i) = X_.row(p.controls[i].value);
    const mesh::Face& F = control_->mesh.faces[p.face];
    const VertexId c[3] = {F[p.rotation], F[(p.rotation + 1) % 3], F[(p.rotation + 2) % 3]};
    for (int j = 0; j <= s; ++j) {
      for (int i = 0; i + j <= s; ++i) {
        // Node key: the control-mesh vertices with their integer barycentric weights.
        std::vector<std::pair<int, int>> key;
        const int w[3] = {s - i - j, i, j};
        for (int k = 0; k < 3; ++k) {
          if (w[k] > 0) key.emplace_back(c[k].value, w[k]);
        }
        std::sort(key.begin(), key.end());
        auto [it, inserted] = index.try_emplace(key, static_cast<int>(pos.size()));
        local[node(i, j)] = it->second;
        if (!inserted) continue;
        Eigen::Vector2d xi(double(i) / s, double(j) / s);
        loop_basis(p.valence, xi[0], xi[1], scratch);
        const Eigen::Vector3d x = pts.transpose() * scratch.col(0);
        if (i == 0 && j == 0 && p.valence != 6) xi = ev_nudge * centroid;
        const SurfacePoint<double> sp = point_at(p, pts, xi, scratch);
        pos.push_back(x);
        nrm.push_back(sp.normal);
        hs.push_back(sp.H);
        ks.push_back(sp.K);
      }
    }
    const mesh::FaceId src = control_->source_face[p.face];
    for (int j = 0; j < s; ++j) {
      for (int i = 0; i + j < s; ++i) {
        out.mesh.faces.raw().push_back(
            {VertexId(local[node(i, j)]), VertexId(local[node(i + 1, j)]), VertexId(local[node(i, j + 1)])});
        out.source_face.raw().push_back(src);
        if (i + j + 1 < s) {
          out.mesh.faces.raw().push_back({VertexId(local[node(i + 1, j)]),
                                          VertexId(local[node(i + 1, j + 1)]),
                                          VertexId(local[node(i, j + 1)])});
          out.source_face.raw().push_back(src);
        }
      }
    }
  }
  const Eigen::Index nv = static_cast<Eigen::Index>(pos.size());
  out.mesh.positions = mesh::VertexData<Eigen::Vector3d>(pos.size());
  out.normals.resize(nv, 3);
  out.H.resize(nv);
  out.K.resize(nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    out.mesh.positions.raw()[v] = pos[v];
    out.normals.row(v) = nrm[v].transpose();
    out.H[v] = hs[v];
    out.K[v] = ks[v];
  }
  out.mesh.source = control_->mesh.source + " (limit surface)";
  return out;
}

}  // namespace memshell::discretisation
