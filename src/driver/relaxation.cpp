// The relaxation passes of a step (relaxation.h).
#include "memshell/driver/relaxation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "memshell/assembly/assembler.h"

namespace memshell::driver {

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// The multiplier step below which a failed pass ends the passes (relaxation.h).
constexpr double kMinDamping = 1.0 / 64.0;

}  // namespace

/// Per-step counters of relax().
struct Relaxation::StepState {
  bool stabilisation_settled = false;  // a re-referencing pass started in equilibrium
  bool stabilisation_blocked = false;  // a pass failed: no more re-references this step
  bool stabilisation_capped = false;   // the last allowed re-reference still moved
  bool just_failed = false;
  double damping = 1.0;  // of the multiplier updates
  std::vector<double> area_before;
  std::vector<physics::QuadratureField> rims_before;
};

Relaxation::Relaxation(scene::Scene& scene, RelaxationLimits limits, Log log, StopToken stop)
    : scene_(scene), limits_(limits), log_(std::move(log)), stop_(std::move(stop)) {
  follows_ = scene_.stabilisation_follows_steps() && scene_.stabilisation_modulus() > 0.0;
  if (!follows_) limits_.stabilisation_passes = 0;
}

int Relaxation::max_passes() const {
  const bool fields = scene_.has_local_area() || scene_.has_rim_multipliers();
  return std::max(limits_.stabilisation_passes, fields ? limits_.multiplier_updates : 0);
}

void Relaxation::rereference_in_place(assembly::State& state) {
  scene_.set_reference_configuration(state.x);
  if (scene_.rereferences_state()) assembly::Assembler::rereference(state);
}

void Relaxation::rereference(assembly::State& state) {
  reference_ = state.x;
  rereference_in_place(state);
}

void Relaxation::set_reference(const Eigen::MatrixX3d& x) {
  reference_ = x;
  scene_.set_reference_configuration(x);
}

Relaxation::Pass Relaxation::pending(const StepState& st, const RelaxationReport& r,
                                     int pass) const {
  Pass now;
  now.stabilisation = limits_.stabilisation_passes > 0 && !st.stabilisation_settled &&
                      !st.stabilisation_blocked &&
                      r.rereferences < limits_.stabilisation_passes;
  now.area = scene_.has_local_area() && r.area_updates < limits_.multiplier_updates &&
             (r.area_error > limits_.area_tolerance || (pass == 0 && scene_.has_weak_local_area()));
  now.rims = scene_.has_rim_multipliers() && r.rim_updates < limits_.multiplier_updates &&
             !r.rim_error.met;
  return now;
}

void Relaxation::apply(const Pass& now, StepState& st, RelaxationReport& r,
                       assembly::State& s) {
  if (now.stabilisation) {
    previous_reference_ = reference_ ? *reference_ : s.X;
    reference_ = s.x;
    rereference_in_place(s);
    ++r.rereferences;
  }
  if ((now.area || now.rims) && !st.just_failed) st.damping = std::min(1.0, 2.0 * st.damping);
  // lambda <- lambda_before + damping (update - lambda_before)
  const auto damp = [&](const std::vector<double>& before, std::vector<double> lambda) {
    for (std::size_t q = 0; q < lambda.size(); ++q)
      lambda[q] = before[q] + st.damping * (lambda[q] - before[q]);
    return lambda;
  };
  if (now.area) {
    st.area_before = scene_.local_area_field()->values();
    scene_.local_area_field()->update(s);
    if (st.damping < 1.0)
      scene_.local_area_field()->set_values(
          damp(st.area_before, scene_.local_area_field()->values()));
    ++r.area_updates;
  }
  if (now.rims) {
    st.rims_before = scene_.rim_field()->fields();
    const std::vector<double> before = scene_.rim_field()->values();
    scene_.rim_field()->update(s);
    if (st.damping < 1.0)
      scene_.rim_field()->set_values(damp(before, scene_.rim_field()->values()));
    ++r.rim_updates;
  }
  st.just_failed = false;
}

void Relaxation::undo(const Pass& now, StepState& st, RelaxationReport& r, assembly::State& s) {
  if (now.stabilisation) {
    assembly::State back = s;
    back.x = *previous_reference_;
    rereference_in_place(back);  // the reference back where s is in equilibrium
    s.X = back.X;
    reference_ = previous_reference_;
    --r.rereferences;
    st.stabilisation_blocked = true;
  }
  if (now.area) {
    scene_.local_area_field()->set_values(st.area_before);
    --r.area_updates;
  }
  if (now.rims) {
    scene_.rim_field()->set_fields(st.rims_before);
    --r.rim_updates;
  }
  if (now.area || now.rims) st.damping *= 0.5;
  st.just_failed = true;
}

void Relaxation::measure(std::size_t step, RelaxationReport& r, const assembly::State& s) const {
  const double i = static_cast<double>(step);
  if (scene_.has_local_area()) {
    r.area_error = scene_.local_area_field()->error(s);
    log_.debug(fmt("step %.0f: Uzawa update %.0f, max |J - 1| = %.3e, ", i, r.area_updates,
                   r.area_error) +
               fmt("mean multiplier %.6g pN/nm", scene_.local_area_field()->mean()));
  }
  if (scene_.has_rim_multipliers()) {
    r.rim_error = scene_.rim_field()->condition_error(s);
    log_.debug(fmt("step %.0f: rim multiplier update %.0f, max |<s>| = %.3e, ", i,
                   r.rim_updates, r.rim_error.slope) +
               fmt("max |<x - x*>| = %.3e nm, max |l_slope| = %.4g pN", r.rim_error.position,
                   scene_.rim_field()->max_slope_multiplier()));
  }
}

void Relaxation::finish(std::size_t step, const StepState& st, RelaxationReport& r,
                        const assembly::State& s) const {
  const std::string at = "step " + std::to_string(step) + ": ";
  if (st.stabilisation_capped) {
    r.relaxed = false;
    r.notes.push_back(at + "the in-plane stabilisation was still moving after the last of " +
                      std::to_string(limits_.stabilisation_passes + 1) +
                      " passes (raise material.stabilisation.passes)");
  }
  if (scene_.has_local_area()) {
    r.area_error = scene_.local_area_field()->error(s);
    if (r.area_error > limits_.area_tolerance) {
      r.relaxed = false;
      r.notes.push_back(at + "local area J = 1 not reached after " +
                        std::to_string(r.area_updates) +
                        fmt(" Uzawa updates (max |J - 1| = %.3e > %.1e; raise "
                            "constraints.area_modulus)",
                            r.area_error, limits_.area_tolerance));
      log_.warning(r.notes.back());
    }
  }
  if (scene_.has_rim_multipliers()) {
    r.rim_error = scene_.rim_field()->condition_error(s);
    if (!r.rim_error.met) {
      r.relaxed = false;
      r.notes.push_back(
          at + "rim conditions not met after " + std::to_string(r.rim_updates) +
          fmt(" multiplier updates (max |<s>| = %.3e, max |<x - x*>| = %.3e nm; raise "
              "boundary.N.position_penalty, boundary.N.penalty or boundary.N.tolerance)",
              r.rim_error.slope, r.rim_error.position));
      log_.warning(r.notes.back());
    }
  }
}

RelaxationReport Relaxation::relax(std::size_t step, assembly::State& state,
                                   const solver::RelaxationPasses& passes) {
  RelaxationReport r;
  StepState st;
  if (scene_.has_local_area()) r.area_error = scene_.local_area_field()->error(state);
  if (scene_.has_rim_multipliers()) r.rim_error = scene_.rim_field()->condition_error(state);
  const int cap = max_passes();
  if (cap <= 0) return r;
  for (int pass = 0;; ++pass) {
    stop_.throw_if_stopped();
    const Pass now = pending(st, r, pass);
    if (!now.any()) break;
    if (pass >= cap) {
      r.relaxed = false;
      r.notes.push_back("step " + std::to_string(step) + ": still moving after " +
                        std::to_string(cap) + " relaxation passes");
      break;
    }
    const assembly::State before = state;  // in equilibrium with the problem before apply()
    apply(now, st, r, state);
    solver::PassSolve again = passes.solve(state);
    if (!again.converged) {
      const std::string what =
          now.stabilisation ? "stabilisation pass " + std::to_string(r.rereferences + 1)
          : now.area        ? "local area Uzawa update " + std::to_string(r.area_updates)
                            : "rim multiplier update " + std::to_string(r.rim_updates);
      r.relaxed = false;
      r.notes.push_back(what + " of step " + std::to_string(step) + " did not converge (" +
                        again.result.message + "); undone, the passes go on without "
                        "re-references and with half the multiplier step");
      log_.warning(r.notes.back());
      state = before;
      undo(now, st, r, state);
      passes.restore(state);
      if (st.damping < kMinDamping) break;
      continue;
    }
    ++r.passes;
    r.iterations += again.result.iterations;
    const bool settled =
        again.result.iterations == 0 || again.start_relative <= limits_.settled_residual;
    r.last = std::move(again.result);
    if (now.stabilisation) {
      st.stabilisation_settled = settled;
      st.stabilisation_capped =
          !settled && r.rereferences == limits_.stabilisation_passes;
    }
    measure(step, r, state);
  }
  finish(step, st, r, state);
  return r;
}

solver::RelaxationPasses Relaxation::fixed_parameter(solver::NewtonSolver& newton) {
  solver::RelaxationPasses p;
  p.solve = [&newton](assembly::State& s) {
    solver::PassSolve out;
    out.result = newton.solve(s);
    out.converged = out.result.converged();
    out.start_relative =
        out.result.history.empty() ? 0.0 : out.result.history.front().relative_residual;
    return out;
  };
  p.restore = [](assembly::State&) {};  // the parameter did not move
  return p;
}

solver::ArcRelaxation Relaxation::arc_length_hook(const std::size_t* step) {
  solver::ArcRelaxation hook;
  if (max_passes() <= 0) return hook;
  // The secant before the passes where they change the problem beyond the reference (the
  // local area's multipliers: arc_length.h); the re-reference alone keeps the secant after.
  hook.secant_before_passes = scene_.has_local_area();
  hook.relax = [this, step](assembly::State& s, const solver::RelaxationPasses& passes) {
    last_ = relax(*step, s, passes);
    solver::RelaxedPoint out;
    out.passes = last_.passes;
    out.iterations = last_.iterations;
    out.relaxed = last_.relaxed;
    if (!last_.notes.empty()) out.note = last_.notes.front();
    out.last = last_.last;
    return out;
  };
  return hook;
}

}  // namespace memshell::driver
