// [[measure]] type = "neck_axis_ratio": the ratio >= 1 of the principal axes of the tube's
// cross-section over the band of tube_radius (neck_shape.h): 1 when axisymmetric, a/b for an
// elliptic section.
#include "memshell/measures/tube_band.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const auto n = band_neck_shape(in, r);
  return n ? n->axis_ratio : 1.0;
}

}  // namespace

MeasureKind neck_axis_ratio_measure() {
  return {.type = "neck_axis_ratio",
          .help = "ratio ≥ 1 of the principal axes of the tube's cross-section, from its "
                  "second area moments over the band between `above_base` and `below_tip` "
                  "around `axis`; 1 when axisymmetric, a/b for an elliptic section",
          .parameters = tube_band_parameters(),
          .selection = Selection::axis,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
