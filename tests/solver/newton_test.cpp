// Newton solver on toy problems: quadratic convergence, a global constraint with an
// analytic multiplier, inertia at a constrained saddle, and the failure paths.

#include "memshell/solver/newton.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "assembly/toy_terms.h"
#include "solver/spring_net.h"

namespace memshell::solver {
namespace {

using assembly::Assembler;
using assembly::FixedDof;
using assembly::GlobalConstraint;
using assembly::State;
using assembly::TermBinding;
using discretisation::ControlId;

/// The shared spring net (spring_net.h) on an 8 x 8 grid.
struct Net : test::SpringNet {
  explicit Net(std::vector<TermBinding> extra = {}) : SpringNet(8, std::move(extra)) {}
};

/// Regular hexagon of six equilateral triangles, circumradius 1, centre at the origin.
struct Hexagon {
  Eigen::MatrixX3d x{7, 3};
  std::vector<discretisation::ElementBasis> triangles;
  Hexagon() {
    x.row(0).setZero();
    for (int i = 0; i < 6; ++i) x.row(i + 1) << std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), 0.0;
    for (int i = 0; i < 6; ++i) triangles.push_back(toy::linear_triangle(0, 1 + i, 1 + (i + 1) % 6, i));
  }
  static double area() { return 1.5 * std::sqrt(3.0); }
};

/// The hexagon held in its plane (z fixed at every vertex) with unit anchor springs and the
/// constraint area = target: an in-plane problem with a known multiplier.
struct AnchoredHexagon {
  Hexagon hex;
  toy::AnchorTerm anchor{1.0};
  toy::AreaTerm area;
  std::unique_ptr<Assembler> assembler;
  explicit AnchoredHexagon(double target) {
    std::vector<FixedDof> fixed;
    for (int v = 0; v < 7; ++v) fixed.push_back({ControlId(v), 2, 0.0});
    assembler = std::make_unique<Assembler>(7, hex.triangles, std::vector<discretisation::ElementBasis>{},
                                            std::vector<TermBinding>{{&anchor, std::nullopt}}, fixed,
                                            std::vector<GlobalConstraint>{{"area", &area, target, std::nullopt}});
  }
};

bool finite_state(const State& s) { return s.x.allFinite() && s.X.allFinite() && s.multipliers.allFinite(); }

TEST(Newton, ConvergesQuadraticallyOnAPrestretchedNet) {
  Net net;
  std::vector<std::string> lines;
  NewtonSolver newton(*net.assembler, NewtonOptions{},
                      Log([&](LogLevel, const std::string& m) { lines.push_back(m); }));
  State s = net.assembler->make_state(net.grid.x);
  const NewtonResult r = newton.solve(s);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LE(r.iterations, 10);
  EXPECT_LE(r.relative_residual, 1e-10);
  EXPECT_EQ(r.inertia.negative, 0);
  for (const auto& it : r.history)
    std::printf("  it %d  rel %.3e  E %.15e  alpha %g\n", it.iteration, it.relative_residual, it.energy,
                it.step_length);
  // Quadratic convergence: r_{k+1} <= C r_k^2 once r_k is small (full steps there).
  int checked = 0;
  for (std::size_t k = 1; k + 1 < r.history.size(); ++k) {
    const double rk = r.history[k].relative_residual, rk1 = r.history[k + 1].relative_residual;
    if (rk > 1e-2 || rk1 < 1e-14) continue;
    EXPECT_DOUBLE_EQ(r.history[k + 1].step_length, 1.0);
    EXPECT_LT(rk1 / (rk * rk), 50.0) << "iteration " << k;
    ++checked;
  }
  EXPECT_GE(checked, 2);
  // One log line per iterate, with residual, energy, step length and linear-solve time.
  ASSERT_EQ(lines.size(), r.history.size());
  EXPECT_NE(lines.back().find("|F|"), std::string::npos);
  EXPECT_NE(lines.back().find("linear"), std::string::npos);
  // The centre moved down; energies decreased monotonically (line search on E).
  EXPECT_LT(s.x(net.grid.vertex(4, 4), 2), -0.05);
  for (std::size_t k = 1; k < r.history.size(); ++k)
    EXPECT_LE(r.history[k].energy, r.history[k - 1].energy + 1e-12);
}

TEST(Newton, AreaConstraintMultiplierMatchesAnalyticValue) {
  // Anchor springs E = k/(2n) sum |x_a - X_a|^2 per triangle and the constraint A = s^2 A_X
  // on a hexagon: by symmetry x = s X. A rim vertex carries anchor stiffness 2k/3 (two
  // triangles), and A is homogeneous of degree 2, so dA/dx_a = beta X_a with
  // 6 beta R^2 = 2 s A_X. Stationarity (2k/3)(s - 1) X_a + lambda beta X_a = 0 gives
  //   lambda = -2 k (s - 1) R^2 / (s A_X).
  for (double s_factor : {0.8, 1.2}) {
    const double k = 1.0;  // AnchoredHexagon's anchor stiffness
    const double target = s_factor * s_factor * Hexagon::area();
    AnchoredHexagon problem(target);
    const Hexagon& hex = problem.hex;
    Assembler& a = *problem.assembler;
    NewtonSolver newton(a);
    State st = a.make_state(hex.x);
    const NewtonResult r = newton.solve(st);
    ASSERT_TRUE(r.converged()) << r.message;
    for (const auto& it : r.history)
      std::printf("  s %.1f  it %d  rel %.3e  alpha %g\n", s_factor, it.iteration, it.relative_residual,
                  it.step_length);
    const double expected = -2.0 * k * (s_factor - 1.0) / (s_factor * Hexagon::area());
    EXPECT_NEAR(st.multipliers[0], expected, 1e-12);
    EXPECT_NEAR(r.constraint_values[0], target, 1e-12);
    EXPECT_LT((st.x - s_factor * hex.x).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LE(r.iterations, 8);
    EXPECT_EQ(r.inertia.negative, 0);
  }
}

TEST(Newton, TrustRegionReachesTheLineSearchSolutionAndRejectsOvershoots) {
  // The Levenberg-Marquardt trust region (NewtonOptions::trust_region) on the spring net:
  // the same equilibrium as the line search, quadratic at the end (tau back to 0), the
  // energy never rising; with a 50x load the first full Newton steps overshoot, so some are
  // rejected (rows with step length 0) before it converges.
  for (const double load : {-0.02, -1.0}) {
    Net ls_net, tr_net;
    ls_net.load = toy::LoadTerm{Eigen::Vector3d(0.0, 0.0, load)};
    tr_net.load = toy::LoadTerm{Eigen::Vector3d(0.0, 0.0, load)};
    NewtonOptions tr_options;
    tr_options.trust_region = true;
    tr_options.max_iterations = 200;
    NewtonOptions ls_options;
    ls_options.max_iterations = 200;
    NewtonSolver ls(*ls_net.assembler, ls_options);
    NewtonSolver tr(*tr_net.assembler, tr_options);
    State a = ls_net.assembler->make_state(ls_net.grid.x), b = tr_net.assembler->make_state(tr_net.grid.x);
    const NewtonResult rl = ls.solve(a), rt = tr.solve(b);
    ASSERT_TRUE(rl.converged()) << rl.message;
    ASSERT_TRUE(rt.converged()) << rt.message;
    int rejected = 0;
    for (const auto& it : rt.history) {
      std::printf("  load %g  it %d  rel %.3e  E %.12e  alpha %g  shift %.2e\n", load, it.iteration,
                  it.relative_residual, it.energy, it.step_length, it.shift);
      if (it.iteration > 0 && it.step_length == 0.0) ++rejected;
    }
    std::printf("  load %g: line search %d iterations, trust region %d (%d rejected)\n", load,
                rl.iterations, rt.iterations, rejected);
    EXPECT_LT((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-8);
    for (std::size_t k = 1; k < rt.history.size(); ++k)
      EXPECT_LE(rt.history[k].energy, rt.history[k - 1].energy + 1e-12);
    const auto& h = rt.history;
    ASSERT_GE(h.size(), 3u);
    const double r1 = h[h.size() - 2].relative_residual, r2 = h.back().relative_residual;
    if (r1 < 1e-3 && r2 > 1e-15) {
      EXPECT_LT(r2 / (r1 * r1), 50.0);  // quadratic at the end
    }
    EXPECT_DOUBLE_EQ(h.back().step_length, 1.0);
    if (load < -0.5) {
      EXPECT_GE(rejected, 1);
    }
  }
}

TEST(Newton, TrustRegionWithAConstraintGivesTheAnalyticMultiplier) {
  // The constrained hexagon of AreaConstraintMultiplierMatchesAnalyticValue with the trust
  // region (augmented-Lagrangian merit): the same multiplier.
  const double s_factor = 1.2;
  AnchoredHexagon problem(s_factor * s_factor * Hexagon::area());
  const Hexagon& hex = problem.hex;
  Assembler& a = *problem.assembler;
  NewtonOptions o;
  o.trust_region = true;
  NewtonSolver newton(a, o);
  State st = a.make_state(hex.x);
  const NewtonResult r = newton.solve(st);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(st.multipliers[0], -2.0 * (s_factor - 1.0) / (s_factor * Hexagon::area()), 1e-12);
  EXPECT_LE(r.iterations, 12);
}

TEST(Newton, ReportsNegativeEigenvaluesAtAConstrainedSaddle) {
  // Target area s^2 A_X with s = 6: the multiplier is a negative tension
  // lambda = -2k(s-1)/(s A_X). Out of plane, the free centre has anchor stiffness 2k and
  // lambda d2A/dz2 = -(2k(s-1)/(s A_X)) (6/sqrt(3)) = -2.22 k: the flat state is a saddle
  // of the constrained problem. Exact Newton (no inertia control) from the flat state
  // stays flat (zero z-gradient) and converges to it.
  Hexagon hex;
  toy::AnchorTerm anchor(1.0);
  toy::AreaTerm area;
  std::vector<FixedDof> fixed;
  for (int v = 1; v < 7; ++v) fixed.push_back({ControlId(v), 2, 0.0});  // rim in plane, centre free
  const double s_factor = 6.0;
  Assembler a(7, hex.triangles, {}, {{&anchor, std::nullopt}}, fixed,
              {{"area", &area, s_factor * s_factor * Hexagon::area(), std::nullopt}});
  NewtonOptions o;
  o.linear.inertia_control = false;
  NewtonSolver newton(a, o);
  State st = a.make_state(hex.x);
  const NewtonResult r = newton.solve(st);
  ASSERT_TRUE(r.converged()) << r.message;
  // Dense reference: negative eigenvalues of Z^T K Z.
  assembly::SystemValues v = a.make_values();
  a.assemble(st, {}, v);
  const int n = a.free_dof_count();
  Eigen::MatrixXd kd = Eigen::MatrixXd::Zero(n, n);
  const auto& p = a.pattern();
  for (int j = 0; j < n; ++j)
    for (int q = p.column_starts[j]; q < p.column_starts[j + 1]; ++q)
      kd(p.row_indices[q], j) = kd(j, p.row_indices[q]) = v.hessian[q];
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(v.constraint_gradients);
  const Eigen::MatrixXd z = (qr.householderQ() * Eigen::MatrixXd::Identity(n, n)).rightCols(n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(z.transpose() * kd * z);
  const int expected = static_cast<int>((eig.eigenvalues().array() < 0).count());
  EXPECT_EQ(expected, 1);
  EXPECT_EQ(r.inertia.negative, expected);
  EXPECT_NEAR(st.multipliers[0], -2.0 * (s_factor - 1.0) / (s_factor * Hexagon::area()), 1e-12);
  // (Inertia control would shift the steps but, from an exactly flat start with zero
  // z-gradient, not leave the symmetric saddle: that needs a perturbation along the
  // critical mode, i.e. branch switching.)
}

TEST(Newton, DependentConstraintsFailAsSingularAndKeepTheState) {
  Hexagon hex;
  toy::AnchorTerm anchor(1.0);
  toy::AreaTerm area;
  Assembler a(7, hex.triangles, {}, {{&anchor, std::nullopt}}, {},
              {{"area", &area, 2.0, std::nullopt}, {"area again", &area, 2.0, std::nullopt}});
  NewtonSolver newton(a);
  State st = a.make_state(hex.x);
  const State before = st;
  const NewtonResult r = newton.solve(st);
  EXPECT_EQ(r.status, NewtonStatus::singular);
  EXPECT_NE(r.message.find("singular"), std::string::npos);
  EXPECT_EQ(st.x, before.x);
  EXPECT_TRUE(finite_state(r.last_iterate));
}

TEST(Newton, ImpossibleConstraintFailsWithoutNaN) {
  // A negative target area cannot be reached (area >= 0).
  AnchoredHexagon problem(-1.0);
  const Hexagon& hex = problem.hex;
  Assembler& a = *problem.assembler;
  NewtonOptions o;
  o.max_iterations = 40;
  NewtonSolver newton(a, o);
  State st = a.make_state(hex.x);
  const State before = st;
  const NewtonResult r = newton.solve(st);
  EXPECT_FALSE(r.converged());
  std::printf("  impossible constraint: %s (%s)\n", to_string(r.status), r.message.c_str());
  EXPECT_EQ(st.x, before.x);
  EXPECT_TRUE(finite_state(st));
  EXPECT_TRUE(finite_state(r.last_iterate));
}

TEST(Newton, NaNAtTheStartIsReported) {
  toy::NanBelowTerm barrier(0.0);
  Net net({{&barrier, std::nullopt}});
  NewtonSolver newton(*net.assembler);
  State s = net.assembler->make_state(net.grid.x);
  s.x(net.grid.vertex(3, 3), 2) = -0.1;  // inside the undefined region
  const State before = s;
  const NewtonResult r = newton.solve(s);
  EXPECT_EQ(r.status, NewtonStatus::nan_detected);
  EXPECT_EQ(s.x, before.x);
}

/// E = (1/n) sum_a (sqrt(1 + |x_a - X_a|^2) - 1): convex, curvature decaying away from
/// the minimum, so a full Newton step overshoots (1D: d -> -d^3).
class PseudoHuberTerm : public physics::Term {
 public:
  std::string name() const override { return "pseudo_huber"; }
  physics::EnergyCategory category() const override { return physics::EnergyCategory::stabilisation; }
  double energy(const physics::ElementState& e) const override {
    double s = 0.0;
    for (int a = 0; a < e.x.rows(); ++a) s += std::sqrt(1.0 + (e.x.row(a) - e.X.row(a)).squaredNorm()) - 1.0;
    return s / e.x.rows();
  }
  void gradient(const physics::ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (int a = 0; a < e.x.rows(); ++a) {
      const Eigen::Vector3d d = (e.x.row(a) - e.X.row(a)).transpose();
      g.segment<3>(3 * a) = d / std::sqrt(1.0 + d.squaredNorm()) / e.x.rows();
    }
  }
  void hessian(const physics::ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override {
    h.setZero();
    for (int a = 0; a < e.x.rows(); ++a) {
      const Eigen::Vector3d d = (e.x.row(a) - e.X.row(a)).transpose();
      const double f = std::sqrt(1.0 + d.squaredNorm());
      h.block<3, 3>(3 * a, 3 * a) =
          (Eigen::Matrix3d::Identity() / f - d * d.transpose() / (f * f * f)) / e.x.rows();
    }
  }
};

TEST(Newton, NaNRegionIsBacktrackedOutOf) {
  // From z = 2 the full Newton step of the pseudo-Huber energy lands at z = -8, inside
  // the undefined region z < -3 (NaN energy); the line search must backtrack out of it.
  Hexagon hex;
  PseudoHuberTerm huber;
  toy::NanBelowTerm barrier(-3.0);
  Assembler a(7, hex.triangles, {}, {{&huber, std::nullopt}, {&barrier, std::nullopt}});
  NewtonSolver newton(a);
  State s = a.make_state(hex.x);
  s.x.col(2).array() += 2.0;
  const NewtonResult r = newton.solve(s);
  for (const auto& it : r.history)
    std::printf("  it %d  rel %.3e  alpha %g  trials %d\n", it.iteration, it.relative_residual,
                it.step_length, it.line_search_trials);
  ASSERT_TRUE(r.converged()) << to_string(r.status) << ": " << r.message;
  EXPECT_TRUE(finite_state(s));
  EXPECT_LT((s.x - hex.x).lpNorm<Eigen::Infinity>(), 1e-9);
  ASSERT_GE(r.history.size(), 2u);
  EXPECT_GE(r.history[1].line_search_trials, 3);  // alpha = 1 (NaN), 1/2 (uphill), 1/4
  EXPECT_DOUBLE_EQ(r.history[1].step_length, 0.25);
}

TEST(Newton, UnboundedEnergyDiverges) {
  // E = sum (1/2 |d|^2 - |d|^4) / n: concave beyond |d| = 1/2, unbounded below.
  Hexagon hex;
  toy::AnchorTerm anchor(1.0, -1.0);
  Assembler a(7, hex.triangles, {}, {{&anchor, std::nullopt}});
  NewtonOptions o;
  o.divergence_factor = 1e4;
  o.max_iterations = 200;
  NewtonSolver newton(a, o);
  State st = a.make_state(hex.x);
  st.x.col(0).array() += 0.6;  // displaced past the energy maximum
  const State before = st;
  const NewtonResult r = newton.solve(st);
  EXPECT_EQ(r.status, NewtonStatus::diverged) << r.message;
  EXPECT_EQ(st.x, before.x);
  EXPECT_TRUE(finite_state(r.last_iterate));
}

TEST(Newton, MaxIterationsKeepsTheInputState) {
  Net net;
  NewtonOptions o;
  o.max_iterations = 2;
  NewtonSolver newton(*net.assembler, o);
  State s = net.assembler->make_state(net.grid.x);
  const State before = s;
  const NewtonResult r = newton.solve(s);
  EXPECT_EQ(r.status, NewtonStatus::max_iterations);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(s.x, before.x);
  EXPECT_NE(r.last_iterate.x, before.x);
}

TEST(Newton, AStopInsideTheIterationsThrowsAndKeepsTheInputState) {
  Net net;
  std::atomic<int> flag{0};
  NewtonOptions o;
  o.stop = StopToken(&flag);
  NewtonSolver newton(*net.assembler, o);
  // Set while the solve runs (at its second iterate), as a signal handler would.
  newton.set_observer([&](const NewtonIteration& row) {
    if (row.iteration == 1) flag = 2;
  });
  State s = net.assembler->make_state(net.grid.x);
  const State before = s;
  EXPECT_THROW(newton.solve(s), Interrupted);
  EXPECT_EQ(s.x, before.x);
  // Without the stop the same solve converges in more than two iterations.
  flag = 0;
  newton.set_observer({});
  const NewtonResult r = newton.solve(s);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_GT(r.iterations, 1);
}

TEST(Newton, ZeroHessianWithoutInertiaControlIsSingular) {
  Hexagon hex;
  toy::LoadTerm load(Eigen::Vector3d(0, 0, 1));
  Assembler a(7, hex.triangles, {}, {{&load, std::nullopt}});
  NewtonOptions o;
  o.linear.inertia_control = false;
  NewtonSolver newton(a, o);
  State st = a.make_state(hex.x);
  const NewtonResult r = newton.solve(st);
  EXPECT_EQ(r.status, NewtonStatus::singular);
}

}  // namespace
}  // namespace memshell::solver
