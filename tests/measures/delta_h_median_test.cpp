// Δh_med (delta_h_median.h) on shapes with known answers: a sphere (H constant on every
// cut), an axisymmetric H field (0 again), a tilted field H = 2 + x / 2 (the range on the cut
// at height z is the circle's diameter: Δh = ρ(z) / 2) and a field with H <= 0 somewhere on
// every cut (no height qualifies).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "memshell/mesh/generators.h"
#include "memshell/measures/delta_h_median.h"

namespace {

using namespace memshell;

struct Sphere {
  mesh::TriangleMesh mesh = mesh::icosphere(1.0, 5);
  Eigen::VectorXd z, x;
  Sphere() {
    const auto n = static_cast<Eigen::Index>(mesh.vertex_count());
    z.resize(n), x.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d& p = mesh.positions[mesh.vertex(static_cast<std::size_t>(i))];
      z[i] = p.z(), x[i] = p.x();
    }
  }
};

TEST(DeltaHMedian, ZeroWhereHIsConstantOnEveryCut) {
  const Sphere s;
  const Eigen::VectorXd H = Eigen::VectorXd::Constant(s.z.size(), 1.0);
  const auto r = measures::delta_h_median(s.mesh, s.z, H);
  EXPECT_EQ(r.heights, 20);
  EXPECT_EQ(r.value, 0.0);
  // Axisymmetric but varying with height: linear interpolation along the cut edges is exact.
  const Eigen::VectorXd Hz = (2.0 + 0.5 * s.z.array()).matrix();
  const auto rz = measures::delta_h_median(s.mesh, s.z, Hz);
  EXPECT_EQ(rz.heights, 20);
  EXPECT_LT(rz.value, 1e-14);
}

TEST(DeltaHMedian, TiltedFieldGivesTheCutRadius) {
  const Sphere s;
  const Eigen::VectorXd H = (2.0 + 0.5 * s.x.array()).matrix();
  const auto r = measures::delta_h_median(s.mesh, s.z, H);
  ASSERT_EQ(r.heights, 20);
  // Expected: Δh(z) = 2 (ρ/2 · 2) / 4 = ρ/2 on the circle of radius ρ = sqrt(1 - z²); the
  // cut polygon's extreme x is ρ to within the mesh resolution (level 5: edge ≈ 0.03).
  const double lo = s.z.minCoeff(), hi = s.z.maxCoeff();
  std::vector<double> expect;
  for (int k = 1; k <= 20; ++k) {
    const double z = lo + (hi - lo) * k / 21.0;
    expect.push_back(0.5 * std::sqrt(1.0 - z * z));
  }
  std::sort(expect.begin(), expect.end());
  const double median = 0.5 * (expect[9] + expect[10]);
  EXPECT_NEAR(r.value, median, 2e-3 * median);
  EXPECT_GT(r.value, 0.1);
}

TEST(DeltaHMedian, HeightsWithNonPositiveHAreLeftOut) {
  const Sphere s;
  const auto r = measures::delta_h_median(s.mesh, s.z, s.x);  // H = x changes sign on every cut
  EXPECT_EQ(r.heights, 0);
  EXPECT_EQ(r.value, 0.0);
  // A flat surface has no cut at all.
  const auto flat = measures::delta_h_median(s.mesh, Eigen::VectorXd::Zero(s.z.size()), s.x);
  EXPECT_EQ(flat.heights, 0);
}

}  // namespace
