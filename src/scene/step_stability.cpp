// Stability of converged steps and critical points inside a step (step_stability.h).
#include "memshell/scene/step_stability.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "memshell/solver/bordered_eigen_analysis.h"
#include "memshell/solver/grouped_order.h"
#include "memshell/solver/kkt_solver.h"

namespace memshell::scene {

StateStability analyse_state(const assembly::Assembler& assembler, const assembly::State& state,
                             double parameter, int negative, int count,
                             const StopToken& stop) {
  StateStability out;
  out.sample.parameter = parameter;
  out.sample.negative = negative;
  if (count <= 0) return out;
  assembly::SystemValues v = assembler.make_values();
  assembler.assemble(state, assembly::AssemblyRequest{true, true}, v);
  out.pairs = solver::smallest_eigenpairs(assembler.pattern(), v.hessian, v.constraint_gradients,
                                          {.count = count, .stop = stop});
  solver::KktSolver kkt(assembler.pattern());
  out.negative_here = kkt.constrained_inertia(v.hessian, v.constraint_gradients).negative;
  if (out.pairs.ok) out.sample.eigenvalues = out.pairs.values;
  return out;
}

StateStability analyse_gauged_state(const assembly::Assembler& assembler,
                                    const assembly::MeshGauge& gauge, double kappa,
                                    const assembly::State& state, double parameter, int negative,
                                    int count, const StopToken& stop) {
  StateStability out;
  out.sample.parameter = parameter;
  out.sample.negative = negative;
  if (count <= 0 || state.gauge.size() != gauge.rows()) return out;
  assembly::SystemValues v = assembler.make_values();
  assembler.assemble(state, assembly::AssemblyRequest{true, true}, v);
  Eigen::VectorXd c, jacobian, bordered;
  gauge.evaluate(state.x, kappa, c, &jacobian, &state.gauge, &v.hessian);
  gauge.extended_values(v.hessian, jacobian, bordered);
  out.pairs = solver::smallest_bordered_eigenpairs(
      gauge.extended_pattern(), bordered, gauge.rows(), v.constraint_gradients,
      solver::grouped_amd_order(gauge.extended_pattern(), gauge.extended_groups()),
      {.count = count, .stop = stop});
  if (out.pairs.ok) out.sample.eigenvalues = out.pairs.values;
  return out;
}

Eigen::VectorXd extended_residual(const assembly::Assembler& assembler,
                                  const assembly::State& state) {
  assembly::SystemValues v = assembler.make_values();
  assembler.assemble(state, assembly::AssemblyRequest{true, false}, v);
  const int n = assembler.free_dof_count();
  const int m = assembler.constraint_count();
  Eigen::VectorXd r(n + m);
  r.head(n) = v.gradient;
  for (int k = 0; k < m; ++k) {
    const double lambda = k < state.multipliers.size() ? state.multipliers[k] : 0.0;
    r.head(n) += lambda * v.constraint_gradients.col(k);
    r[n + k] = v.constraint_values[k] - assembler.constraint_target(k);
  }
  return r;
}

namespace {

struct Kept {
  double t;
  assembly::State state;
  StateStability stability;
};

}  // namespace

StepCritical analyse_crossing(Scene& scene, solver::NewtonSolver& newton,
                              const SceneParameters& from, const SceneParameters& to,
                              const assembly::State& start, const StateStability& a,
                              const assembly::State& end, const StateStability& b, int count,
                              bool locate, CrossingReference reference) {
  const bool rereference = reference == CrossingReference::step_start;
  const assembly::Assembler& assembler = scene.assembler();
  StepCritical out;
  std::vector<Kept> kept = {{0.0, start, a}, {1.0, end, b}};
  kept[0].stability.sample.parameter = 0.0;
  kept[1].stability.sample.parameter = 1.0;
  out.index = a.sample.negative >= 0 && b.sample.negative >= 0
                  ? std::min(a.sample.negative, b.sample.negative)
                  : 0;
  const int j = out.index;

  // Secant estimate from the two steps (used when not located).
  out.t = 0.5;
  if (j < a.sample.eigenvalues.size() && j < b.sample.eigenvalues.size()) {
    const double fa = a.sample.eigenvalues[j], fb = b.sample.eigenvalues[j];
    if ((fa < 0.0) != (fb < 0.0)) out.t = fa / (fa - fb);
  }
  if (locate) {
    // Re-solves start from a converged state a fraction of the step away: cap their Newton
    // iterations (a sample that fails only costs a bisection step). Restored below.
    const solver::NewtonOptions options = newton.options();
    solver::NewtonOptions capped = options;
    capped.max_iterations = std::min(options.max_iterations, 25);
    newton.set_options(capped);
    const solver::SampleAt sample = [&](double t) -> std::optional<solver::StabilitySample> {
      assembly::State trial = start;
      scene.apply(interpolate(from, to, t));
      if (rereference) scene.set_reference_configuration(start.x);
      const solver::NewtonResult nr = newton.solve(trial);
      if (!nr.converged()) return std::nullopt;
      const int negative = nr.inertia.known() ? nr.inertia.negative : -1;
      StateStability st =
          newton.gauge() ? analyse_gauged_state(assembler, *newton.gauge(), newton.gauge_scale(),
                                                trial, t, negative, count, options.stop)
                         : analyse_state(assembler, trial, t, negative, count, options.stop);
      kept.push_back({t, trial, st});
      return st.sample;
    };
    const solver::CriticalLocation loc = solver::locate_critical(
        kept[0].stability.sample, kept[1].stability.sample, sample, {.tolerance = 1e-3, .max_samples = 16});
    newton.set_options(options);
    out.samples = loc.samples;
    if (loc.ok) {
      out.t = loc.parameter;
      out.located = true;
    }
  }

  // The converged state nearest t with the crossing mode computed: its mode and dF/dt.
  const Kept* near = nullptr;
  for (const Kept& k : kept)
    if (k.stability.pairs.ok && j < k.stability.pairs.values.size() &&
        (!near || std::abs(k.t - out.t) < std::abs(near->t - out.t)))
      near = &k;
  if (near) {
    const solver::EigenResult& p = near->stability.pairs;
    out.eigenvalue = p.values[j];
    out.state = near->state;
    out.state_t = near->t;
    out.mode = p.vectors.col(j);
    out.mode_multipliers = p.multipliers.col(j);
    const double h = 1e-3;
    scene.apply(interpolate(from, to, near->t + h));
    const Eigen::VectorXd r_plus = extended_residual(assembler, near->state);
    scene.apply(interpolate(from, to, near->t - h));
    const Eigen::VectorXd r_minus = extended_residual(assembler, near->state);
    Eigen::VectorXd q(p.vectors.rows() + p.multipliers.rows());
    q << p.vectors.col(j), p.multipliers.col(j);
    out.classification = solver::classify_critical(q, (r_plus - r_minus) / (2.0 * h));
  } else {
    out.state = end;
  }
  scene.apply(to);
  if (rereference) scene.set_reference_configuration(end.x);
  return out;
}

BranchSwitch switch_branch(solver::NewtonSolver& newton, const assembly::State& state,
                           const Eigen::VectorXd& mode, double amplitude) {
  BranchSwitch out;
  const Eigen::MatrixX3d u = solver::mode_displacement(newton.assembler(), mode);
  const double umax = u.cwiseAbs().maxCoeff();
  if (!(umax > 0.0)) return out;
  const solver::NewtonOptions options = newton.options();
  solver::NewtonOptions minimise = options;
  minimise.linear.inertia_control = true;
  newton.set_options(minimise);
  for (double sign : {1.0, -1.0}) {
    assembly::State trial = state;
    trial.x += (sign * amplitude / umax) * u;
    out.newton = newton.solve(trial);
    out.iterations += out.newton.iterations;
    if (out.newton.converged()) {
      out.converged = true;
      out.state = std::move(trial);
      out.sign = sign;
      break;
    }
  }
  newton.set_options(options);
  return out;
}

}  // namespace memshell::scene
