#pragma once
// [[measure]]: quantities reported per step; the schema and the parser.

#include <string>
#include <vector>

#include "memshell/model/key_schema.h"
#include "memshell/model/region_selector.h"

namespace memshell::model {

/// [[measure]]: a quantity reported per step (summary.json measures, history.csv column).
struct Measure {
  enum class Type {
    reaction_force,
    displacement,
    max_H,
    min_H,
    footprint_radius,
    symmetry,
    area,
    volume,
    tube_radius,
    rim_asymmetry,
    delta_h_median,
    coat_area,
    neck_axis_ratio,
    neck_offset,
    neck_ring_radius,
    axial_skewness
  };
  Type type = Type::displacement;
  std::string name;  ///< column name (default: the type)
  RegionSelector where;
  enum class Component { x, y, z, normal, magnitude };
  Component component = Component::z;
  /// tube_radius (tube_radius.h): the height band starts above_base above the base plane
  /// and ends below_tip below the tip (nm); the axis is the selector's `axis`/`axis_point`.
  double above_base = 0.0;
  double below_tip = 0.0;
  /// footprint_radius (rim_measures.h): u has fallen to this fraction of its rim value.
  double fraction = 0.1;
  /// rim_asymmetry (rim_measures.h): sampling circle this far outside the rim (nm), and the
  /// Fourier mode reported (0: (max - min) / mean).
  double offset = 1.0;
  int mode = 0;
};

struct Case;

SectionSchema measure_schema();
/// Parse every [[measure]] entry (their keys' lines are recorded in c).
std::vector<Measure> parse_measures(const std::vector<Section>& entries, Case& c);
std::string to_string(Measure::Type t);

}  // namespace memshell::model
