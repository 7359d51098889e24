#pragma once
// One Loop element as a physics term sees it, for derivative tests and kernel benchmarks:
// the n + 6 control points of a valence-n patch (loop_basis.h layout) on a gently curved
// saddle, optionally jittered, and the element's basis at the default 6-point rule.

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/quadrature.h"

namespace memshell::physics::testing {

/// Patch points: v0 at the origin, its ring on the unit circle starting at v1, and A..E at
/// their regular lattice positions, lifted onto z = (x² − y²/2)/4 + xy/10; each coordinate
/// then moved by noise × U(−1, 1) (rng may be null when noise = 0).
inline Eigen::MatrixX3d loop_patch_points(int n, std::mt19937* rng = nullptr, double noise = 0.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto jitter = [&]() { return rng && noise != 0.0 ? noise * u(*rng) : 0.0; };
  const Eigen::Vector2d e1(1, 0), e2(0.5, std::sqrt(3.0) / 2);
  Eigen::MatrixX3d P(n + 6, 3);
  auto put = [&](int row, const Eigen::Vector2d& p) {
    const double z = 0.25 * (p.x() * p.x() - 0.5 * p.y() * p.y()) + 0.1 * p.x() * p.y();
    const double dx = jitter(), dy = jitter(), dz = jitter();
    P.row(row) << p.x() + dx, p.y() + dy, z + dz;
  };
  put(0, Eigen::Vector2d::Zero());
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    put(1 + k, Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  put(n + 1, 2 * e1 - e2);
  put(n + 2, 2 * e1);
  put(n + 3, e1 + e2);
  put(n + 4, 2 * e2);
  put(n + 5, 2 * e2 - e1);
  return P;
}

/// The valence-n element's basis (values and first/second derivatives) at the 6-point rule.
inline discretisation::ElementBasis loop_patch_basis(int n) {
  const auto rule = discretisation::triangle_rule(0);
  discretisation::ElementBasis b;
  b.weights = rule.weights;
  Eigen::MatrixXd values(n + 6, 6 * rule.size());
  b.parameters.resize(rule.size(), 2);
  Eigen::MatrixXd out;
  for (int q = 0; q < rule.size(); ++q) {
    discretisation::loop_basis(n, rule.points[q][0], rule.points[q][1], out);
    values.middleCols(6 * q, 6) = out;
    b.parameters.row(q) = rule.points[q].transpose();
  }
  b.set_values(std::move(values));
  for (int i = 0; i < n + 6; ++i) b.controls.emplace_back(i);
  return b;
}

}  // namespace memshell::physics::testing
