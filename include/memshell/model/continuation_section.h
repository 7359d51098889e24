#pragma once
// [continuation] with [continuation.arc_length]: the ramped parameter and its path;
// the schemas and the parser.

#include <string>
#include <vector>

#include "memshell/model/key_schema.h"

namespace memshell::model {

/// [continuation]: which number is ramped and how.
struct Continuation {
  enum class Method { load, arc_length };
  std::string parameter;  ///< dotted case key ("constraints.tension", "load[0].value"), "" = load
                          ///< factor only
  std::vector<double> values;  ///< the parameter values, in order (steps values if parameter is "")
  bool adaptive = false;
  Method method = Method::load;
  int max_cutbacks = 8;
  /// At a detected bifurcation, perturb along the critical mode and re-solve with inertia
  /// control (docs/stability.md); amplitude = branch_amplitude * mean edge length.
  bool branch_switch = false;
  double branch_amplitude = 0.1;
  /// method = arc_length: [continuation.arc_length] (solver/arc_length.h). Steps are scaled
  /// arc lengths in parameter units; the path runs from values.front() to values.back().
  struct ArcLength {
    double initial_step = 0.0;  ///< first step (parameter units)
    double min_step = 0.0;      ///< give up below this step
    double max_step = 0.0;      ///< largest step; 0 = |stop - start|
    int max_steps = 200;        ///< converged points before the run stops
    double scale = 0.0;         ///< theta (nm per parameter unit); 0 = |du/dp| at the start
  } arc_length;
};

struct Case;

SectionSchema continuation_schema();
SectionSchema arc_length_schema();
/// Parse [continuation]; `table` is the whole case (the parameter must name one of its
/// real keys) and c the sections parsed so far (a ramped load cannot be ramped twice).
Continuation parse_continuation(const Section& s, const toml::table& table, const Case& c);

}  // namespace memshell::model
