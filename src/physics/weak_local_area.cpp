#include "memshell/physics/weak_local_area.h"

#include <cmath>

#include "memshell/core/error.h"

namespace memshell::physics {

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

WeakLocalAreaTerm::WeakLocalAreaTerm(double Ka,
                                     std::shared_ptr<const discretisation::NodePatches> patches,
                                     Eigen::VectorXd lambda)
    : Ka_(Ka), patches_(std::move(patches)), lambda_(std::move(lambda)) {
  if (!(Ka > 0)) throw InputError("local area modulus K_a must be positive");
  if (!patches_) throw Error("weak local area: no node patches");
  if (lambda_.size() == 0) lambda_ = Eigen::VectorXd::Zero(patches_->size());
  if (lambda_.size() != patches_->size())
    throw Error("weak local area: " + std::to_string(lambda_.size()) + " multipliers for " +
                std::to_string(patches_->size()) + " node patches");
}

namespace {

// Scratch of one member element's share of g_a (sizes follow the element).
struct MemberScratch {
  Eigen::MatrixXd T;                      // n x 2 nq: N_1, N_2 of point q at columns 2q, 2q + 1
  Eigen::Matrix<double, 3, Eigen::Dynamic> a, A;  // a_1, a_2 (current, reference) likewise
  Eigen::MatrixX3d x, X;                  // the element's control points
  Eigen::MatrixX3d G;                     // 2 nq x 3: c dj/da_alpha per point
  Eigen::MatrixXd Z;                      // 3n x 3 (2nq): Z^(cd) = T M^(cd), block (c, d)
  Eigen::MatrixXd H;                      // 3n x 3n: H^(cd) = Z^(cd) T^T, block (c, d)
};

// Adds member element b's share of g_a, m_a, dg_a and d2g_a. The derivatives are batched over
// the element's points as dense products with the tangent columns T of its basis:
//   dg = T G,   d2g^(cd) = T M^(cd) T^T,   M^(cd) = blockdiag_q (c_q d2j_q(3 alpha + c, 3 beta + d)),
// because faces at extraordinary vertices carry their rings' points (up to 3 depth + 1
// copies of the rule, quadrature.h) and a loop over control pairs per point made the weak
// local area the dearest term of a run. The local Hessian is mirrored from its upper
// triangle, so d2g stays exactly symmetric.
void add_member(const discretisation::ElementBasis& b, const std::vector<int>& rows,
                const Eigen::VectorXd& hats, const ElementState& e, double& g, double& m,
                Eigen::Ref<Eigen::VectorXd>* dg, Eigen::Ref<Eigen::MatrixXd>* d2g,
                MemberScratch& w) {
  const int n = static_cast<int>(rows.size());
  const int nq = b.quadrature_count();
  const int nt = 2 * nq;
  const Eigen::MatrixXd& V = b.values();
  w.T.resize(n, nt);
  for (int q = 0; q < nq; ++q) w.T.middleCols(2 * q, 2) = V.middleCols(6 * q + 1, 2);
  w.x.resize(n, 3);
  w.X.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    w.x.row(i) = e.x.row(rows[i]);
    w.X.row(i) = e.X.row(rows[i]);
  }
  w.a.noalias() = w.x.transpose() * w.T;
  w.A.noalias() = w.X.transpose() * w.T;
  const bool derivatives = dg || d2g;
  if (derivatives) w.G.setZero(nt, 3);
  if (d2g) w.Z.setZero(3 * n, 3 * nt);
  Eigen::Matrix<double, 6, 6> Hq;
  Eigen::Matrix<double, 3, 6> L;
  for (int q = 0; q < nq; ++q) {
    const double c = b.weights[q] * hats[q];
    if (c == 0.0) continue;
    const Eigen::Vector3d a1 = w.a.col(2 * q), a2 = w.a.col(2 * q + 1);
    const Eigen::Vector3d nu = a1.cross(a2);
    const double j = nu.norm();
    const double jref = w.A.col(2 * q).cross(w.A.col(2 * q + 1)).norm();
    g += c * (j - jref);
    m += c * jref;
    if (!derivatives) continue;
    const Eigen::Vector3d nn = nu / j;
    w.G.row(2 * q) = c * a2.cross(nn).transpose();      // dj/da_1
    w.G.row(2 * q + 1) = c * nn.cross(a1).transpose();  // dj/da_2
    if (!d2g) continue;
    L.leftCols<3>() = -cross_matrix(a2);
    L.rightCols<3>() = cross_matrix(a1);
    Hq.noalias() = (1.0 / j) * L.transpose() * (Eigen::Matrix3d::Identity() - nn * nn.transpose()) * L;
    const Eigen::Matrix3d N = cross_matrix(nn);
    Hq.block<3, 3>(0, 3) -= N;
    Hq.block<3, 3>(3, 0) += N;
    Hq *= c;
    const auto Tq = w.T.middleCols(2 * q, 2);
    for (int cc = 0; cc < 3; ++cc)
      for (int d = 0; d < 3; ++d) {
        Eigen::Matrix2d M;
        M << Hq(cc, d), Hq(cc, 3 + d), Hq(3 + cc, d), Hq(3 + cc, 3 + d);
        w.Z.block(cc * n, d * nt + 2 * q, n, 2).noalias() = Tq * M;
      }
  }
  if (dg) {
    const Eigen::MatrixX3d gl = w.T * w.G;
    for (int i = 0; i < n; ++i) (*dg).segment<3>(3 * rows[i]) += gl.row(i).transpose();
  }
  if (!d2g) return;
  w.H.resize(3 * n, 3 * n);
  for (int d = 0; d < 3; ++d)
    w.H.middleCols(d * n, n).noalias() = w.Z.middleCols(d * nt, nt) * w.T.transpose();
  for (int i = 0; i < n; ++i)
    for (int cc = 0; cc < 3; ++cc)
      for (int l = i; l < n; ++l)
        for (int d = (l == i ? cc : 0); d < 3; ++d) {
          const double v = w.H(cc * n + i, d * n + l);
          const int r = 3 * rows[i] + cc, s = 3 * rows[l] + d;
          (*d2g)(r, s) += v;
          if (r != s) (*d2g)(s, r) += v;
        }
}

}  // namespace

void WeakLocalAreaTerm::constraint(const ElementState& e, double& g, double& m,
                                   Eigen::Ref<Eigen::VectorXd>* dg,
                                   Eigen::Ref<Eigen::MatrixXd>* d2g) const {
  const discretisation::NodePatch& p = patches_->patches[static_cast<std::size_t>(e.element)];
  MEMSHELL_ASSERT(e.x.rows() == static_cast<Eigen::Index>(p.controls.size()),
                  "node patch with " << p.controls.size() << " controls, state " << e.x.rows());
  g = 0.0;
  m = 0.0;
  if (dg) dg->setZero();
  if (d2g) d2g->setZero();
  MemberScratch w;
  for (std::size_t k = 0; k < p.elements.size(); ++k)
    add_member(patches_->elements[static_cast<std::size_t>(p.elements[k])], p.rows[k], p.hats[k],
               e, g, m, dg, d2g, w);
}

void WeakLocalAreaTerm::evaluate(const ElementState& e, bool want_gradient, bool want_hessian,
                                 double& energy_out, Eigen::Ref<Eigen::VectorXd> g,
                                 Eigen::Ref<Eigen::MatrixXd> h) const {
  const int nd = static_cast<int>(3 * e.x.rows());
  Eigen::VectorXd dg_store = Eigen::VectorXd::Zero(want_gradient || want_hessian ? nd : 0);
  Eigen::Ref<Eigen::VectorXd> dg_ref(dg_store);
  double ga = 0.0, ma = 0.0;
  if (want_hessian) {
    Eigen::Ref<Eigen::MatrixXd> h_ref(h);
    constraint(e, ga, ma, &dg_ref, &h_ref);
  } else {
    constraint(e, ga, ma, want_gradient ? &dg_ref : nullptr, nullptr);
  }
  const double lam = lambda_[e.element];
  energy_out = lam * ga + 0.5 * Ka_ * ga * ga / ma;
  const double s = lam + Ka_ * ga / ma;  // dE/dg
  if (want_gradient) g = s * dg_store;
  if (want_hessian) {
    h *= s;
    h.noalias() += (Ka_ / ma) * dg_store * dg_store.transpose();
  }
}

double WeakLocalAreaTerm::energy(const ElementState& e) const {
  double E = 0.0;
  Eigen::VectorXd g0;
  Eigen::MatrixXd h0;
  evaluate(e, false, false, E, g0, h0);
  return E;
}

void WeakLocalAreaTerm::gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const {
  double E = 0.0;
  Eigen::MatrixXd h0;
  evaluate(e, true, false, E, g, h0);
}

void WeakLocalAreaTerm::hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const {
  double E = 0.0;
  Eigen::VectorXd g0;
  evaluate(e, false, true, E, g0, h);
}

double WeakLocalAreaTerm::update_multiplier(const ElementState& e) {
  double ga = 0.0, ma = 0.0;
  constraint(e, ga, ma, nullptr, nullptr);
  lambda_[e.element] += Ka_ * ga / ma;
  return std::abs(ga) / ma;
}

}  // namespace memshell::physics
