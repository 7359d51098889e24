// [[measure]] type = "neck_ring_radius": the radius (nm) of the tube's cross-section over
// the band of tube_radius about its own centroid (neck_shape.h): the ring radius of a neck
// that moved off the axis.
#include "memshell/measures/tube_band.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const auto n = band_neck_shape(in, r);
  return n ? n->centred_radius : 0.0;
}

}  // namespace

MeasureKind neck_ring_radius_measure() {
  return {.type = "neck_ring_radius",
          .help = "radius of that cross-section about its own centroid, 2V / ∫ n·ρ̂ dA with ρ̂ "
                  "from the centroid, nm: the ring radius of a neck that moved off the axis",
          .parameters = tube_band_parameters(),
          .selection = Selection::axis,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
