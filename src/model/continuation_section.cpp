#include "memshell/model/continuation_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/overrides.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

namespace {

/// [continuation.arc_length] and the rules of method = "arc_length" (continuation notes).
Continuation::ArcLength parse_arc_length(const Section& s, const Continuation& k, int steps) {
  s.forbid("values", "does not apply to method = \"arc_length\" (the path decides the parameter "
                     "values); give 'start' and 'stop'");
  s.forbid("adaptive", "does not apply to method = \"arc_length\" (always adaptive; see "
                       "[continuation.arc_length])");
  const double span = std::abs(k.values.back() - k.values.front());
  if (!(span > 0.0)) s.fail("stop", "method = \"arc_length\" needs stop != start");
  const SectionSchema schema = arc_length_schema();
  const Section a = s.table("arc_length", schema);
  Continuation::ArcLength out;
  out.initial_step = a.has("initial_step") ? a.real("initial_step") : span / steps;
  out.min_step = a.has("min_step") ? a.real("min_step")
                                   : out.initial_step * std::pow(0.5, k.max_cutbacks);
  out.max_step = a.has("max_step") ? a.real("max_step") : span;
  out.max_steps = a.integer("max_steps");
  out.scale = a.has("scale") ? a.real("scale") : 0.0;
  const std::string at = a.has("initial_step") ? "initial_step" : "min_step";
  if (out.min_step > out.initial_step)
    a.fail(at, "min_step (" + std::to_string(out.min_step) + ") must not exceed initial_step (" +
                   std::to_string(out.initial_step) + ")");
  if (out.initial_step > out.max_step)
    a.fail(a.has("max_step") ? "max_step" : "initial_step",
           "initial_step (" + std::to_string(out.initial_step) + ") must not exceed max_step (" +
               std::to_string(out.max_step) + ")");
  return out;
}

}  // namespace

SectionSchema continuation_schema() {
  SectionSchema s{.path = "continuation",
                  .help =
                      "The sequence of solved states. Without `parameter`, `steps` load "
                      "steps ramp the loads that have a `ramp` (load factor 1/steps, ..., "
                      "1). With `parameter`, that number of the case is set to each value "
                      "in turn."};
  s.keys = {
      {.name = "parameter",
       .kinds = kind_string,
       .help = "Dotted key of a number in this case, e.g. `constraints.tension`, "
               "`constraints.pressure`, `material.kB`, `material.kG`, "
               "`material.H0_field.value_inside`, `load.0.value`, `boundary.0.angle_deg`"},
      {.name = "values", .kinds = kind_real_array, .help = "Explicit parameter values, in order"},
      {.name = "start", .kinds = kind_real, .help = "First parameter value"},
      {.name = "stop", .kinds = kind_real, .help = "Last parameter value"},
      {.name = "steps",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Number of increments: with start/stop, steps + 1 values from start to stop",
       .min = 1.0,
       .max = 1000000.0},
      {.name = "adaptive",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "Cut the step back (and grow it again) when Newton fails"},
      {.name = "method",
       .kinds = kind_string,
       .default_value = "\"load\"",
       .help = "`load`: parameter stepping; `arc_length`: pseudo-arc-length through limit points",
       .allowed = {"load", "arc_length"}},
      {.name = "max_cutbacks",
       .kinds = kind_integer,
       .default_value = "8",
       .help = "adaptive: halvings of a step before giving up",
       .min = 0.0},
      {.name = "branch_switch",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "At a bifurcation found by the stability analysis (solver.stability), leave the "
               "branch along the crossing mode. Load stepping: perturb the state along the "
               "unstable mode and re-solve with inertia control (finds a stable state nearby). "
               "Arc length: follow the bifurcating branch from the located critical point, "
               "stable or not (docs/stability.md)"},
      {.name = "branch_amplitude",
       .kinds = kind_real,
       .default_value = "0.1",
       .help = "branch_switch: largest control-point displacement of the perturbation (arc "
               "length: of the first predictor on the new branch), in mean edge lengths",
       .min = 0.0,
       .min_exclusive = true},
  };
  s.notes = "With `parameter`, give `values` or `start` + `stop` (+ `steps`). "
            "`method = \"arc_length\"` needs `parameter` with `start` + `stop` (the path may "
            "turn back in between; `steps` sets the default first step |stop − start|/steps) "
            "and takes its step control from `[continuation.arc_length]`; `adaptive` does not "
            "apply to it.";
  s.keys.push_back({.name = "arc_length",
                    .kinds = kind_table,
                    .help = "method = arc_length: step control of the pseudo-arc-length "
                            "continuation"});
  return s;
}

SectionSchema arc_length_schema() {
  SectionSchema s{.path = "continuation.arc_length",
                  .help =
                      "Pseudo-arc-length continuation (docs/solver.md \"Pseudo-arc-length "
                      "continuation\"): steps are lengths of the path in the scaled metric "
                      "ds² = |du|²/θ² + dp², in the units of the ramped parameter, so that a "
                      "step moves the parameter by about its length where the shape changes "
                      "little and the control points by about θ times it at a limit point. The "
                      "step grows by 1.5 after a step that took at most 4 corrector "
                      "iterations and is halved after a failed one."};
  s.keys = {
      {.name = "initial_step",
       .kinds = kind_real,
       .unit = "parameter units",
       .help = "First step; default |stop − start| / steps",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "min_step",
       .kinds = kind_real,
       .unit = "parameter units",
       .help = "The run stops (exit 3, last converged point kept) when a failing step is cut "
               "below this; default initial_step / 2^max_cutbacks",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "max_step",
       .kinds = kind_real,
       .unit = "parameter units",
       .help = "Largest step; default |stop − start|",
       .min = 0.0,
       .min_exclusive = true},
      {.name = "max_steps",
       .kinds = kind_integer,
       .default_value = "200",
       .help = "Converged points after the start: the run ends there (status converged, "
               "the reason says that `stop` was not reached) if `stop` is not reached before",
       .min = 1.0},
      {.name = "scale",
       .kinds = kind_real,
       .unit = "nm per parameter unit",
       .help = "θ of the metric; default |du/dp| (2-norm over the free dofs) at the start",
       .min = 0.0,
       .min_exclusive = true},
  };
  s.notes = "min_step ≤ initial_step ≤ max_step.";
  return s;
}

Continuation parse_continuation(const Section& s, const toml::table& table, const Case& c) {
  Continuation k;
  k.adaptive = s.boolean("adaptive");
  k.method = s.string("method") == "arc_length" ? Continuation::Method::arc_length
                                                : Continuation::Method::load;
  k.max_cutbacks = s.integer("max_cutbacks");
  k.branch_switch = s.boolean("branch_switch");
  k.branch_amplitude = s.real("branch_amplitude");
  const int steps = s.integer("steps");
  if (k.method != Continuation::Method::arc_length && s.has("arc_length"))
    s.fail("arc_length", "applies only to method = \"arc_length\"");
  if (!s.has("parameter")) {
    if (k.method == Continuation::Method::arc_length)
      s.fail("method", "\"arc_length\" needs 'parameter' (the dotted key of the number to "
                       "continue in) with 'start' and 'stop'");
    for (const char* key : {"values", "start", "stop"})
      s.forbid(key, "needs 'parameter' (the dotted key of the number to ramp)");
    // Load factor t = i/steps; the unloaded state t = 0 is the initial configuration.
    for (int i = 1; i <= steps; ++i) k.values.push_back(static_cast<double>(i) / steps);
    return k;
  }
  k.parameter = s.string("parameter");
  const toml::node* target = find_key_path(table, k.parameter);
  if (k.parameter.rfind("continuation", 0) == 0)
    s.fail("parameter", "the continuation cannot ramp its own keys");
  if (!target)
    s.fail("parameter", "'" + k.parameter +
                            "' is not a key of this case; name a number that the case sets, "
                            "e.g. constraints.tension or load.0.value");
  if (!target->is_floating_point() && !target->is_integer())
    s.fail("parameter", "'" + k.parameter + "' is not a number");
  if (target->is_integer())
    s.fail("parameter",
           "'" + k.parameter + "' is an integer key; only real-valued keys can be ramped");
  // A ramped load's value is already stepped by its own ramp.
  const auto parts = split_key_path(k.parameter);
  if (parts.size() == 3 && parts[0] == "load" && parts[2] == "value") {
    const auto i = array_index(parts[1]);
    if (i && *i < c.loads.size() && c.loads[*i].ramp)
      s.fail("parameter", "load[" + parts[1] + "] has a 'ramp'; ramp it either there or here");
  }
  const bool has_values = s.has("values");
  const bool has_range = s.has("start") || s.has("stop");
  if (has_values && has_range)
    s.fail(s.has("start") ? "start" : "stop", "give either 'values' or 'start'/'stop', not both");
  if (has_values) {
    s.forbid("steps", "is implied by 'values'");
    k.values = s.reals("values");
    if (k.values.empty()) s.fail("values", "values must not be empty");
  } else if (has_range) {
    s.require("start");
    s.require("stop");
    const double a = s.real("start"), b = s.real("stop");
    for (int i = 0; i <= steps; ++i) k.values.push_back(a + (b - a) * i / steps);
  } else {
    throw InputError("'parameter' needs 'values' or 'start' + 'stop' (+ 'steps')", s.file(),
                     s.key_path("parameter"), s.line("parameter"));
  }
  if (k.method == Continuation::Method::arc_length)
    k.arc_length = parse_arc_length(s, k, steps);
  return k;
}

}  // namespace memshell::model
