// Pseudo-arc-length continuation (arc_length.h) on the snap-through of a shallow two-bar
// truss (von Mises truss), whose equilibrium path is known in closed form: the load P turns
// back twice (two limit points), load control jumps across, arc length follows the path.
// Also: the multi-right-hand-side KKT solve against single solves, and the failure below
// the minimum step keeping the last converged point.

#include "memshell/solver/arc_length.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "assembly/toy_terms.h"
#include "memshell/solver/load_stepping.h"
#include "test_matrices.h"

namespace memshell::solver {
namespace {

using assembly::Assembler;
using assembly::FixedDof;
using assembly::State;
using discretisation::ControlId;

// Supports A = (-1, 0, 0), B = (1, 0, 0) fixed; apex C = (0, 0, h) free in x and z (y held).
// Bars A-C and C-B are springs of stiffness k with rest length L0 = sqrt(1 + h^2) (the toy
// SpringTerm on the triangle A, C, B with prestretch 1; its third edge A-B joins fixed points
// and adds nothing). A dead load P pushes C down (LoadTerm lumps f/3 per control point).
// On the symmetric path x_C = 0, z_C = w, the bar length is l = sqrt(1 + w^2) and vertical
// equilibrium 2 k (l - L0) w / l + P = 0 gives the exact path
//     P(w) = 2 k (L0 / sqrt(1 + w^2) - 1) w,
// with limit points where dP/dw = 2 k (L0 / (1 + w^2)^{3/2} - 1) = 0: w* = +-sqrt(L0^{2/3} - 1),
// P(w*) = +-2 k (L0^{2/3} - 1) w*. Between them E_ww = -dP/dw < 0: one negative eigenvalue.
// E_xx = 2 k (1 + (1 - L0/l) w^2) / l^2 > 0 on the whole path (no bifurcation).
struct Truss {
  static constexpr double k = 1.0, h = 0.5;
  const double L0 = std::sqrt(1.0 + h * h);
  Eigen::MatrixX3d x0 = Eigen::MatrixX3d::Zero(3, 3);
  toy::SpringTerm bars{k, 1.0};
  toy::LoadTerm load{Eigen::Vector3d::Zero()};
  toy::NanBelowTerm barrier;
  std::unique_ptr<Assembler> assembler;
  explicit Truss(double z_min = -1e9) : barrier(z_min) {
    x0 << -1.0, 0.0, 0.0, 0.0, 0.0, h, 1.0, 0.0, 0.0;
    std::vector<FixedDof> fixed;
    for (int v : {0, 2})
      for (int c = 0; c < 3; ++c) fixed.push_back({ControlId(v), c, x0(v, c)});
    fixed.push_back({ControlId(1), 1, 0.0});
    assembler = std::make_unique<Assembler>(
        3, std::vector<discretisation::ElementBasis>{toy::linear_triangle(0, 1, 2, 0)},
        std::vector<discretisation::ElementBasis>{},
        std::vector<assembly::TermBinding>{{&bars, std::nullopt}, {&load, std::nullopt},
                                           {&barrier, std::nullopt}},
        fixed);
  }
  SetParameter setter() {
    return [this](double p, State&) { load.set_force(Eigen::Vector3d(0.0, 0.0, -3.0 * p)); };
  }
  double path_load(double w) const { return 2.0 * k * (L0 / std::sqrt(1.0 + w * w) - 1.0) * w; }
  double w_star() const { return std::sqrt(std::pow(L0, 2.0 / 3.0) - 1.0); }
  double p_max() const { return path_load(w_star()); }
  /// The apex height w < -h where P(w) = p > 0 (P decreases monotonically in w there).
  double w_after_snap(double p) const {
    double lo = -10.0, hi = -h;  // P(lo) > p > P(hi) = 0
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (path_load(mid) > p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

/// Options of a ramp from 0 to 2 P_max (beyond the first limit point: reachable only by
/// snapping), first step 0.1 P_max, largest 0.2 P_max: for ArcLengthOptions and
/// LoadSteppingOptions alike.
template <class Options>
Options ramp_to_twice_the_maximum(const Truss& t) {
  Options o;
  o.start = 0.0;
  o.end = 2.0 * t.p_max();
  o.initial_step = 0.1 * t.p_max();
  o.max_step = 0.2 * t.p_max();
  return o;
}

TEST(ArcLength, AStopDuringTheCorrectorThrowsInterrupted) {
  Truss t;
  std::atomic<int> flag{0};
  NewtonOptions no;
  no.stop = StopToken(&flag);
  NewtonSolver newton(*t.assembler, no);
  State s = t.assembler->make_state(t.x0);
  int points = 0;
  // Set after the third point, as a signal would be: a later corrector reads it.
  EXPECT_THROW(continue_arc_length(newton, s, ramp_to_twice_the_maximum<ArcLengthOptions>(t),
                                   t.setter(),
                                   [&](const ArcLengthPoint&, State&) {
                                     if (++points == 3) flag = 15;
                                   }),
               Interrupted);
  EXPECT_EQ(points, 3);
}

TEST(ArcLength, TrussSnapThroughFollowsTheExactPathThroughBothLimitPoints) {
  Truss t;
  NewtonSolver newton(*t.assembler);
  State s = t.assembler->make_state(t.x0);
  const auto o = ramp_to_twice_the_maximum<ArcLengthOptions>(t);
  std::vector<double> p, w, x;
  std::vector<int> negative;
  const ArcLengthResult r = continue_arc_length(
      newton, s, o, t.setter(), [&](const ArcLengthPoint& pt, State& st) {
        p.push_back(pt.parameter);
        w.push_back(st.x(1, 2));
        x.push_back(st.x(1, 0));
        negative.push_back(pt.newton.inertia.negative);
      });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.limit_points, 2);
  EXPECT_EQ(r.failed_attempts, 0);
  // Ends at exactly p = end on the snapped branch (w < -h), at the independently bisected w.
  EXPECT_EQ(p.back(), o.end);
  EXPECT_NEAR(w.back(), t.w_after_snap(o.end), 1e-9);
  EXPECT_NEAR(s.x(1, 2), w.back(), 0.0);
  // Every point lies on the exact path, symmetric.
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i], t.path_load(w[i]), 1e-9 * t.p_max()) << "point " << i;
    EXPECT_NEAR(x[i], 0.0, 1e-9) << "point " << i;
  }
  // The parameter turns around: up to (nearly) P_max, down to (nearly) -P_max, up to the end.
  const double p_top = *std::max_element(p.begin(), p.begin() + p.size() / 2);
  const double p_bottom = *std::min_element(p.begin(), p.end());
  EXPECT_GT(p_top, 0.97 * t.p_max());
  EXPECT_LE(p_top, t.p_max() * (1.0 + 1e-12));
  EXPECT_LT(p_bottom, -0.97 * t.p_max());
  EXPECT_GE(p_bottom, -t.p_max() * (1.0 + 1e-12));
  // w decreases monotonically along the path (it is the path's natural parameter here).
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_LT(w[i], w[i - 1]) << "point " << i;
  // Inertia: one negative eigenvalue exactly between the limit points (|w| < w*).
  int unstable = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (std::abs(std::abs(w[i]) - t.w_star()) < 1e-6) continue;
    EXPECT_EQ(negative[i], std::abs(w[i]) < t.w_star() ? 1 : 0) << "point " << i << " w " << w[i];
    unstable += std::abs(w[i]) < t.w_star();
  }
  EXPECT_GE(unstable, 3);
}

TEST(ArcLength, LoadControlJumpsAcrossTheLimitPointWhereArcLengthFollowsIt) {
  // Load stepping (inertia-controlled Newton) to the same end: it cannot follow the falling
  // part of the path, so it reaches the snapped branch (w < -h) from w > 0 in one step.
  Truss t;
  NewtonSolver newton(*t.assembler);
  State s = t.assembler->make_state(t.x0);
  const auto o = ramp_to_twice_the_maximum<LoadSteppingOptions>(t);
  std::vector<double> w;
  const LoadSteppingResult r =
      ramp_parameter(newton, s, o, t.setter(), [&](const LoadStep&, State& st) { w.push_back(st.x(1, 2)); });
  ASSERT_TRUE(r.completed) << r.message;
  int jumps = 0;
  for (std::size_t i = 1; i < w.size(); ++i) jumps += w[i - 1] > 0.0 && w[i] < -t.h;
  EXPECT_EQ(jumps, 1);
  // No state on the unstable part |w| < w* (that is what arc length adds).
  for (double wi : w) EXPECT_GT(std::abs(wi), t.w_star() * (1.0 - 1e-6)) << wi;
  EXPECT_NEAR(w.back(), t.w_after_snap(o.end), 1e-8);
}

TEST(ArcLength, BelowTheMinimumStepTheLastConvergedPointIsKept) {
  // The energy is NaN below z = -0.01 (toy barrier): the path cannot be followed past it.
  Truss t(-0.01);
  NewtonSolver newton(*t.assembler);
  State s = t.assembler->make_state(t.x0);
  auto o = ramp_to_twice_the_maximum<ArcLengthOptions>(t);
  o.min_step = 1e-3 * t.p_max();
  double last_p = 0.0;
  const ArcLengthResult r = continue_arc_length(newton, s, o, t.setter(),
                                                [&](const ArcLengthPoint& pt, State&) { last_p = pt.parameter; });
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.message.find("below the minimum"), std::string::npos) << r.message;
  EXPECT_GT(r.failed_attempts, 0);
  EXPECT_EQ(r.limit_points, 1);
  // The state is the last converged point: finite, on the path, above the barrier, at p.
  ASSERT_TRUE(s.x.allFinite());
  EXPECT_GE(s.x(1, 2), -0.01);
  EXPECT_EQ(r.parameter, last_p);
  EXPECT_NEAR(last_p, t.path_load(s.x(1, 2)), 1e-9 * t.p_max());
}

// A constrained problem whose relaxation passes change it: the apex C of the triangle
// A = (-1, 0, 0), B = (1, 0, 0), C = (0, y, z) (x held; starts at (0, h, 0)) keeps the area
// sqrt(y^2 + z^2) = h (a global constraint, multiplier lambda), so C moves on a circle about
// the x axis; a dead load p pushes it down (-z); an anchor k/6 |x - X|^2 per control point
// ties it to the reference X, and relax() re-references X = x, like the previous-step
// stabilisation of a vesicle. Every pass moves C further down the circle by about 3 p / k
// (the passes have no fixed point while p > 0), until the energy is NaN below z_min (toy
// barrier) and the pass fails; the path itself cannot pass the barrier either.
struct AnchoredApex {
  static constexpr double k = 10.0, h = 1.0, z_min = -0.05;
  Eigen::MatrixX3d x0 = Eigen::MatrixX3d::Zero(3, 3);
  toy::AnchorTerm anchor{k};
  toy::LoadTerm load{Eigen::Vector3d::Zero()};
  toy::AreaTerm area;
  toy::NanBelowTerm barrier{z_min};
  std::unique_ptr<Assembler> assembler;
  AnchoredApex() {
    x0 << -1.0, 0.0, 0.0, 0.0, h, 0.0, 1.0, 0.0, 0.0;
    std::vector<FixedDof> fixed;
    for (int v : {0, 2})
      for (int c = 0; c < 3; ++c) fixed.push_back({ControlId(v), c, x0(v, c)});
    fixed.push_back({ControlId(1), 0, 0.0});
    assembler = std::make_unique<Assembler>(
        3, std::vector<discretisation::ElementBasis>{toy::linear_triangle(0, 1, 2, 0)},
        std::vector<discretisation::ElementBasis>{},
        std::vector<assembly::TermBinding>{{&anchor, std::nullopt}, {&load, std::nullopt},
                                           {&barrier, std::nullopt}},
        fixed, std::vector<assembly::GlobalConstraint>{{"area", &area, h, std::nullopt}});
  }
  SetParameter setter() {
    return [this](double p, State&) { load.set_force(Eigen::Vector3d(0.0, 0.0, -3.0 * p)); };
  }
  /// |F| of the extended residual [dE/du + C lambda; G - G0] at s for load p.
  double residual(const State& s, double p) {
    State t = s;
    setter()(p, t);
    assembly::SystemValues v = assembler->make_values();
    assembler->assemble(t, assembly::AssemblyRequest{true, false}, v);
    Eigen::VectorXd r = v.gradient + t.multipliers[0] * v.constraint_gradients.col(0);
    return std::hypot(r.norm(), v.constraint_values[0] - h);
  }
};

/// Re-referencing passes (what the previous-step stabilisation's relaxation does, in its
/// simplest form): re-reference to state.x and re-solve until a pass starts settled, at most
/// max_passes; a failed pass takes its re-reference back and ends the passes.
ArcRelaxation rereferencing(int max_passes, bool secant_before_passes = false) {
  ArcRelaxation relax;
  relax.secant_before_passes = secant_before_passes;
  relax.relax = [max_passes](State& s, const RelaxationPasses& passes) {
    RelaxedPoint out;
    for (int pass = 0; pass < max_passes; ++pass) {
      const State before = s;
      Assembler::rereference(s);
      PassSolve again = passes.solve(s);
      if (!again.converged) {
        out.relaxed = false;
        out.note = "relaxation pass " + std::to_string(pass + 1) + " did not converge (" +
                   again.result.message + ")";
        s = before;  // its X too: the reference back where the point is in equilibrium
        passes.restore(s);
        return out;
      }
      ++out.passes;
      out.iterations += again.result.iterations;
      const bool settled = again.result.iterations == 0 || again.start_relative <= 1e-5;
      out.last = std::move(again.result);
      if (settled) return out;
    }
    out.relaxed = false;
    out.note = "still moving after " + std::to_string(max_passes) + " relaxation passes";
    return out;
  };
  return relax;
}

TEST(ArcLength, EveryPointIsAnEquilibriumOfTheProblemAsLeftWhenAPassFails) {
  // Arc length hands back points it continues from (hyperplane, secant), so each
  // must be an equilibrium of the problem as left, reference included. A failed relaxation
  // pass used to keep the point before it but not its reference (X already re-referenced):
  // that point was off the path by the whole anchor force, |F| = p. The start now gets the
  // passes too (at fixed p = start).
  AnchoredApex t;
  NewtonSolver newton(*t.assembler);
  State s = t.assembler->make_state(t.x0);
  ArcLengthOptions o;
  o.start = 0.02;  // p > 0 at the start: its passes move C, as a vesicle's do
  o.end = 0.2;
  o.initial_step = 0.01;
  o.max_step = 0.01;
  o.min_step = 1e-4;
  int failed_passes = 0, start_passes = -1;
  std::vector<double> residuals;
  const ArcLengthResult r = continue_arc_length(
      newton, s, o, t.setter(),
      [&](const ArcLengthPoint& pt, State& st) {
        if (start_passes < 0) start_passes = pt.passes;
        failed_passes += pt.relax_note.find("did not converge") != std::string::npos;
        residuals.push_back(t.residual(st, pt.parameter));
        EXPECT_GE(st.x(1, 2), AnchoredApex::z_min) << "p " << pt.parameter;
      },
      rereferencing(2));
  std::printf("anchored apex: %zu points, %d failed passes, last p %.5f: %s\n", residuals.size(),
              failed_passes, r.parameter, r.message.c_str());
  EXPECT_EQ(start_passes, 2);  // neither converges while p > 0 (no fixed point)
  EXPECT_GT(failed_passes, 0);  // the barrier is reached in a pass: what this test is about
  ASSERT_GE(residuals.size(), 3u) << r.message;
  for (std::size_t i = 0; i < residuals.size(); ++i)
    EXPECT_LT(residuals[i], 1e-9) << "point " << i;
  // The state handed back last is the last point, in equilibrium at its parameter.
  EXPECT_LT(t.residual(s, r.parameter), 1e-9);
}

TEST(ArcLength, SecantBeforeThePassesHasNoFalseLimitPoints) {
  // The anchored apex again: each problem of the sequence (one reference X) has a monotonic
  // path (C slides down its circle as p grows), but every pass moves C further down the
  // hyperplane. The secant through the points after their passes carries that drift and
  // reports limit points where none is (measured: 18 before the barrier); the secant to the
  // corrected point before the passes (both ends on one problem's path) reports none.
  auto run = [](bool before) {
    AnchoredApex t;
    NewtonSolver newton(*t.assembler);
    State s = t.assembler->make_state(t.x0);
    ArcLengthOptions o;
    o.start = 0.02;
    o.end = 0.2;
    o.initial_step = 0.01;
    o.max_step = 0.01;
    o.min_step = 1e-4;
    return continue_arc_length(newton, s, o, t.setter(), {}, rereferencing(2, before));
  };
  const ArcLengthResult after = run(false), before = run(true);
  std::printf("anchored apex: limit points %d (secant after the passes), %d (before), %zu / %zu "
              "points\n",
              after.limit_points, before.limit_points, after.points.size(), before.points.size());
  EXPECT_GT(after.limit_points, 0);
  EXPECT_EQ(before.limit_points, 0);
  ASSERT_GE(before.points.size(), 3u) << before.message;
  for (std::size_t i = 1; i < before.points.size(); ++i)
    EXPECT_GT(before.points[i].tangent_parameter, 0.0) << "point " << i;
}

TEST(ArcLength, MultiColumnKktSolveMatchesSingleSolves) {
  // Indefinite K with one constraint: solve_columns (one factorisation, 2 right-hand sides)
  // against KktSolver::solve without inertia control, column by column.
  const int n = 8;
  const Eigen::MatrixXd k = testing::shifted_laplacian(n, 0.5);  // one negative eigenvalue
  assembly::SparsePattern pattern;
  Eigen::VectorXd values;
  testing::to_sparse(k, pattern, values);
  Eigen::MatrixXd c = Eigen::MatrixXd::Ones(n, 1);
  Eigen::MatrixXd rx(n, 2), rc(1, 2);
  for (int i = 0; i < n; ++i) rx.row(i) << std::sin(1.0 + i), std::cos(2.0 * i);
  rc << 0.3, -0.7;
  KktSolver kkt(pattern);
  const KktColumns cols = kkt.solve_columns(values, c, rx, rc);
  ASSERT_TRUE(cols.ok) << cols.failure;
  KktOptions plain;
  plain.inertia_control = false;
  for (int j = 0; j < 2; ++j) {
    const KktSolution one = kkt.solve(values, c, rx.col(j), rc.col(j), plain);
    ASSERT_TRUE(one.ok) << one.failure;
    EXPECT_LT((cols.dx.col(j) - one.dx).norm(), 1e-12 * one.dx.norm());
    EXPECT_NEAR(cols.dlambda(0, j), one.dlambda[0], 1e-12 * std::abs(one.dlambda[0]));
    // And the dense KKT system itself.
    Eigen::MatrixXd kkt_dense = Eigen::MatrixXd::Zero(n + 1, n + 1);
    kkt_dense.topLeftCorner(n, n) = k;
    kkt_dense.topRightCorner(n, 1) = c;
    kkt_dense.bottomLeftCorner(1, n) = c.transpose();
    Eigen::VectorXd rhs(n + 1);
    rhs << -rx.col(j), -rc.col(j);
    const Eigen::VectorXd exact = kkt_dense.fullPivLu().solve(rhs);
    EXPECT_LT((cols.dx.col(j) - exact.head(n)).norm(), 1e-10 * exact.norm());
  }
  EXPECT_EQ(cols.reduced_negative, kkt.constrained_inertia(values, c).negative);
}

}  // namespace
}  // namespace memshell::solver
