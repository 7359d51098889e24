#pragma once
// One kind of [[measure]] (the case file's `type = "max_H"`, ...): what the case model needs
// to read and check an entry of that type (its name, help, keys and selector), and the one
// function that evaluates it on a converged state (measure_input.h). Every kind is one
// small file src/measures/<type>_measure.cpp; the registry (measure_registry.h) lists them.
// The header is light on purpose: the case model reads the declarations (model ->
// measures) and never evaluates.

#include <optional>
#include <string>
#include <vector>

namespace memshell::measures {

class MeasureInput;
struct MeasureRequest;

/// A number a measure type takes from its [[measure]] entry (beyond type, name, component
/// and the selector). Measures take only numbers; the case model turns these into its key
/// schema and reads them.
struct MeasureParameter {
  std::string name{};
  bool integer = false;       ///< an integer key (else a real)
  std::string default_value{};  ///< in TOML value syntax ("0.1", "0")
  std::string unit{};         ///< "nm", "" for dimensionless
  std::string help{};
  std::optional<double> min{};  ///< inclusive unless min_exclusive
  bool min_exclusive = false;
  std::optional<double> max{};  ///< inclusive
};

/// Which region selector a measure type takes, checked by the case model and resolved by the
/// scene into the request (measure_input.h).
enum class Selection {
  none,    ///< the whole surface; selector keys are accepted and not read
  region,  ///< required, any kind (the request's `reaction` sums over it)
  point,   ///< required, `point = [x, y, z]`: one vertex (the request's `vertex`)
  axis,    ///< optional: all (the z axis through the origin) or `axis` (+ axis_point, radius)
  loop,    ///< required, a boundary loop (the request's `loop`)
};

/// Component of a vector measure: x, y, z, along the reference limit normal, or the length.
enum class Component { x, y, z, normal, magnitude };

struct MeasureKind {
  std::string type{};  ///< the case file's `type`, and the default column name
  std::string help{};  ///< one sentence for the case reference, with the unit
  std::vector<MeasureParameter> parameters{};
  Selection selection = Selection::none;
  bool uses_component = false;  ///< reads the `component` key
  /// The value on the state (finite; the caller checks).
  double (*evaluate)(const MeasureInput& input, const MeasureRequest& request) = nullptr;
};

}  // namespace memshell::measures
