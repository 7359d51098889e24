#pragma once
// The Piezo1 footprint measures of a case (docs/tutorials/piezo.md) on a flat patch
// in the plane z = 0 with a rim (the dome edge, selected by the measure's loop) and an
// outer boundary loop (the reservoir): the current limit surface is sampled as a height
// field (height_field.h), the displacement is u = z - z_outer with z_outer the mean height
// of the outer loop's limit points, and
//  - footprint_radius: mean over 64 rays of the radius where u has fallen to `fraction`
//    (default 0.1) of its rim value (footprint_radius.h);
//  - rim_asymmetry: on the circle `offset` nm outside the rim, mode 0: (max u - min u) /
//    mean u; mode m > 0: the cos(m theta) amplitude of u over its mean (rim_asymmetry.h).
// The rim centre is the mean of the rim's reference limit points; radii are in the xy plane.

#include "memshell/scene/case.h"
#include "memshell/scene/scene.h"

namespace memshell::scene {

/// footprint_radius of measure m (nm). The scene's surface must be at the state to measure.
/// Throws Error if the patch has no second boundary loop.
double footprint_radius_measure(const Scene& scene, const Measure& m);

/// rim_asymmetry of measure m (dimensionless).
double rim_asymmetry_measure(const Scene& scene, const Measure& m);

}  // namespace memshell::scene
