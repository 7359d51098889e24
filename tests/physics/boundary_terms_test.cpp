// FD and value checks of the rim terms: position and slope penalty.
#include <gtest/gtest.h>

#include <memory>

#include "memshell/physics/position_penalty.h"
#include "memshell/physics/slope_penalty.h"
#include "rim_length.h"
#include "synthetic_element.h"

namespace memshell::physics {
namespace {

using testing::worst_fd;

// Monomial coefficients of the flat plane x = (a xi1, b xi2 + c xi2 ... ): helper.
Eigen::Matrix<double, 12, 3> plane(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                   const Eigen::Vector3d& x0 = Eigen::Vector3d::Zero()) {
  Eigen::Matrix<double, 12, 3> C = Eigen::Matrix<double, 12, 3>::Zero();
  C.row(0) = x0.transpose();
  C.row(1) = a1.transpose();
  C.row(2) = a2.transpose();
  return C;
}

TEST(PositionPenaltyTerm, DerivativesOnRimAndSurface) {
  const auto rim = worst_fd(
      "position_penalty (rim, mask xz)",
      [] {
        return std::make_unique<PositionPenaltyTerm>(QuadratureField(100.0), Domain::boundary,
                                                     Eigen::Vector3d(1, 0, 1));
      },
      true, 45);
  MEMSHELL_EXPECT_FD_OK(rim);
  const auto patch = worst_fd(
      "position_penalty (surface, fixed point)",
      [] {
        return std::make_unique<PositionPenaltyTerm>(QuadratureField(10.0), Domain::surface,
                                                     Eigen::Vector3d::Ones(), false,
                                                     Eigen::Vector3d(0, 0, 3));
      },
      false, 46);
  MEMSHELL_EXPECT_FD_OK(patch);
}

TEST(PositionPenaltyTerm, ZeroAtTargetAndMaskedComponentsFree) {
  std::mt19937 rng(47);
  const auto el = testing::make_element(rng, true);
  const Eigen::MatrixX3d X = el.points(testing::random_surface(rng));
  PositionPenaltyTerm pin(QuadratureField(50.0), Domain::boundary, Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(pin.energy(ElementState{el.basis, X, X, 0}), 0.0, 1e-20);
  // sliding in x, y costs nothing; lifting by dz costs k/2 dz^2 * length
  const Eigen::MatrixX3d slid = X.rowwise() + Eigen::RowVector3d(0.3, -0.2, 0.0);
  EXPECT_NEAR(pin.energy(ElementState{el.basis, slid, X, 0}), 0.0, 1e-20);
  const double length = testing::RimLength().energy(ElementState{el.basis, X, X, 0});
  const Eigen::MatrixX3d lifted = X.rowwise() + Eigen::RowVector3d(0, 0, 0.1);
  EXPECT_NEAR(pin.energy(ElementState{el.basis, lifted, X, 0}), 0.5 * 50 * 0.01 * length, 1e-12);
  pin.set_offset(Eigen::Vector3d(0, 0, 0.1));  // displacement control
  EXPECT_NEAR(pin.energy(ElementState{el.basis, lifted, X, 0}), 0.0, 1e-20);
}

TEST(SlopePenaltyTerm, DerivativesBothTargets) {
  const auto clamp = worst_fd(
      "slope_penalty (reference normal)",
      [] { return std::make_unique<SlopePenaltyTerm>(20.0, SlopeTarget::reference_normal); }, true, 48);
  MEMSHELL_EXPECT_FD_OK(clamp);
  const auto angle = worst_fd(
      "slope_penalty (angle 0.4 to plane)",
      [] {
        return std::make_unique<SlopePenaltyTerm>(20.0, SlopeTarget::angle,
                                                  Eigen::Vector3d(0.1, 0.2, 1.0), 0.4);
      },
      true, 49);
  MEMSHELL_EXPECT_FD_OK(angle);
}

TEST(SlopePenaltyTerm, AngleConvention) {
  // Rim xi2 = 0 along +x, surface on xi2 > 0 (its left); outward across the rim is -y.
  // The surface z = -tan(phi) y rises along e = z going outward: angle phi.
  std::mt19937 rng(50);
  const auto el = testing::make_element(rng, true);
  const double phi = 0.6;
  const Eigen::MatrixX3d x = el.points(plane({1, 0, 0}, {0, 1, -std::tan(phi)}));
  const ElementState s{el.basis, x, x, 0};
  EXPECT_NEAR(SlopePenaltyTerm(5.0, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), phi).energy(s), 0.0, 1e-24);
  EXPECT_GT(SlopePenaltyTerm(5.0, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), -phi).energy(s), 1e-3);
  EXPECT_GT(SlopePenaltyTerm(5.0, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), 0.0).energy(s), 1e-3);
  // the angle target is invariant under rotating the whole rim about e
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::MatrixX3d xr = x * Rz.transpose();
  EXPECT_NEAR(SlopePenaltyTerm(5.0, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), phi)
                  .energy(ElementState{el.basis, xr, x, 0}),
              0.0, 1e-24);
  // clamped: zero at the reference, |n - N|^2 = 2 - 2 cos(tilt) after tilting the surface
  const SlopePenaltyTerm clamp(5.0, SlopeTarget::reference_normal);
  EXPECT_NEAR(clamp.energy(s), 0.0, 1e-24);
  const Eigen::MatrixX3d flat = el.points(plane({1, 0, 0}, {0, 1, 0}));
  EXPECT_NEAR(clamp.energy(ElementState{el.basis, x, flat, 0}), 0.5 * 5.0 * (2 - 2 * std::cos(phi)), 1e-12);
}

// A per-point multiplier field of two boundary edges (3 points, `per_point` values each)
// with random values: the terms are evaluated on element 1, so the test also checks the
// indexing.
QuadratureField random_rim_multipliers(unsigned seed, double scale, int per_point) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<std::vector<double>> v(2, std::vector<double>(3 * per_point));
  for (auto& e : v)
    for (auto& x : e) x = u(rng);
  return QuadratureField::from_values(v);
}

TEST(SlopePenaltyTerm, AugmentedLagrangianDerivatives) {
  for (auto target : {SlopeTarget::reference_normal, SlopeTarget::angle}) {
    const auto err = worst_fd(
        target == SlopeTarget::angle ? "slope_penalty + multipliers (angle)"
                                     : "slope_penalty + multipliers (reference normal)",
        [&] {
          auto t = std::make_unique<SlopePenaltyTerm>(20.0, target, Eigen::Vector3d(0.1, 0.2, 1.0), 0.4);
          t->set_multipliers(random_rim_multipliers(60, 5.0, 1));
          return t;
        },
        true, 61, 3, 1.0, 1);
    MEMSHELL_EXPECT_FD_OK(err);
  }
}

TEST(PositionPenaltyTerm, AugmentedLagrangianDerivatives) {
  const auto err = worst_fd(
      "position_penalty + multipliers (mask xz)",
      [] {
        auto t = std::make_unique<PositionPenaltyTerm>(QuadratureField(100.0), Domain::boundary,
                                                       Eigen::Vector3d(1, 0, 1));
        t->set_multipliers(random_rim_multipliers(62, 3.0, 3));
        return t;
      },
      true, 63, 3, 1.0, 1);
  MEMSHELL_EXPECT_FD_OK(err);
}

TEST(SlopePenaltyTerm, UzawaUpdateAddsPenaltyTimesEdgeMismatch) {
  // Rim along +x, surface z = -tan(phi) y tilted by phi against a flat target (n* = z):
  // n = (0, sin phi, cos phi), b* = unit(x cross z) = -y, so the slope mismatch is
  // s = -sin(phi) at every point and |n - n*|^2 = 2 - 2 cos(phi).
  std::mt19937 rng(64);
  const auto el = testing::make_element(rng, true);
  const double phi = 0.3, k = 7.0;
  const Eigen::MatrixX3d x = el.points(plane({1, 0, 0}, {0, 1, -std::tan(phi)}));
  const ElementState s{el.basis, x, x, 1};
  const double length = testing::RimLength().energy(s);
  SlopePenaltyTerm t(k, SlopeTarget::angle, Eigen::Vector3d::UnitZ(), 0.0);
  EXPECT_THROW(t.update_multipliers(s), Error);
  const double plain = t.energy(s);
  EXPECT_NEAR(plain, 0.5 * k * (2 - 2 * std::cos(phi)) * length, 1e-12);
  EXPECT_NEAR(t.edge_mismatch(s), -std::sin(phi), 1e-12);
  EXPECT_NEAR(t.point_mismatch(s), 2 * std::sin(phi / 2), 1e-12);
  t.set_multipliers(QuadratureField(std::vector<int>{3, 3}, 0.0));
  EXPECT_NEAR(t.energy(s), plain, 1e-14);  // l = 0: the plain penalty
  EXPECT_NEAR(t.update_multipliers(s), std::sin(phi), 1e-12);
  for (int q = 0; q < 3; ++q) {
    EXPECT_NEAR(t.multipliers()(1, q), -k * std::sin(phi), 1e-12);  // one value per edge
    EXPECT_EQ(t.multipliers()(0, q), 0.0);                           // element 0 untouched
  }
  // E = int [l s + k/2 |d|^2] dS with l s = k sin^2(phi).
  EXPECT_NEAR(t.energy(s), plain + k * std::sin(phi) * std::sin(phi) * length, 1e-12);
  EXPECT_THROW(t.set_multipliers(QuadratureField(1.0)), Error);
}

TEST(PositionPenaltyTerm, UzawaUpdateAndConditionError) {
  std::mt19937 rng(65);
  const auto el = testing::make_element(rng, true);
  const Eigen::MatrixX3d X = el.points(testing::random_surface(rng));
  const Eigen::MatrixX3d x = X.rowwise() + Eigen::RowVector3d(0.5, -0.2, 0.1);
  PositionPenaltyTerm t(QuadratureField(4.0), Domain::boundary, Eigen::Vector3d(0, 1, 1));
  const ElementState s{el.basis, x, X, 0};
  EXPECT_NEAR(t.condition_error(s), 0.2, 1e-12);  // x is masked out
  const double plain = t.energy(s);
  t.set_multipliers(QuadratureField(std::vector<int>{9}, 0.0));
  EXPECT_NEAR(t.update_multipliers(s), 0.2, 1e-12);
  EXPECT_NEAR(t.multipliers()(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(t.multipliers()(0, 1), 4.0 * -0.2, 1e-12);
  EXPECT_NEAR(t.multipliers()(0, 5), 4.0 * 0.1, 1e-12);
  EXPECT_NEAR(t.energy(s), 3 * plain, 1e-12);
}

}  // namespace
}  // namespace memshell::physics
