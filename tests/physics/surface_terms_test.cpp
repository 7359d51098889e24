// FD and physical checks of the simple surface terms: Gaussian, tension, frame tension, area,
// volume, pressure (one file: they share fixtures and each is a few lines).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "memshell/core/error.h"
#include "memshell/physics/area.h"
#include "memshell/physics/frame_tension.h"
#include "memshell/physics/gaussian.h"
#include "memshell/physics/pressure.h"
#include "memshell/physics/tension.h"
#include "memshell/physics/volume.h"
#include "synthetic_element.h"

namespace memshell::physics {
namespace {

using testing::worst_fd;

TEST(GaussianTerm, DerivativesMatchFiniteDifferences) {
  const auto err = worst_fd("gaussian", [] { return std::make_unique<GaussianTerm>(-1.3); }, false, 11);
  MEMSHELL_EXPECT_FD_OK(err);
  const auto big = worst_fd("gaussian L=50", [] { return std::make_unique<GaussianTerm>(-40); }, false, 12, 2, 50.0);
  MEMSHELL_EXPECT_FD_OK(big);
}

TEST(GaussianTerm, SphereDensity) {
  const auto basis = testing::jet_basis();
  const double R = 7.0, th = 1.1;
  const Eigen::MatrixX3d jet = testing::sphere_jet(R, th, 2.0);
  const GaussianTerm term(-2.0);
  EXPECT_NEAR(term.energy(ElementState{basis, jet, jet, 0}), -2.0 * std::sin(th), 1e-14);
}

TEST(TensionTerm, DerivativesMatchFiniteDifferences) {
  const auto err = worst_fd("tension", [] { return std::make_unique<TensionTerm>(0.02); }, false, 13);
  MEMSHELL_EXPECT_FD_OK(err);
}

// Monomial coefficients of x = (2 xi1 + 0.5 xi2, 3 xi2, 0) + (1, 2, 3): a flat triangle of
// area 3 in a plane z = const.
Eigen::Matrix<double, 12, 3> flat_triangle_of_area_3() {
  Eigen::Matrix<double, 12, 3> C = Eigen::Matrix<double, 12, 3>::Zero();
  C.row(0) << 1, 2, 3;
  C.row(1) << 2, 0, 0;
  C.row(2) << 0.5, 3, 0;
  return C;
}

TEST(TensionTerm, FlatPatchEnergyIsGammaTimesArea) {
  std::mt19937 rng(14);
  const auto el = testing::make_element(rng, false);
  const Eigen::MatrixX3d x = el.points(flat_triangle_of_area_3());
  const TensionTerm term(0.7);
  const AreaTerm area;
  EXPECT_NEAR(term.energy(ElementState{el.basis, x, x, 0}), 0.7 * 3.0, 1e-12);
  EXPECT_NEAR(area.energy(ElementState{el.basis, x, x, 0}), 3.0, 1e-12);
}

TEST(FrameTensionTerm, DerivativesMatchFiniteDifferences) {
  const auto err = worst_fd(
      "frame_tension",
      [] { return std::make_unique<FrameTensionTerm>(0.7, Eigen::Vector3d(0.2, -0.3, 1.0)); },
      false, 16);
  MEMSHELL_EXPECT_FD_OK(err);
}

TEST(FrameTensionTerm, IsMinusGammaTimesTheProjectedArea) {
  std::mt19937 rng(17);
  const auto el = testing::make_element(rng, false);
  // The flat triangle of area 3 of the tension test, then tilted about x by 60 degrees: its
  // projection on z = 0 has half the area, the same rule as the membrane area.
  Eigen::Matrix<double, 12, 3> C = flat_triangle_of_area_3();
  const FrameTensionTerm term(0.7, Eigen::Vector3d::UnitZ());
  const Eigen::MatrixX3d flat = el.points(C);
  EXPECT_NEAR(term.energy(ElementState{el.basis, flat, flat, 0}), -0.7 * 3.0, 1e-12);
  EXPECT_NEAR(term.energy(ElementState{el.basis, flat, flat, 0}),
              -TensionTerm(0.7).energy(ElementState{el.basis, flat, flat, 0}), 1e-14);
  C.row(2) << 0.5, 1.5, 3 * std::sqrt(0.75);
  const Eigen::MatrixX3d tilted = el.points(C);
  EXPECT_NEAR(term.energy(ElementState{el.basis, tilted, flat, 0}), -0.7 * 1.5, 1e-12);
  EXPECT_NEAR(TensionTerm(0.7).energy(ElementState{el.basis, tilted, flat, 0}), 0.7 * 3.0, 1e-12);
  // Translation changes nothing (it reads the tangents only).
  const Eigen::MatrixX3d moved = tilted.rowwise() + Eigen::RowVector3d(4, -1, 2);
  EXPECT_NEAR(term.energy(ElementState{el.basis, moved, flat, 0}), -0.7 * 1.5, 1e-12);
  EXPECT_THROW(FrameTensionTerm(1.0, Eigen::Vector3d::Zero()), InputError);
}

TEST(AreaTerm, DerivativesMatchFiniteDifferences) {
  const auto err = worst_fd("area", [] { return std::make_unique<AreaTerm>(); }, false, 15);
  MEMSHELL_EXPECT_FD_OK(err);
}

TEST(VolumeTerm, DerivativesMatchFiniteDifferences) {
  const auto err = worst_fd("volume", [] { return std::make_unique<VolumeTerm>(); }, false, 16);
  MEMSHELL_EXPECT_FD_OK(err);
}

TEST(VolumeTerm, SphereAndFlatValues) {
  // sphere: x . n da / 3 = R^3 sin(th) / 3 per unit (dth dph)
  const auto basis = testing::jet_basis();
  const double R = 2.0, th = 0.4;
  const Eigen::MatrixX3d jet = testing::sphere_jet(R, th, 0.1);
  const VolumeTerm vol;
  EXPECT_NEAR(vol.energy(ElementState{basis, jet, jet, 0}), R * R * R * std::sin(th) / 3, 1e-14);
  // flat patch at height h with upward normal: h A / 3
  std::mt19937 rng(17);
  const auto el = testing::make_element(rng, false);
  Eigen::Matrix<double, 12, 3> C = Eigen::Matrix<double, 12, 3>::Zero();
  C.row(0) << 0, 0, 5;
  C.row(1) << 1, 0, 0;
  C.row(2) << 0, 2, 0;
  const Eigen::MatrixX3d x = el.points(C);
  EXPECT_NEAR(vol.energy(ElementState{el.basis, x, x, 0}), 5.0 * 1.0 / 3.0, 1e-12);
}

TEST(PressureTerm, IsMinusPTimesVolume) {
  const auto err = worst_fd("pressure", [] { return std::make_unique<PressureTerm>(0.01); }, false, 18);
  MEMSHELL_EXPECT_FD_OK(err);
  std::mt19937 rng(19);
  const auto el = testing::make_element(rng, false);
  const Eigen::MatrixX3d x = el.points(testing::random_surface(rng));
  const ElementState s{el.basis, x, x, 0};
  EXPECT_NEAR(PressureTerm(0.25).energy(s), -0.25 * VolumeTerm().energy(s), 1e-14);
}

}  // namespace
}  // namespace memshell::physics
