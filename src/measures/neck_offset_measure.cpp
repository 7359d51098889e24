// [[measure]] type = "neck_offset": the distance (nm) of the centroid of the tube's
// cross-section over the band of tube_radius from the axis (neck_shape.h): the lateral shift
// of a buckled neck.
#include "memshell/measures/tube_band.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const auto n = band_neck_shape(in, r);
  return n ? n->offset : 0.0;
}

}  // namespace

MeasureKind neck_offset_measure() {
  return {.type = "neck_offset",
          .help = "distance of the centroid of that cross-section from `axis`, nm: the "
                  "lateral shift of a buckled neck; 0 when axisymmetric",
          .parameters = tube_band_parameters(),
          .selection = Selection::axis,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
