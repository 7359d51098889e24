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
  Eigen::Matrix<double, 6, 6> Hq;
  Eigen::Matrix<double, 3, 6> L;
  for (std::size_t k = 0; k < p.elements.size(); ++k) {
    const discretisation::ElementBasis& b =
        patches_->elements[static_cast<std::size_t>(p.elements[k])];
    const std::vector<int>& rows = p.rows[k];
    const int n = static_cast<int>(rows.size());
    for (int q = 0; q < b.quadrature_count(); ++q) {
      const double c = b.weights[q] * p.hats[k][q];
      if (c == 0.0) continue;
      Eigen::Vector3d a1 = Eigen::Vector3d::Zero(), a2 = a1, A1 = a1, A2 = a1;
      for (int i = 0; i < n; ++i) {
        const double b1 = b.values(i, 6 * q + 1), b2 = b.values(i, 6 * q + 2);
        a1 += b1 * e.x.row(rows[i]).transpose();
        a2 += b2 * e.x.row(rows[i]).transpose();
        A1 += b1 * e.X.row(rows[i]).transpose();
        A2 += b2 * e.X.row(rows[i]).transpose();
      }
      const Eigen::Vector3d nu = a1.cross(a2);
      const double j = nu.norm(), jref = A1.cross(A2).norm();
      g += c * (j - jref);
      m += c * jref;
      if (!dg && !d2g) continue;
      const Eigen::Vector3d nn = nu / j;
      const Eigen::Vector3d d1 = a2.cross(nn), d2 = nn.cross(a1);  // dj/da_1, dj/da_2
      if (dg)
        for (int i = 0; i < n; ++i)
          (*dg).segment<3>(3 * rows[i]) +=
              c * (b.values(i, 6 * q + 1) * d1 + b.values(i, 6 * q + 2) * d2);
      if (d2g) {
        L.leftCols<3>() = -cross_matrix(a2);
        L.rightCols<3>() = cross_matrix(a1);
        Hq.noalias() =
            (1.0 / j) * L.transpose() * (Eigen::Matrix3d::Identity() - nn * nn.transpose()) * L;
        const Eigen::Matrix3d N = cross_matrix(nn);
        Hq.block<3, 3>(0, 3) -= N;
        Hq.block<3, 3>(3, 0) += N;
        for (int i = 0; i < n; ++i) {
          const double bi1 = b.values(i, 6 * q + 1), bi2 = b.values(i, 6 * q + 2);
          for (int l = 0; l < n; ++l) {
            const double bl1 = b.values(l, 6 * q + 1), bl2 = b.values(l, 6 * q + 2);
            (*d2g).block<3, 3>(3 * rows[i], 3 * rows[l]) +=
                c * (bi1 * bl1 * Hq.block<3, 3>(0, 0) + bi1 * bl2 * Hq.block<3, 3>(0, 3) +
                     bi2 * bl1 * Hq.block<3, 3>(3, 0) + bi2 * bl2 * Hq.block<3, 3>(3, 3));
          }
        }
      }
    }
  }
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
