// Newton in a subspace (ReducedBasis + NewtonSolver::set_subspace; docs/solver.md
// "Normal-only updates on closed surfaces"): the reduced Hessian pattern and values against
// the dense product N^T K N, the reduced gradient and Hessian against finite differences of
// E(x0 + N s), and a subspace solve against the same problem with the other components
// fixed (an independent computation of the same equilibrium).

#include "memshell/solver/reduced_basis.h"

#include <cmath>
#include <memory>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "assembly/toy_terms.h"
#include "solver/spring_net.h"
#include "memshell/solver/newton.h"

namespace memshell::solver {
namespace {

using assembly::State;

/// The shared spring net (spring_net.h) on a 6 x 6 grid; optionally with the in-plane
/// components of every vertex held too.
struct Net : test::SpringNet {
  explicit Net(bool fix_in_plane) : SpringNet(6, {}, fix_in_plane) {}
};

/// Dense n_free x n_columns matrix of the basis (columns of N = expand of unit vectors).
Eigen::MatrixXd dense_basis(const ReducedBasis& b) {
  Eigen::MatrixXd n(b.full_size(), b.size());
  Eigen::VectorXd e, col;
  for (int j = 0; j < b.size(); ++j) {
    e = Eigen::VectorXd::Unit(b.size(), j);
    b.expand(e, col);
    n.col(j) = col;
  }
  return n;
}

Eigen::MatrixXd dense_upper(const assembly::SparsePattern& p, const Eigen::VectorXd& v) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(p.size, p.size);
  for (int j = 0; j < p.size; ++j)
    for (int k = p.column_starts[j]; k < p.column_starts[j + 1]; ++k)
      m(p.row_indices[k], j) = m(j, p.row_indices[k]) = v[k];
  return m;
}

/// Random unit directions, one held column.
void random_directions(ReducedBasis& b, int held) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int j = 0; j < b.size(); ++j) {
    if (j == held) {
      b.hold(j);
      continue;
    }
    b.set_direction(j, Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  }
}

TEST(ReducedBasis, HessianIsTheDenseProductAndHeldColumnsAreIdentityRows) {
  Net net(false);
  ReducedBasis b(*net.assembler);
  ASSERT_EQ(b.size(), net.assembler->free_dof_count() / 3);  // interior points: 3 free dofs
  const int held = 3;
  random_directions(b, held);
  State s = net.assembler->make_state(net.grid.x);
  s.x.col(2).array() += 0.05 * s.x.col(0).array() * s.x.col(1).array();  // off the plane
  auto v = net.assembler->make_values();
  net.assembler->assemble(s, {true, true}, v);
  Eigen::VectorXd kr;
  b.reduce_hessian(v.hessian, kr);
  const Eigen::MatrixXd N = dense_basis(b);
  const Eigen::MatrixXd K = dense_upper(net.assembler->pattern(), v.hessian);
  Eigen::MatrixXd expected = N.transpose() * K * N;
  const Eigen::MatrixXd got = dense_upper(b.pattern(), kr);
  double diag = 0.0;
  for (int j = 0; j < b.size(); ++j)
    if (j != held) diag = std::max(diag, std::abs(expected(j, j)));
  expected(held, held) = diag;  // the scaled identity row of a held column
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff());
  // Every entry of the product lies in the pattern (got reproduces it exactly), and the
  // pattern couples only control points of a common element: 6 x 6 grid interior = 25
  // points, each with itself and at most 6 neighbours.
  EXPECT_LE(b.pattern().nonzeros(), 25 + 25 * 6 / 2 + 25);
  Eigen::VectorXd gr;
  b.reduce(v.gradient, gr);
  EXPECT_LT((gr - N.transpose() * v.gradient).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(gr[held], 0.0);
}

// Reduced gradient and Hessian against central differences of E(x0 + N s): the reduction
// is exact because N is constant within a solve.
TEST(ReducedBasis, GradientAndHessianMatchFiniteDifferences) {
  Net net(false);
  ReducedBasis b(*net.assembler);
  random_directions(b, -1);
  State s0 = net.assembler->make_state(net.grid.x);
  s0.x.col(2).array() += 0.05 * s0.x.col(0).array() * s0.x.col(1).array();
  auto v = net.assembler->make_values();
  net.assembler->assemble(s0, {true, true}, v);
  Eigen::VectorXd gr, kr;
  b.reduce(v.gradient, gr);
  b.reduce_hessian(v.hessian, kr);
  const Eigen::MatrixXd Kr = dense_upper(b.pattern(), kr);
  auto at = [&](const Eigen::VectorXd& s) {
    State t = s0;
    Eigen::VectorXd du;
    b.expand(s, du);
    net.assembler->add_to_free(du, 1.0, t.x);
    return t;
  };
  const double h = 1e-5;
  double g_err = 0.0, h_err = 0.0;
  for (int j = 0; j < b.size(); ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(b.size(), j);
    auto vp = net.assembler->make_values(), vm = net.assembler->make_values();
    net.assembler->assemble(at(e), {true, false}, vp);
    net.assembler->assemble(at(-e), {true, false}, vm);
    g_err = std::max(g_err, std::abs((vp.energy.total - vm.energy.total) / (2 * h) - gr[j]));
    // Column j of K_r from the difference of the reduced gradients N^T g(x0 +- h N e_j).
    Eigen::VectorXd gp, gm;
    b.reduce(vp.gradient, gp);
    b.reduce(vm.gradient, gm);
    h_err = std::max(h_err, ((gp - gm) / (2 * h) - Kr.col(j)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(g_err, 1e-8 * std::max(1.0, gr.cwiseAbs().maxCoeff()));
  EXPECT_LT(h_err, 1e-6 * Kr.cwiseAbs().maxCoeff());
}

// A subspace solve with every direction e_z is the problem with the in-plane components
// fixed: the same equilibrium, quadratic convergence, and the second pass starts in
// equilibrium (the directions do not change), so it needs no iteration.
TEST(NewtonSubspace, OutOfPlaneSubspaceEqualsTheProblemWithFixedInPlaneDofs) {
  Net free_net(false), fixed_net(true);
  NewtonSolver reference(*fixed_net.assembler);
  State expected = fixed_net.assembler->make_state(fixed_net.grid.x);
  ASSERT_TRUE(reference.solve(expected).converged());

  NewtonSolver newton(*free_net.assembler);
  SubspaceUpdate u;
  u.basis = std::make_shared<ReducedBasis>(*free_net.assembler);
  int refreshes = 0;
  u.refresh = [&](const State&, ReducedBasis& b) {
    ++refreshes;
    for (int j = 0; j < b.size(); ++j) b.set_direction(j, Eigen::Vector3d::UnitZ());
  };
  newton.set_subspace(u);
  State s = free_net.assembler->make_state(free_net.grid.x);
  const NewtonResult r = newton.solve(s);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_EQ(r.passes, 2);
  EXPECT_EQ(refreshes, 2);
  EXPECT_EQ(r.history.back().iteration, 0);  // the second pass: already in equilibrium
  EXPECT_LT((s.x - expected.x).cwiseAbs().maxCoeff(), 1e-10);
  // The in-plane force (outside the subspace) is what the reduced residual leaves out.
  EXPECT_GT(r.full_residual, 1e3 * r.residual);
  EXPECT_EQ(r.inertia.negative, 0);
  // Quadratic convergence in the first pass: rho_{k+1} <= C rho_k^2 above round-off.
  int pairs = 0;
  for (std::size_t k = 0; k + 1 < r.history.size(); ++k) {
    const double a = r.history[k].relative_residual, c = r.history[k + 1].relative_residual;
    if (r.history[k + 1].iteration == 0 || a > 1e-2 || c < 1e-13) continue;
    ++pairs;
    EXPECT_LT(c / (a * a), 10.0) << "iteration " << r.history[k].iteration;
  }
  EXPECT_GE(pairs, 1);
}

// A pass that fails (max_iterations) restores the state and names the pass.
TEST(NewtonSubspace, FailedPassRestoresTheStateAndNamesThePass) {
  Net net(false);
  NewtonOptions o;
  o.max_iterations = 1;
  NewtonSolver newton(*net.assembler, o);
  SubspaceUpdate u;
  u.basis = std::make_shared<ReducedBasis>(*net.assembler);
  u.refresh = [](const State&, ReducedBasis& b) {
    for (int j = 0; j < b.size(); ++j) b.set_direction(j, Eigen::Vector3d::UnitZ());
  };
  newton.set_subspace(u);
  State s = net.assembler->make_state(net.grid.x);
  const Eigen::MatrixX3d x0 = s.x;
  const NewtonResult r = newton.solve(s);
  EXPECT_EQ(r.status, NewtonStatus::max_iterations);
  EXPECT_NE(r.message.find("normal pass 1"), std::string::npos) << r.message;
  EXPECT_EQ((s.x - x0).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace memshell::solver
