#include "memshell/physics/shear_stabilisation.h"

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

ShearStabilisationTerm::ShearStabilisationTerm(double mu, StabilisationMetric metric)
    : mu_(mu), metric_(metric) {}

void ShearStabilisationTerm::set_previous_configuration(
    const Eigen::Ref<const Eigen::MatrixX3d>& points) {
  if (points.rows() == 0) throw Error("shear_stabilisation: empty previous configuration");
  previous_ = points;
}

template <class S>
S ShearStabilisationTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return invariant_density(surface_invariants(x), c);
}

template <class S>
S ShearStabilisationTerm::invariant_density(const SurfaceInvariants<S>& s,
                                            const PointContext& c) const {
  // Reference tangents: from X, or gathered from the previous configuration through the
  // element's control ids (no copy of the element's points: kernels allocate nothing).
  Eigen::Vector3d A1, A2;
  if (metric_ == StabilisationMetric::reference || previous_.rows() == 0) {
    A1 = c.X.a1;
    A2 = c.X.a2;
  } else {
    A1.setZero();
    A2.setZero();
    const auto& ids = c.state.basis.controls;
    MEMSHELL_ASSERT(ids.size() == static_cast<std::size_t>(c.basis.rows()), "controls / basis rows");
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const Eigen::Vector3d p = previous_.row(static_cast<Eigen::Index>(ids[i].index())).transpose();
      A1 += c.basis(static_cast<Eigen::Index>(i), 1) * p;
      A2 += c.basis(static_cast<Eigen::Index>(i), 2) * p;
    }
  }
  const double A11 = A1.dot(A1), A12 = A1.dot(A2), A22 = A2.dot(A2);
  const double detA = A11 * A22 - A12 * A12;
  // I1 = A^ab a_ab with A^-1 = [A22 -A12; -A12 A11] / det A.
  const S I1 = (A22 * s.g11 - 2.0 * A12 * s.g12 + A11 * s.g22) * (1.0 / detA);
  const S deta = s.det_metric();
  using std::sqrt;
  const double dA = std::sqrt(detA);
  const S J = sqrt(deta) * (1.0 / dA);
  return (0.5 * mu_ * dA) * (I1 / J - 2.0);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(ShearStabilisationTerm);
MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(ShearStabilisationTerm);

}  // namespace memshell::physics
