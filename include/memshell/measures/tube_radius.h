#pragma once
// Radius of a tether (a membrane tube pulled out of a flat patch), measured on the limit
// surface: the area-weighted mean distance of the surface from the tube axis over a band of
// heights away from both ends of the tube,
//   R = ∫_band |x_perp| dA / ∫_band dA,   band: h_base + above_base <= h <= h_tip - below_tip,
// h = (x - axis_point)·axis the height along the axis, h_base = 0 (the plane of the flat
// patch through axis_point) and h_tip the largest height of the surface. The band leaves out
// the hemispherical cap at the tip and the catenoid-like neck at the base (both of width a
// few R0 = ½√(kB/γ), Derényi et al. 2002, kB = 2κ), where the surface is not a cylinder.
// Used by the `tube_radius` measure (measures.h; docs/tutorials/tether.md).

#include <limits>

#include <Eigen/Core>

#include "memshell/discretisation/loop_surface.h"

namespace memshell::measures {

struct TubeRadius {
  double radius = 0.0;      ///< nm: mean distance from the axis over the band (0: empty band)
  double tip_height = 0.0;  ///< nm: largest height h_tip of the surface along the axis
  double band_low = 0.0;    ///< nm: lower height of the band
  double band_high = 0.0;   ///< nm: upper height of the band
  double band_area = 0.0;   ///< nm^2: limit-surface area in the band
  double spread = 0.0;      ///< nm: area-weighted standard deviation of the distance in the band
};

/// Mean tube radius over the height band (header comment), by the element quadrature of the
/// current limit surface.
/// @param[in] surface     limit surface at the current control points (nm)
/// @param[in] axis_point  a point on the tube axis in the plane of the flat patch (nm)
/// @param[in] axis        tube direction (normalised here), pointing from the patch to the tip
/// @param[in] above_base  band starts this far above the base plane (nm, >= 0)
/// @param[in] below_tip   band ends this far below the tip (nm, >= 0)
/// @param[in] max_distance  only surface points within this distance of the axis count (nm;
///                          infinity: all), e.g. to leave out a flat patch inside the band
TubeRadius tube_radius(const discretisation::LoopSurface& surface,
                       const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis,
                       double above_base, double below_tip,
                       double max_distance = std::numeric_limits<double>::infinity());

}  // namespace memshell::measures
