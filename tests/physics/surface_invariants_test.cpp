// The invariant fast path (surface_invariants.h) against the Dual<2, 15> reference through
// surface_point (the general formulation of bending and Gaussian): same energy,
// gradient and Hessian of the element to round-off, on random synthetic elements.

#include "memshell/physics/surface_invariants.h"

#include <gtest/gtest.h>

#include "memshell/discretisation/surface_point.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/gaussian.h"
#include "synthetic_element.h"

namespace memshell::physics {
namespace {

/// kB (H - H0)^2 da + kG K da through surface_point, Dual path only (no invariants).
struct SurfacePointDensity {
  double kB, H0, kG;
  static constexpr JetUse uses = JetUse::derivatives;
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext&) const {
    const discretisation::SurfacePoint<S> p = discretisation::surface_point(x);
    const S d = p.H - H0;
    return kB * (d * d * p.area_element) + kG * (p.K * p.area_element);
  }
};

TEST(SurfaceInvariants, FastPathMatchesSurfacePointDuals) {
  std::mt19937 rng(11);
  const double kB = 1.7, H0 = 0.4, kG = -0.9;
  const BendingTerm bending{QuadratureField(kB), QuadratureField(H0)};
  const GaussianTerm gaussian{kG};
  for (int trial = 0; trial < 4; ++trial) {
    const auto el = testing::make_element(rng, false);
    const Eigen::MatrixX3d X = el.points(testing::random_surface(rng));
    const Eigen::MatrixX3d x = el.points(testing::random_surface(rng));
    const ElementState s{el.basis, x, X, 0};
    const Eigen::Index m = 3 * x.rows();
    Eigen::VectorXd g_ref(m), g_b(m), g_k(m);
    Eigen::MatrixXd h_ref(m, m), h_b(m, m), h_k(m, m);
    Eigen::Ref<Eigen::VectorXd> gr(g_ref);
    Eigen::Ref<Eigen::MatrixXd> hr(h_ref);
    const double E_ref = integrate_pointwise(SurfacePointDensity{kB, H0, kG}, s, &gr, &hr);
    double E_b = 0.0, E_k = 0.0;
    bending.evaluate(s, true, true, E_b, g_b, h_b);
    gaussian.evaluate(s, true, true, E_k, g_k, h_k);
    const double scale_g = g_ref.cwiseAbs().maxCoeff(), scale_h = h_ref.cwiseAbs().maxCoeff();
    EXPECT_NEAR(E_b + E_k, E_ref, 1e-12 * std::abs(E_ref));
    EXPECT_LT((g_b + g_k - g_ref).cwiseAbs().maxCoeff(), 1e-11 * scale_g);
    EXPECT_LT((h_b + h_k - h_ref).cwiseAbs().maxCoeff(), 1e-11 * scale_h);
  }
}

TEST(SurfaceInvariants, SphereValues) {
  // On a sphere of radius R: H = +1/R and K da = da / R^2 from the invariants.
  const auto basis = testing::jet_basis();
  for (double R : {0.5, 3.0}) {
    const Eigen::MatrixX3d jet = testing::sphere_jet(R, 0.7, 0.3);
    const auto J = discretisation::make_jet<double>(jet, basis.at(0));
    const SurfaceInvariants<double> s = surface_invariants(J);
    const double det = s.det_metric();
    EXPECT_NEAR(s.mean_numerator() / (2.0 * det * std::sqrt(det)), 1.0 / R, 1e-13 / R);
    EXPECT_NEAR((s.b11 * s.b22 - s.b12 * s.b12) / (det * det), 1.0 / (R * R), 1e-13 / (R * R));
  }
}

}  // namespace
}  // namespace memshell::physics
