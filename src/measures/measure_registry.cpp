// The list of measure types (measure_registry.h).
#include "memshell/measures/measure_registry.h"

namespace memshell::measures {

// One per file src/measures/<type>_measure.cpp; declared here because the list is their
// only reader.
MeasureKind reaction_force_measure();
MeasureKind displacement_measure();
MeasureKind max_h_measure();
MeasureKind min_h_measure();
MeasureKind footprint_radius_measure();
MeasureKind symmetry_measure();
MeasureKind area_measure();
MeasureKind volume_measure();
MeasureKind tube_radius_measure();
MeasureKind rim_asymmetry_measure();
MeasureKind delta_h_median_measure();
MeasureKind coat_area_measure();
MeasureKind neck_axis_ratio_measure();
MeasureKind neck_offset_measure();
MeasureKind neck_ring_radius_measure();
MeasureKind axial_skewness_measure();

std::vector<MeasureKind> measure_kinds() {
  return {reaction_force_measure(),   displacement_measure(),    max_h_measure(),
          min_h_measure(),            footprint_radius_measure(), symmetry_measure(),
          area_measure(),             volume_measure(),           tube_radius_measure(),
          rim_asymmetry_measure(),    delta_h_median_measure(),   coat_area_measure(),
          neck_axis_ratio_measure(),  neck_offset_measure(),      neck_ring_radius_measure(),
          axial_skewness_measure()};
}

const MeasureKind* find_measure_kind(const std::vector<MeasureKind>& kinds,
                                     const std::string& type) {
  for (const auto& k : kinds)
    if (k.type == type) return &k;
  return nullptr;
}

}  // namespace memshell::measures
