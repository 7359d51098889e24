// Adaptive load stepping: a ramp reaches the end and matches a direct solve; failed steps
// are cut back and retried; below the minimum step the last converged state is kept.

#include "memshell/solver/load_stepping.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "assembly/toy_terms.h"

namespace memshell::solver {
namespace {

using assembly::Assembler;
using assembly::FixedDof;
using assembly::State;
using discretisation::ControlId;

/// Pre-tensioned net, rim clamped, dead load p * f0 ramped by the parameter p.
struct Net {
  toy::Grid grid = toy::make_grid(6, 6);
  toy::SpringTerm springs{1.0, 0.7};
  toy::LoadTerm load{Eigen::Vector3d::Zero()};
  toy::NanBelowTerm barrier;
  std::unique_ptr<Assembler> assembler;
  Eigen::Vector3d f0{0.0, 0.0, -0.1};
  explicit Net(double z_min = -1e9) : barrier(z_min) {
    std::vector<FixedDof> fixed;
    for (int v : grid.boundary_vertices)
      for (int k = 0; k < 3; ++k) fixed.push_back({ControlId(v), k, grid.x(v, k)});
    assembler = std::make_unique<Assembler>(
        static_cast<int>(grid.x.rows()), grid.triangles, std::vector<discretisation::ElementBasis>{},
        std::vector<assembly::TermBinding>{{&springs, std::nullopt}, {&load, std::nullopt}, {&barrier, std::nullopt}},
        fixed);
  }
  SetParameter setter() {
    return [this](double p, State&) { load.set_force(p * f0); };
  }
  int centre() const { return grid.vertex(3, 3); }
};

TEST(LoadStepping, RampReachesTheEndAndMatchesADirectSolve) {
  Net net;
  NewtonSolver newton(*net.assembler);
  State s = net.assembler->make_state(net.grid.x);
  LoadSteppingOptions o;
  o.initial_step = 0.125;
  std::vector<double> seen;
  const LoadSteppingResult r = ramp_parameter(
      newton, s, o, net.setter(), [&](const LoadStep& step, State&) { seen.push_back(step.parameter); });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_DOUBLE_EQ(r.parameter, 1.0);
  ASSERT_EQ(seen.size(), r.steps.size());
  EXPECT_DOUBLE_EQ(seen.front(), 0.0);  // solve_at_start
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]);
  EXPECT_EQ(r.failed_attempts, 0);
  // Easy steps grow the increment: fewer steps than 1 / initial_step.
  EXPECT_LT(r.steps.size(), 1u + 8u);
  // Same equilibrium as one direct solve at full load.
  Net direct;
  direct.load.set_force(direct.f0);
  NewtonSolver newton2(*direct.assembler);
  State d = direct.assembler->make_state(direct.grid.x);
  ASSERT_TRUE(newton2.solve(d).converged());
  EXPECT_LT((s.x - d.x).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT(s.x(net.centre(), 2), -0.1);
}

TEST(LoadStepping, FailedStepsAreCutBackAndRetried) {
  Net net;
  NewtonOptions no;
  no.max_iterations = 3;  // a full-load step from flat needs more than this
  NewtonSolver newton(*net.assembler, no);
  State s = net.assembler->make_state(net.grid.x);
  LoadSteppingOptions o;
  o.initial_step = 1.0;
  o.easy_iterations = 2;
  const LoadSteppingResult r = ramp_parameter(newton, s, o, net.setter());
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_GT(r.failed_attempts, 0);
  EXPECT_GT(r.steps.size(), 2u);
  EXPECT_GT(r.steps[1].cutbacks, 0);
  EXPECT_DOUBLE_EQ(r.parameter, 1.0);
}

TEST(LoadStepping, MinimumStepFailureKeepsTheLastConvergedState) {
  // The energy is undefined (NaN) below z = -0.05: loads beyond the one that brings the
  // centre there have no admissible equilibrium.
  Net net(-0.05);
  NewtonSolver newton(*net.assembler);
  State s = net.assembler->make_state(net.grid.x);
  LoadSteppingOptions o;
  o.initial_step = 0.25;
  o.min_step = 1e-3;
  State last_output;
  const LoadSteppingResult r =
      ramp_parameter(newton, s, o, net.setter(), [&](const LoadStep&, State& st) { last_output = st; });
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.failure, NewtonStatus::converged);
  EXPECT_NE(r.message.find("below the minimum"), std::string::npos) << r.message;
  EXPECT_GT(r.parameter, 0.0);
  EXPECT_LT(r.parameter, 1.0);
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_GE(s.x.col(2).minCoeff(), -0.05);
  EXPECT_EQ(s.x, last_output.x);  // the returned state is the last converged one
}

}  // namespace
TEST(LoadStepping, SecantPredictorIsRejectedWhenItStartsFurtherFromEquilibrium) {
  // The load rises to p = 0.5 and falls back: at p = 0.75 the equilibrium is that of
  // p = 0.25, so the secant prediction x(0.5) + (x(0.5) - x(0.25)) starts further away than
  // x(0.5) itself and must be dropped; on the rising part it is kept.
  Net net;
  NewtonSolver newton(*net.assembler);
  State s = net.assembler->make_state(net.grid.x);
  LoadSteppingOptions o;
  o.initial_step = 0.25;
  o.growth = 1.0;
  std::vector<std::string> rejected;
  const Log log(
      [&](LogLevel, const std::string& m) {
        if (m.find("secant predictor rejected") != std::string::npos) rejected.push_back(m);
      },
      LogLevel::debug);
  const SetParameter tent = [&](double p, State&) { net.load.set_force(std::min(p, 1.0 - p) * net.f0); };
  const LoadSteppingResult r = ramp_parameter(newton, s, o, tent, {}, log);
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_EQ(rejected.size(), 1u);  // p = 0.75 only (p = 0.5 extrapolates the rise)
  EXPECT_NE(rejected.front().find("p = 0.75"), std::string::npos) << rejected.front();
  // The end (load 0) is the flat net again.
  EXPECT_LT((s.x - net.grid.x).lpNorm<Eigen::Infinity>(), 1e-9);
}

}  // namespace memshell::solver
