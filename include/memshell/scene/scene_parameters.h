#pragma once
// The numbers of a case that may change along a continuation (SceneParameters: one list of
// numbers per entry of continuation_parameters(), continuation_parameters.h), and what treats
// them all alike: interpolation between two steps (the load-step ramp and its cut-backs, arc
// length's parameters between the first and the last case) and the linearity check of arc
// length. A new continuation parameter is an entry of that list and nothing here.

#include <string_view>
#include <vector>

namespace memshell::scene {

struct SceneParameters {
  /// values[k]: the numbers of continuation_parameters()[k] (a scalar entry has one).
  std::vector<std::vector<double>> values;
  /// The numbers of the entry named `name` ("H0", "area_target", ...); Error if none.
  std::vector<double>& operator[](std::string_view name);
  const std::vector<double>& operator[](std::string_view name) const;
};

/// Linear interpolation a + t (b - a) of every number (same case structure).
SceneParameters interpolate(const SceneParameters& a, const SceneParameters& b, double t);

/// Largest difference between two parameter sets of the same case structure, relative to
/// the largest magnitude of each kind of number (the scalar entries together, each list on
/// its own); infinite if a list differs in length.
double parameter_mismatch(const SceneParameters& a, const SceneParameters& b);

}  // namespace memshell::scene
