#include "memshell/assembly/mesh_gauge.h"

#include <algorithm>
#include <string>

#include <Eigen/Geometry>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/physics/tangential_umbrella.h"

namespace memshell::assembly {

namespace {

/// An orthonormal pair of directions perpendicular to the unit vector n: the coordinate
/// axis least aligned with n, projected, and n times it.
Eigen::Matrix<double, 3, 2> tangent_frame(const Eigen::Vector3d& n) {
  int axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  Eigen::Vector3d t1 = Eigen::Vector3d::Unit(axis);
  t1 = (t1 - n * n.dot(t1)).normalized();
  Eigen::Matrix<double, 3, 2> t;
  t.col(0) = t1;
  t.col(1) = n.cross(t1);
  return t;
}

}  // namespace

namespace {
Eigen::MatrixX3d fan_points(const Eigen::MatrixX3d& x, int centre, const std::vector<int>& fan) {
  Eigen::MatrixX3d p(fan.size() + 1, 3);
  p.row(0) = x.row(centre);
  for (std::size_t j = 0; j < fan.size(); ++j) p.row(j + 1) = x.row(fan[j]);
  return p;
}
}  // namespace

MeshGauge::MeshGauge(const discretisation::ControlMesh& control, const Assembler& assembler,
                     const Eigen::MatrixX3d& reference, GaugeWeights weights)
    : assembler_(assembler) {
  const mesh::Connectivity conn(control.mesh);
  const int n_control = static_cast<int>(conn.vertex_count());
  MEMSHELL_ASSERT(n_control == assembler.control_count(), "control mesh and assembler differ");
  auto has_free = [&](int v) {
    for (int c = 0; c < 3; ++c)
      if (assembler.free_index(3 * v + c) >= 0) return true;
    return false;
  };
  auto integrated = [&](mesh::FaceId f) { return f.valid() && control.integrated[f] != 0; };
  for (int v = 0; v < n_control; ++v) {
    const mesh::VertexId id(v);
    if (conn.is_isolated(id)) continue;
    const std::vector<mesh::VertexId> ring = conn.one_ring(id);
    Stencil s;
    s.centre = v;
    if (!control.closed) {
      if (!has_free(v)) continue;  // held by a boundary condition
      if (conn.is_boundary_vertex(id)) {
        // The ghost layer's outer edge: its loop neighbours are the ring's ends.
        s.loop = true;
        s.fan = {ring.back().value, ring.front().value};
      } else {
        int n_real = 0;
        for (const mesh::FaceId f : conn.faces_around(id)) n_real += integrated(f);
        if (control.ghost[id] || n_real == 0) continue;
        if (n_real < static_cast<int>(ring.size())) {
          // A rim point: its loop neighbours are the real points across a rim edge (one
          // integrated face and one ghost face).
          s.loop = true;
          for (const mesh::VertexId w : ring) {
            const mesh::HalfedgeId h = conn.find_halfedge(id, w);
            if (!control.ghost[w] && integrated(conn.face(h)) != integrated(conn.opposite_face(h)))
              s.fan.push_back(w.value);
          }
          if (s.fan.size() != 2) continue;  // not a simple rim here: leave it to the energy
        }
      }
    }
    if (!s.loop) {
      for (const mesh::VertexId w : ring) s.fan.push_back(w.value);
      const int k = static_cast<int>(s.fan.size());
      if (k > physics::kMaxUmbrellaValence)
        throw InputError("control point " + std::to_string(v) + " has valence " +
                         std::to_string(k) + "; the mesh gauge takes at most " +
                         std::to_string(physics::kMaxUmbrellaValence));
    }
    s.rows = s.loop ? 1 : 2;
    if (s.loop) {
      // A loop point that does not lie between its neighbours (a corner of the ghost
      // layer) is left to the energy.
      try {
        s.weights = physics::loop_spacing_weights(fan_points(reference, v, s.fan));
      } catch (const Error&) {
        continue;
      }
    }
    try {
      if (!s.loop && weights == GaugeWeights::reference)
        s.weights = physics::mean_value_weights(fan_points(reference, v, s.fan));
    } catch (const Error&) {
      throw InputError("control point " + std::to_string(v) +
                       ": its neighbours do not surround it in the start (a folded or "
                       "inverted fan), so the mesh gauge cannot place it");
    }
    add_stencil(std::move(s));
  }
  frames_.assign(stencils_.size(), Eigen::Matrix<double, 3, 2>::Identity());
  const SparsePattern& k = assembler.pattern();
  extended_.size = k.size + rows();
  extended_.column_starts = k.column_starts;
  extended_.row_indices = k.row_indices;
  for (const Stencil& s : stencils_)
    for (int r = 0; r < s.rows; ++r) {
      for (const int a : s.order) extended_.row_indices.push_back(s.free[a]);
      extended_.row_indices.push_back(static_cast<int>(extended_.column_starts.size()) - 1);
      extended_.column_starts.push_back(static_cast<int>(extended_.row_indices.size()));
    }
}

bool MeshGauge::add_stencil(Stencil s) {
  const int k = static_cast<int>(s.fan.size());
  s.free.resize(3 * (k + 1));
  for (int j = 0; j <= k; ++j) {
    const int cp = j == 0 ? s.centre : s.fan[j - 1];
    for (int c = 0; c < 3; ++c) s.free[3 * j + c] = assembler_.free_index(3 * cp + c);
  }
  for (int a = 0; a < 3 * (k + 1); ++a)
    if (s.free[a] >= 0) s.order.push_back(a);
  if (s.order.empty()) return false;
  std::sort(s.order.begin(), s.order.end(), [&](int a, int b) { return s.free[a] < s.free[b]; });
  const SparsePattern& p = assembler_.pattern();
  const int m = static_cast<int>(s.order.size());
  s.hessian_slots.reserve(m * (m + 1) / 2);
  for (int i = 0; i < m; ++i)
    for (int j = i; j < m; ++j) {
      const int slot = p.find(s.free[s.order[i]], s.free[s.order[j]]);
      if (slot < 0) {
        // A fan's points share a Loop element; a loop's may not (the ghost layer's edge).
        MEMSHELL_ASSERT(s.loop, "mesh gauge: a fan coupling outside the Hessian pattern");
        return false;
      }
      s.hessian_slots.push_back(slot);
    }
  s.jacobian_start = static_cast<int>(jacobian_free_.size());
  for (int r = 0; r < s.rows; ++r)
    for (const int a : s.order) jacobian_free_.push_back(s.free[a]);
  s.row_start = rows_;
  rows_ += s.rows;
  stencils_.push_back(std::move(s));
  return true;
}

void MeshGauge::extended_values(const Eigen::VectorXd& hessian, const Eigen::VectorXd& jacobian,
                                Eigen::VectorXd& out) const {
  const int nk = static_cast<int>(hessian.size());
  out.resize(extended_.nonzeros());
  out.head(nk) = hessian;
  // The rows' diagonal: -delta instead of 0 (header comment of extended_values).
  const double delta =
      jacobian.size() > 0 ? kRowRegularisation * jacobian.cwiseAbs().mean() : 0.0;
  int e = nk;
  for (const Stencil& s : stencils_) {
    const int m = static_cast<int>(s.order.size());
    for (int row = 0; row < s.rows; ++row) {
      out.segment(e, m) = jacobian.segment(s.jacobian_start + row * m, m);
      e += m;
      out[e++] = -delta;
    }
  }
}

std::vector<int> MeshGauge::extended_groups() const {
  const int n = assembler_.free_dof_count();
  std::vector<int> g(n + rows());
  for (int f = 0; f < n; ++f) g[f] = assembler_.free_dof(f) / 3;
  for (const Stencil& s : stencils_)
    for (int r = 0; r < s.rows; ++r) g[n + s.row_start + r] = s.centre;
  return g;
}

void MeshGauge::set_frames(const Eigen::MatrixX3d& x, Eigen::VectorXd& eta) {
  const bool carry = eta.size() == rows();
  for (std::size_t i = 0; i < stencils_.size(); ++i) {
    const Stencil& s = stencils_[i];
    if (s.loop) continue;  // its direction is its own: nothing to choose
    const Eigen::Vector3d n =
        physics::fan_area_vector(fan_points(x, s.centre, s.fan), true).normalized();
    const Eigen::Matrix<double, 3, 2> t = tangent_frame(n);
    if (carry) {
      const Eigen::Vector3d force = frames_[i] * eta.segment<2>(s.row_start);
      eta.segment<2>(s.row_start) = t.transpose() * force;
    }
    frames_[i] = t;
  }
  if (!carry) eta = Eigen::VectorXd::Zero(rows());
}

void MeshGauge::evaluate(const Eigen::MatrixX3d& x, double kappa, Eigen::VectorXd& c,
                         Eigen::VectorXd* jacobian, const Eigen::VectorXd* eta,
                         Eigen::VectorXd* hessian) const {
  c.resize(rows());
  if (jacobian) jacobian->resize(jacobian_size());
  physics::UmbrellaGradient g;
  physics::UmbrellaHessian h;
  Eigen::Matrix<double, 9, 1> lg;
  Eigen::Matrix<double, 9, 9> lh;
  for (std::size_t i = 0; i < stencils_.size(); ++i) {
    const Stencil& s = stencils_[i];
    const Eigen::MatrixX3d p = fan_points(x, s.centre, s.fan);
    const int m = static_cast<int>(s.order.size());
    const bool want_h = hessian && eta && (*eta)[s.row_start] != 0.0;
    if (s.loop) {
      const Eigen::Vector2d w(s.weights[0], s.weights[1]);
      c[s.row_start] = kappa * physics::loop_spacing(p, w, jacobian ? &lg : nullptr,
                                                     want_h ? &lh : nullptr);
      if (jacobian)
        for (int a = 0; a < m; ++a) (*jacobian)[s.jacobian_start + a] = kappa * lg[s.order[a]];
      if (want_h) {
        const double e_k = kappa * (*eta)[s.row_start];
        int e = 0;
        for (int a = 0; a < m; ++a)
          for (int b = a; b < m; ++b, ++e)
            (*hessian)[s.hessian_slots[e]] += e_k * lh(s.order[a], s.order[b]);
      }
      continue;
    }
    for (int r = 0; r < 2; ++r) {
      const Eigen::Vector3d w = frames_[i].col(r);
      c[s.row_start + r] = kappa * physics::weighted_tangential_umbrella(
                                       p, true, w, jacobian ? &g : nullptr, nullptr, s.weights);
      if (jacobian)
        for (int a = 0; a < m; ++a) (*jacobian)[s.jacobian_start + r * m + a] = kappa * g[s.order[a]];
    }
    if (hessian && eta) {
      const Eigen::Vector3d zeta = kappa * (frames_[i] * eta->segment<2>(s.row_start));
      if (zeta.squaredNorm() == 0.0) continue;
      physics::weighted_tangential_umbrella(p, true, zeta, nullptr, &h, s.weights);
      int e = 0;
      for (int a = 0; a < m; ++a)
        for (int b = a; b < m; ++b, ++e) (*hessian)[s.hessian_slots[e]] += h(s.order[a], s.order[b]);
    }
  }
}

void MeshGauge::add_transpose_product(const Eigen::VectorXd& jacobian, const Eigen::VectorXd& eta,
                                      Eigen::Ref<Eigen::VectorXd> r) const {
  for (const Stencil& s : stencils_) {
    const int m = static_cast<int>(s.order.size());
    for (int row = 0; row < s.rows; ++row) {
      const double e = eta[s.row_start + row];
      for (int a = 0; a < m; ++a)
        r[jacobian_free_[s.jacobian_start + row * m + a]] += e * jacobian[s.jacobian_start + row * m + a];
    }
  }
}

}  // namespace memshell::assembly
