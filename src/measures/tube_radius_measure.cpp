// [[measure]] type = "tube_radius": the mean distance (nm) from the axis of the limit
// surface in the height band between `above_base` and `below_tip` (tube_radius.h); the axis
// is the selector's cylinder (points within its radius), or z through the origin.
#include "memshell/measures/tube_band.h"
#include "memshell/measures/tube_radius.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const double above = r.value("above_base"), below = r.value("below_tip");
  return r.axis.radius ? tube_radius(in.surface(), r.axis.point, r.axis.direction, above, below,
                                     *r.axis.radius)
                             .radius
                       : tube_radius(in.surface(), r.axis.point, r.axis.direction, above, below)
                             .radius;
}

}  // namespace

MeasureKind tube_radius_measure() {
  return {.type = "tube_radius",
          .help = "mean distance from `axis` of the limit surface between `above_base` and "
                  "`below_tip`, nm",
          .parameters = tube_band_parameters(),
          .selection = Selection::axis,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
