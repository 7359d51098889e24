// The generic quadrature loop: Dual arithmetic, the chain rule against a direct
// computation, and no heap allocation inside the loop.
#define EIGEN_RUNTIME_NO_MALLOC
#include "memshell/physics/pointwise_term.h"

#include <gtest/gtest.h>

#include "synthetic_element.h"

namespace memshell::physics {
namespace {

TEST(Dual, ExactSecondDerivatives) {
  // f(u, v) = sqrt(u) * v / (1 + u v) + log(v) at u = 2, v = 3 (variables 0 and 5)
  const Dual<2> u = Dual<2>::variable(2.0, 0), v = Dual<2>::variable(3.0, 5);
  const Dual<2> f = sqrt(u) * v / (1.0 + u * v) + log(v);
  auto F = [](double a, double b) { return std::sqrt(a) * b / (1 + a * b) + std::log(b); };
  const double h = 1e-4;
  EXPECT_NEAR(f.v, F(2, 3), 1e-15);
  EXPECT_NEAR(f.g[0], (F(2 + h, 3) - F(2 - h, 3)) / (2 * h), 1e-8);
  EXPECT_NEAR(f.g[5], (F(2, 3 + h) - F(2, 3 - h)) / (2 * h), 1e-8);
  EXPECT_NEAR(f.h(0, 0), (F(2 + h, 3) - 2 * F(2, 3) + F(2 - h, 3)) / (h * h), 1e-6);
  EXPECT_NEAR(f.h(0, 5),
              (F(2 + h, 3 + h) - F(2 + h, 3 - h) - F(2 - h, 3 + h) + F(2 - h, 3 - h)) / (4 * h * h),
              1e-6);
  EXPECT_NEAR(f.h(0, 5), f.h(5, 0), 1e-16);  // symmetric up to summation order
  EXPECT_EQ(f.g[1], 0.0);
}

/// A density using the full surface point (like bending), local to this file so that it
/// is compiled with EIGEN_RUNTIME_NO_MALLOC.
struct TestDensity {
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const {
    const auto p = discretisation::surface_point(x);
    return (p.H * p.H + 0.3 * p.K + x.x.dot(x.x)) * p.area_element;
  }
};

TEST(IntegratePointwise, NoHeapAllocationInTheLoop) {
  std::mt19937 rng(71);
  const auto el = testing::make_element(rng, false);
  const Eigen::MatrixX3d X = el.points(testing::random_surface(rng));
  const Eigen::MatrixX3d x = el.points(testing::random_surface(rng));
  Eigen::VectorXd g(36);
  Eigen::MatrixXd h(36, 36);
  Eigen::Ref<Eigen::VectorXd> gr(g);
  Eigen::Ref<Eigen::MatrixXd> hr(h);
  const ElementState s{el.basis, x, X, 0};
  Eigen::internal::set_is_malloc_allowed(false);
  const double E = integrate_pointwise(TestDensity{}, s, &gr, &hr);
  const double E1 = integrate_pointwise(TestDensity{}, s, &gr, nullptr);
  const double E0 = integrate_pointwise(TestDensity{}, s, nullptr, nullptr);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_NEAR(E, E0, 1e-14 * std::abs(E));
  EXPECT_NEAR(E1, E0, 1e-14 * std::abs(E));
}

}  // namespace
}  // namespace memshell::physics
