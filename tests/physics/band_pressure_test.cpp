// The axial band of band_pressure (band_profile: step, cosine and tanh edges) and FD checks
// of the axis form of the term with a smooth, non-uniform profile (docs/tutorials/constriction.md).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "memshell/physics/band_pressure.h"
#include "synthetic_element.h"

namespace memshell::physics {
namespace {

TEST(BandProfile, StepCosineAndTanhEdges) {
  const double w = 3.0, e = 1.2;
  for (const auto prof : {BandProfile::step, BandProfile::cosine, BandProfile::tanh}) {
    // Inside the flat part 1, from the band edge on 0, symmetric in s.
    EXPECT_EQ(band_profile(0.0, w, e, prof), 1.0);
    EXPECT_EQ(band_profile(-(w - e), w, e, prof), 1.0);
    EXPECT_EQ(band_profile(w, w, e, prof), 0.0);
    EXPECT_EQ(band_profile(-w - 0.1, w, e, prof), 0.0);
  }
  EXPECT_EQ(band_profile(w - 1e-9, w, e, BandProfile::step), 1.0);
  // Cosine: 1/2 at the middle of the edge, (1 + cos(pi/4))/2 a quarter in, continuous
  // at both ends (the gap to the limit is O(delta^2): C^1).
  EXPECT_NEAR(band_profile(w - 0.5 * e, w, e, BandProfile::cosine), 0.5, 1e-15);
  EXPECT_NEAR(band_profile(w - 0.75 * e, w, e, BandProfile::cosine),
              0.5 * (1.0 + std::cos(0.25 * std::numbers::pi)), 1e-15);
  const double d = 1e-4;
  EXPECT_NEAR(band_profile(w - d, w, e, BandProfile::cosine), 0.0, 1e-7);
  EXPECT_NEAR(band_profile(w - e + d, w, e, BandProfile::cosine), 1.0, 1e-7);
  // Tanh: 1/2 at the middle (odd about it), exact 1 and 0 at the ends, monotone.
  EXPECT_NEAR(band_profile(w - 0.5 * e, w, e, BandProfile::tanh), 0.5, 1e-15);
  EXPECT_NEAR(band_profile(w - 0.3 * e, w, e, BandProfile::tanh) +
                  band_profile(w - 0.7 * e, w, e, BandProfile::tanh),
              1.0, 1e-14);
  EXPECT_NEAR(band_profile(w - d, w, e, BandProfile::tanh), 0.0, 1e-5);
  EXPECT_NEAR(band_profile(w - e + d, w, e, BandProfile::tanh), 1.0, 1e-5);
  double prev = 1.0;
  for (int i = 1; i <= 100; ++i) {
    const double f = band_profile(w - e + e * i / 100.0, w, e, BandProfile::tanh);
    EXPECT_LE(f, prev);
    prev = f;
  }
}

// The axis form with the profile sampled at the reference quadrature points of random
// curved elements, the band centre plane chosen so that the points lie on the edge: the
// term's gradient and Hessian against central differences.
TEST(BandPressureTerm, AxisFormWithSmoothEdgeProfileDerivatives) {
  std::mt19937 rng(61);
  testing::FdErrors worst;
  for (const auto prof : {BandProfile::cosine, BandProfile::tanh}) {
    for (int t = 0; t < 3; ++t) {
      const auto el = testing::make_element(rng, false);
      const Eigen::MatrixX3d X = el.points(testing::random_surface(rng));
      const Eigen::MatrixX3d x = el.points(testing::random_surface(rng));
      const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.3, 0.2).normalized();
      const int nq = static_cast<int>(el.basis.weights.size());
      std::vector<Eigen::Vector3d> Xq(nq);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int q = 0; q < nq; ++q) {
        Xq[q] = X.transpose() * el.basis.values().col(6 * q);
        mean += Xq[q] / nq;
      }
      // Centre plane 0.8 below the points' mean (their spread is ~1): on the edge [0.1, 1.5].
      const Eigen::Vector3d c = mean - 0.8 * d;
      std::vector<double> p(nq);
      int on_edge = 0;
      for (int q = 0; q < nq; ++q) {
        p[q] = -0.7 * band_profile((Xq[q] - c).dot(d), 1.5, 1.4, prof);
        on_edge += p[q] < -1e-6 && p[q] > -0.7 + 1e-6;
      }
      ASSERT_GE(on_edge, 2) << "the test must sample the edge: " << p[0] << " " << p[1] << " " << p[2];
      const BandPressureTerm term(QuadratureField::from_values({p}),
                                  c + Eigen::Vector3d(0.0, 0.0, 0.4).cross(d), d);
      const auto e = testing::fd_check(term, el.basis, X, x, 1e-6);
      testing::keep_worst(worst, e);
    }
  }
  testing::print_fd("band_pressure (axis, smooth edge)", worst);
  MEMSHELL_EXPECT_FD_OK(worst);
}

// A translation along the axis leaves the axis form unchanged (the part of x - c along d
// is dropped and the normal is unchanged): the collar does no work on an axial sliding of
// the band, unlike the point-centre form (whose energy changes by -p/3 d . int n da).
TEST(BandPressureTerm, AxisFormIsInvariantUnderAxialTranslation) {
  std::mt19937 rng(62);
  const auto el = testing::make_element(rng, false);
  const Eigen::MatrixX3d X = el.points(testing::random_surface(rng));
  const Eigen::MatrixX3d x = el.points(testing::random_surface(rng));
  const Eigen::Vector3d d = Eigen::Vector3d(0.2, -0.4, 1.0).normalized();
  const QuadratureField p = QuadratureField::from_values({{-0.3, -0.1, -0.5}});
  const BandPressureTerm axis(p, Eigen::Vector3d(0.1, 0.2, 0.3), d);
  const BandPressureTerm point(p, Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::MatrixX3d y = x.rowwise() + 0.37 * d.transpose();
  const double Ea = axis.energy(ElementState{el.basis, x, X, 0});
  EXPECT_NEAR(axis.energy(ElementState{el.basis, y, X, 0}), Ea, 1e-13 * std::abs(Ea));
  EXPECT_GT(std::abs(point.energy(ElementState{el.basis, y, X, 0}) -
                     point.energy(ElementState{el.basis, x, X, 0})),
            1e-3 * std::abs(Ea));
}

}  // namespace
}  // namespace memshell::physics
