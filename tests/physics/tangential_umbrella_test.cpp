#include "memshell/physics/tangential_umbrella.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "memshell/core/error.h"

namespace memshell::physics {
namespace {

// A perturbed fan: centre near the origin, k neighbours on a wavy circle (z out of plane).
Eigen::MatrixX3d random_fan(std::mt19937& rng, int k, bool closed) {
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  Eigen::MatrixX3d x(k + 1, 3);
  x.row(0) << u(rng), u(rng), u(rng);
  const double span = closed ? 2.0 * M_PI : M_PI;  // an open fan covers a half plane
  for (int j = 0; j < k; ++j) {
    const double t = span * j / (closed ? k : k - 1);
    x.row(j + 1) << std::cos(t) + u(rng), std::sin(t) + u(rng), 0.6 * u(rng) + 0.3 * std::cos(2 * t);
  }
  return x;
}

double value_at(const Eigen::MatrixX3d& x, bool closed, const Eigen::Vector3d& w) {
  return weighted_tangential_umbrella(x, closed, w, nullptr, nullptr);
}

TEST(TangentialUmbrella, ValueIsTheWeightedTangentialPartOfTheUmbrella) {
  std::mt19937 rng(3);
  const Eigen::MatrixX3d x = random_fan(rng, 6, true);
  const Eigen::Vector3d w(0.3, -1.2, 0.7);
  const Eigen::Vector3d g = tangential_umbrella(x, true);
  EXPECT_NEAR(value_at(x, true, w), w.dot(g), 1e-14);
  // g is tangential: orthogonal to the fan's area vector.
  EXPECT_NEAR(g.dot(fan_area_vector(x, true).normalized()), 0.0, 1e-14);
}

TEST(TangentialUmbrella, VanishesAtTheCentreOfARegularFanAndIsTranslationInvariant) {
  Eigen::MatrixX3d x(7, 3);
  x.row(0) << 0, 0, 0.4;  // off the plane of the ring: a purely normal umbrella
  for (int j = 0; j < 6; ++j) x.row(j + 1) << std::cos(M_PI * j / 3), std::sin(M_PI * j / 3), 0;
  EXPECT_LT(tangential_umbrella(x, true).norm(), 1e-14);
  x.row(0) << 0.1, 0, 0;  // in the ring's plane, offset 0.1 in x: g = k times the offset
  const Eigen::Vector3d g = tangential_umbrella(x, true);
  EXPECT_NEAR(g.x(), 0.6, 1e-14);
  EXPECT_NEAR(g.tail<2>().norm(), 0.0, 1e-14);
  Eigen::MatrixX3d shifted = x;
  shifted.rowwise() += Eigen::RowVector3d(5.0, -3.0, 2.0);
  EXPECT_LT((tangential_umbrella(shifted, true) - g).norm(), 1e-13);
}

// Central differences of the value against the gradient, and of the gradient against the
// Hessian, on closed and open fans of several valences.
TEST(TangentialUmbrella, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(17);
  const double h = 1e-6;
  double worst_g = 0.0, worst_h = 0.0;
  for (const auto& [k, closed] : {std::pair{5, true}, std::pair{6, true}, std::pair{7, true},
                                  std::pair{4, false}, std::pair{3, false}}) {
    const Eigen::MatrixX3d x = random_fan(rng, k, closed);
    const Eigen::Vector3d w = Eigen::Vector3d::Random();
    UmbrellaGradient g;
    UmbrellaHessian H;
    weighted_tangential_umbrella(x, closed, w, &g, &H);
    ASSERT_EQ(g.size(), 3 * (k + 1));
    EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    const double gscale = std::max(1.0, g.cwiseAbs().maxCoeff());
    const double hscale = std::max(1.0, H.cwiseAbs().maxCoeff());
    for (int v = 0; v < 3 * (k + 1); ++v) {
      Eigen::MatrixX3d xp = x, xm = x;
      xp(v / 3, v % 3) += h;
      xm(v / 3, v % 3) -= h;
      const double fd = (value_at(xp, closed, w) - value_at(xm, closed, w)) / (2 * h);
      worst_g = std::max(worst_g, std::abs(fd - g[v]) / gscale);
      UmbrellaGradient gp, gm;
      weighted_tangential_umbrella(xp, closed, w, &gp, nullptr);
      weighted_tangential_umbrella(xm, closed, w, &gm, nullptr);
      worst_h = std::max(worst_h, ((gp - gm) / (2 * h) - H.col(v)).cwiseAbs().maxCoeff() / hscale);
    }
  }
  EXPECT_LT(worst_g, 1e-8);
  EXPECT_LT(worst_h, 1e-7);
}

TEST(TangentialUmbrella, MeanValueWeightsPutTheCentreInGaugeAndAreEqualOnARegularFan) {
  std::mt19937 rng(23);
  for (int k : {5, 6, 7}) {
    const Eigen::MatrixX3d x = random_fan(rng, k, true);
    const Eigen::VectorXd w = mean_value_weights(x);
    EXPECT_NEAR(w.sum(), k, 1e-12);
    EXPECT_LT(tangential_umbrella(x, true, w).norm(), 1e-12);
    EXPECT_GT(tangential_umbrella(x, true).norm(), 1e-3);  // equal weights: not in gauge
  }
  Eigen::MatrixX3d reg(7, 3);
  reg.row(0) << 0, 0, 0.3;
  for (int j = 0; j < 6; ++j) reg.row(j + 1) << std::cos(M_PI * j / 3), std::sin(M_PI * j / 3), 0;
  EXPECT_LT((mean_value_weights(reg) - Eigen::VectorXd::Ones(6)).cwiseAbs().maxCoeff(), 1e-12);
  // Derivatives with these weights against finite differences (value vs gradient).
  const Eigen::MatrixX3d x = random_fan(rng, 6, true);
  const Eigen::VectorXd w = mean_value_weights(random_fan(rng, 6, true));
  const Eigen::Vector3d a(0.2, 0.5, -0.9);
  UmbrellaGradient g;
  UmbrellaHessian h;
  weighted_tangential_umbrella(x, true, a, &g, &h, w);
  double worst = 0.0;
  for (int v = 0; v < 21; ++v) {
    Eigen::MatrixX3d xp = x, xm = x;
    xp(v / 3, v % 3) += 1e-6;
    xm(v / 3, v % 3) -= 1e-6;
    UmbrellaGradient gp, gm;
    const double fp = weighted_tangential_umbrella(xp, true, a, &gp, nullptr, w);
    const double fm = weighted_tangential_umbrella(xm, true, a, &gm, nullptr, w);
    worst = std::max(worst, std::abs((fp - fm) / 2e-6 - g[v]));
    worst = std::max(worst, ((gp - gm) / 2e-6 - h.col(v)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-7);
}

TEST(LoopSpacing, VanishesAtItsReferenceAndMatchesFiniteDifferences) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Eigen::MatrixX3d ref(3, 3);
  ref << 0.3, 0.1, 0.0, -1.0, 0.0, 0.1, 1.2, 0.2, -0.1;
  const Eigen::Vector2d w = loop_spacing_weights(ref);
  EXPECT_NEAR(w.sum(), 2.0, 1e-14);
  EXPECT_NEAR(loop_spacing(ref, w, nullptr, nullptr), 0.0, 1e-14);
  Eigen::MatrixX3d x = ref;
  for (int i = 0; i < 9; ++i) x(i / 3, i % 3) += u(rng);
  Eigen::Matrix<double, 9, 1> g;
  Eigen::Matrix<double, 9, 9> h;
  loop_spacing(x, w, &g, &h);
  double worst = 0.0;
  for (int v = 0; v < 9; ++v) {
    Eigen::MatrixX3d xp = x, xm = x;
    xp(v / 3, v % 3) += 1e-6;
    xm(v / 3, v % 3) -= 1e-6;
    Eigen::Matrix<double, 9, 1> gp, gm;
    const double fp = loop_spacing(xp, w, &gp, nullptr), fm = loop_spacing(xm, w, &gm, nullptr);
    worst = std::max(worst, std::abs((fp - fm) / 2e-6 - g[v]));
    worst = std::max(worst, ((gp - gm) / 2e-6 - h.col(v)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-7);
  Eigen::MatrixX3d outside = ref;
  outside.row(0) << -2.0, 0.0, 0.0;  // not between its neighbours
  EXPECT_THROW(loop_spacing_weights(outside), Error);
}

TEST(TangentialUmbrella, RefusesDegenerateFans) {
  Eigen::MatrixX3d x = Eigen::MatrixX3d::Zero(5, 3);
  EXPECT_THROW(tangential_umbrella(x, true), Error);
  Eigen::MatrixX3d big = Eigen::MatrixX3d::Random(kMaxUmbrellaValence + 2, 3);
  EXPECT_THROW(tangential_umbrella(big, true), Error);
}

}  // namespace
}  // namespace memshell::physics
