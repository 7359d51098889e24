// Load stepping through the listed parameter values (load_stepping_path.h).
#include "memshell/driver/load_stepping_path.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "memshell/driver/critical_point_location.h"
#include "memshell/driver/stability_check.h"
#include "memshell/model/load_section.h"

namespace memshell::driver {

namespace {

std::string fmt(const char* f, double a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

}  // namespace

LoadSteppingPath::LoadSteppingPath(const PathContext& context)
    : ctx_(context), c_(context.loaded.model) {
  options_.start = 0.0;
  options_.end = 1.0;
  options_.initial_step = 1.0;  // the whole step first; cut back only on failure
  options_.max_step = 1.0;
  options_.cutback = 0.5;
  options_.min_step = std::pow(0.5, c_.continuation.max_cutbacks) * (1.0 - 1e-12);
  options_.growth = c_.continuation.adaptive ? 1.5 : 2.0;
  options_.solve_at_start = false;
  options_.extrapolate = true;
  // Load factor 0 (the unloaded start) for load stepping without a ramped parameter.
  model::Case start = c_;
  for (auto& l : start.loads) l.value = model::load_magnitude(l, 0.0);
  previous_ = c_.continuation.parameter.empty() ? ctx_.scene.parameters(start)
                                                : ctx_.scene.parameters(ctx_.step_cases.front());
  // The start satisfies the constraints at its own area and volume: ramp the targets from
  // there, so that a cut-back of the first step moves gradually (e.g. a reduced volume 0.99
  // imposed on an ellipsoid of v = 0.9986).
  previous_["area_target"] = {ctx_.scene.initial_area()};
  previous_["volume_target"] = {ctx_.scene.initial_volume()};
}

std::size_t LoadSteppingPath::total_steps() const { return c_.continuation.values.size(); }

double LoadSteppingPath::parameter_shown(std::size_t i) const {
  return c_.continuation.values[i];
}

bool LoadSteppingPath::last_step(std::size_t i) const { return i + 1 == total_steps(); }

void LoadSteppingPath::resume_after(std::size_t steps) {
  if (steps == 0) return;
  previous_ = ctx_.scene.parameters(ctx_.step_cases[steps - 1]);
  ctx_.scene.apply_case(ctx_.step_cases[steps - 1]);
}

StepSolution LoadSteppingPath::solve(std::size_t i, assembly::State& state) {
  StepSolution step;
  step.start = state;
  step.parameter = c_.continuation.values[i];
  step.target = ctx_.scene.parameters(ctx_.step_cases[i]);
  scene::Scene& scene = ctx_.scene;
  Relaxation& relaxation = ctx_.relaxation;
  const solver::LoadSteppingResult lr = solver::ramp_parameter(
      ctx_.newton, state, options_,
      [&](double p, assembly::State&) { scene.apply(interpolate(previous_, step.target, p)); },
      [&](const solver::LoadStep& st, assembly::State& s) {
        step.iterations += st.newton.iterations;
        step.last = st.newton;
        relaxation.rereference(s);
      },
      ctx_.newton_log);
  if (!lr.completed)
    throw StepFailed("step " + std::to_string(i) + " (parameter " +
                         fmt("%g", c_.continuation.values[i]) + ") did not converge: " + lr.message,
                     step.last.relative_residual);
  scene.apply_case(ctx_.step_cases[i]);
  step.relaxation = relaxation.relax(i, state, Relaxation::fixed_parameter(ctx_.newton));
  step.iterations += step.relaxation.iterations;
  if (step.relaxation.last) step.last = *step.relaxation.last;
  if (relaxation.stabilisation_follows_steps()) relaxation.rereference(state);
  step.series_time = step.parameter;
  return step;
}

void LoadSteppingPath::after_stability(std::size_t i, assembly::State& state, StepSolution& step,
                                       std::optional<scene::StateStability>& stability,
                                       const std::optional<scene::StateStability>& previous,
                                       std::size_t record_index, StabilityCheck& check) {
  if (stability && previous && i > 0) {
    // A critical point between the steps: located by re-solves at fixed load factor inside
    // the step, each from the step's start with its reference.
    CrossingSteps s;
    s.step = i;
    s.record_index = record_index;
    s.p0 = c_.continuation.values[i - 1];
    s.p1 = c_.continuation.values[i];
    s.from = &previous_;
    s.to = &step.target;
    s.start = &step.start;
    s.a = &*previous;
    s.end = &state;
    s.b = &*stability;
    s.reference = scene::CrossingReference::step_start;
    if (auto crossing = locate_crossing(ctx_.scene, ctx_.newton, c_, s, ctx_.log)) {
      step.critical = crossing->record;
      const auto& pairs = stability->pairs;
      if (c_.continuation.branch_switch &&
          crossing->located.classification.type == solver::CriticalType::bifurcation &&
          pairs.ok && pairs.values.size() > 0 && pairs.values[0] < 0.0)
        branch_switch(i, state, step, stability, check);
    }
  }
  // The negative count of the Hessian the smallest eigenvalues come from, after the
  // stabilisation's re-reference (step_stability.h): equal to negative_eigenvalues unless a
  // mode is within the stabilisation's prestress of zero.
  if (stability && c_.solver.eigenvalues > 0 && ctx_.relaxation.stabilisation_follows_steps() &&
      ctx_.scene.update() == model::SolverSettings::Update::full)
    step.measures.emplace_back("negative_rereferenced",
                               static_cast<double>(stability->negative_here));
  previous_ = step.target;
}

void LoadSteppingPath::branch_switch(std::size_t i, assembly::State& state, StepSolution& step,
                                     std::optional<scene::StateStability>& stability,
                                     StabilityCheck& check) {
  // Perturb along the most unstable mode of the step's end state and minimise.
  const scene::BranchSwitch bs =
      scene::switch_branch(ctx_.newton, state, stability->pairs.vectors.col(0),
                           c_.continuation.branch_amplitude * ctx_.scene.edge_length());
  step.iterations += bs.iterations;
  if (!bs.converged) {
    ctx_.log.warning("branch switch at step " + std::to_string(i) + " failed (" +
                     bs.newton.message + "); staying on the unstable branch");
    return;
  }
  state = bs.state;
  step.last = bs.newton;
  ctx_.relaxation.rereference(state);
  stability = check.reanalyse(state, step.parameter, step.last);
  char buf[128];
  std::snprintf(buf, sizeof buf, ": along %+.0f x mode 0", bs.sign);
  ctx_.log.info("branch switch at step " + std::to_string(i) + buf +
                ", negative eigenvalues now " + std::to_string(stability->sample.negative) +
                fmt(", energy %.8g pN nm", step.last.energy.total));
}

}  // namespace memshell::driver
