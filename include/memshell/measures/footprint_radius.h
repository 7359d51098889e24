#pragma once
// Footprint of a rim on a nearly flat patch (the membrane footprint of a Piezo1 dome,
// docs/tutorials/piezo.md): along rays from the rim centre, the radius where the
// out-of-plane displacement u = z - z_ref has fallen to `fraction` of its rim value u_rim
// (Haselwandter & MacKinnon 2018 call the region inside it the footprint). Each ray is
// sampled on the height field of the limit surface and the first crossing of
// u = fraction * u_rim is interpolated linearly between samples.

#include <Eigen/Core>

#include "memshell/measures/height_field.h"

namespace memshell::measures {

struct Footprint {
  double mean = 0.0;  ///< mean crossing radius over the rays that cross (nm)
  double min = 0.0;   ///< smallest crossing radius (nm)
  double max = 0.0;   ///< largest crossing radius (nm)
  int rays = 0;       ///< rays with a crossing (the others never fall below the threshold)
};

/// @param[in] field     height field of the (deformed) surface, z in nm
/// @param[in] centre    rim centre in the xy plane (nm)
/// @param[in] r_start   first sampled radius (nm; e.g. the rim radius)
/// @param[in] r_end     last sampled radius (nm; e.g. the outer rim radius)
/// @param[in] z_ref     height the displacement is measured from (nm; e.g. the outer rim's)
/// @param[in] u_rim     displacement at the rim, z_rim - z_ref (nm, either sign, != 0)
/// @param[in] fraction  threshold as a fraction of u_rim, in (0, 1)
/// @param[in] rays      number of equally spaced ray angles, >= 1
/// @param[in] samples   samples per ray, >= 2
Footprint footprint_radius(const HeightField& field, const Eigen::Vector2d& centre, double r_start,
                           double r_end, double z_ref, double u_rim, double fraction,
                           int rays = 64, int samples = 1000);

}  // namespace memshell::measures
