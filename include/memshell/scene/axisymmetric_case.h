#pragma once
// A case file read as an axisymmetric problem (docs/axisymmetric.md, "From a case file"):
// the one place that reads the case model for `memshell run --axisymmetric`. A case maps when
// its mesh is a disk or an annulus about the z axis, its rims carry conditions that hold a
// full circle, and its load is a displacement of a centred patch or the slope of a rim; the
// first key that breaks the symmetry (or that the 1D solver has no counterpart for) is named
// in an InputError.

#include <string>
#include <utility>
#include <vector>

#include "memshell/axisymmetric/problem.h"
#include "memshell/scene/case_file.h"

namespace memshell::scene {

/// A measure of the case evaluated on the meridian.
struct AxisymmetricMeasure {
  enum class Kind {
    inner_height,  ///< z of the inner end (a centred displacement point: the tip)
    outer_height,  ///< z of the outer end (a displacement point on the outer rim)
    inner_force,   ///< axial force on the inner end (reaction on the displaced patch)
    outer_force,   ///< its opposite, held by the outer rim
    tube_radius,   ///< mean radius over [above_base, z_tip - below_tip]
    footprint,     ///< axisymmetric::footprint_radius at `fraction`
    zero,          ///< a symmetry-breaking amplitude: 0 by construction
    area,          ///< nm^2
    coat_area,     ///< int of the coat's share (H0 - H0_out)/(H0_in - H0_out) dA (nm^2)
    max_H,         ///< 1/nm
    min_H,         ///< 1/nm
  };
  std::string name;
  Kind kind = Kind::zero;
  double above_base = 0.0;
  double below_tip = 0.0;
  double fraction = 0.1;
  double cap_radius = 0.0;  ///< area: the flat patch inside the inner rim counts too (nm)
};

struct AxisymmetricCase {
  std::string name;
  std::string description;
  std::string file;
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set KEY=VALUE, in order
  axisymmetric::Problem problem;  ///< at the first value of the continuation
  axisymmetric::Load load = axisymmetric::Load::inner_height;
  std::vector<double> parameters;  ///< the continuation's values in the case's units
  std::vector<double> loads;       ///< the same in the load's units (nm, rad, ...)
  std::vector<AxisymmetricMeasure> measures;
  std::vector<std::string> skipped_measures;  ///< names of measures with no 1D counterpart
  double cap_radius = 0.0;  ///< a rigid flat patch inside the inner rim (nm): in area and energy
  double tolerance = 1e-6;  ///< the 1D collocation tolerance
  int every = 1;            ///< write steps/*.vtp every N steps (the last one always), output.every
  std::string parameter_key;  ///< continuation.parameter as the case wrote it
  /// continuation.method = "arc_length": pseudo-arc-length from loads.front() to loads.back(),
  /// the step control of [continuation.arc_length] in the parameter's units (`scale` unused).
  bool arc_length = false;
  model::Continuation::ArcLength arc;
  /// A neck narrower than this (nm) has closed: the symmetric branch ends there (a pinch-off).
  /// 1e-4 of the outer radius: the narrowest neck that reopens on the budding branches is
  /// 0.24 nm of 400 nm.
  double pinch_radius = 0.0;
  double direction_z = 1.0;  ///< the displacement load's sign along z (inner_height)

  /// The case's parameter value of a load value (the inverse of the mapping of `loads`).
  double parameter_of(double load) const;
};

/// Maps a loaded case; throws InputError naming the first key that is not axisymmetric.
AxisymmetricCase axisymmetric_case(const LoadedCase& loaded);

}  // namespace memshell::scene
