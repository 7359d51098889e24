#pragma once
// What the Piezo1 footprint measures share (footprint_radius, rim_asymmetry;
// docs/tutorials/piezo.md): a flat patch in the plane z = 0 with a rim (the dome edge, the
// measure's loop) and an outer boundary loop (the reservoir). The displacement is
// u = z - z_outer with z_outer the mean height of the outer loop's limit points; the rim
// centre is the mean of the rim's reference limit points; radii are in the xy plane. The
// current limit surface is sampled as a height field (height_field.h).

#include <Eigen/Core>

#include "memshell/measures/height_field.h"
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

struct RimFrame {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double a = 0.0;      ///< mean projected rim radius, current (nm)
  double R = 0.0;      ///< mean projected outer radius, current (nm)
  double z_rim = 0.0;  ///< mean rim height (nm)
  double z_ref = 0.0;  ///< mean outer-loop height (nm)
};

/// The frame of the request's rim loop; the outer loop is the other loop of largest mean
/// reference radius. Throws Error if the patch has no second boundary loop.
RimFrame rim_frame(const MeasureInput& in, const MeasureRequest& r);

/// The current limit surface as a height field.
HeightField rim_height_field(const MeasureInput& in);

}  // namespace memshell::measures
