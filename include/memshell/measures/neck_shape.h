#pragma once
// Shape of the cross-section of a tube at a given height (the neck of a constricted tube,
// docs/tutorials/constriction.md): area-equivalent radius and the ratio of principal axes,
// from the second area moments of the enclosed cross-section, measured on the limit surface.
//
// The moments come from the divergence theorem on the slab of the enclosed volume between
// the heights h_c - w and h_c + w (h = (x - axis_point)·axis): with a field F perpendicular
// to the axis, the planar caps of the slab carry no flux, so
//   ∫_slab f dV = ∫_band F·n dA,   div F = f,   F ⟂ axis,
// and only the band of the surface enters. With (u, v) coordinates in the plane ⟂ axis:
//   V = ∫ ½(u n_u + v n_v) dA,  S_u = ∫ ½u² n_u dA,  S_v = ∫ ½v² n_v dA,
//   I_uu = ∫ ⅓u³ n_u dA,  I_vv = ∫ ⅓v³ n_v dA,  I_uv = ∫ ½u² v n_u dA,
// the second moments about the centroid J = I/V − c cᵀ (c = S/V), and
//   axis_ratio = √(λ_max(J) / λ_min(J))   (= a/b exactly for an elliptic section a, b;
//                                          1 when axisymmetric),
//   radius     = 2V / ∫ n·ρ̂ dA   (ρ̂ the unit vector away from the axis; R for a round
//                                  section, between b and a for an ellipse),
//   offset     = |c|              (the centroid's distance from the axis: the lateral shift
//                                  of a buckled neck; 0 when axisymmetric),
//   centred_radius = radius with ρ̂ taken from the centroid instead of the axis (the ring
//                                  radius of a neck that has moved off the axis).
// All are ratios of integrals over the same quadrature points: the band's effective height
// (points are kept by height, so it is not exactly 2w) cancels.

#include <Eigen/Core>

#include "memshell/discretisation/loop_surface.h"

namespace memshell::measures {

struct NeckShape {
  double radius = 0.0;      ///< nm: 2V / ∫ n·ρ̂ dA (header comment)
  double axis_ratio = 1.0;  ///< √(λ_max/λ_min) of the section's second area moments (>= 1)
  double major = 0.0;       ///< nm: semi-axis 2√λ_max (a for an ellipse)
  double minor = 0.0;       ///< nm: semi-axis 2√λ_min (b for an ellipse)
  double offset = 0.0;      ///< nm: distance of the section's centroid from the axis
  double centred_radius = 0.0;  ///< nm: `radius` about the centroid (header comment)
  double band_area = 0.0;   ///< nm^2: surface area of the band
};

/// Cross-section of the tube at height `height` (header comment).
/// @param[in] surface     limit surface at the current control points (nm); normals either
///                        all outward or all inward (the sign cancels)
/// @param[in] axis_point  a point on the tube axis (nm); heights are measured from it
/// @param[in] axis        tube direction (normalised here)
/// @param[in] height      h_c, centre of the band (nm)
/// @param[in] half_width  w > 0, half height of the band (nm)
NeckShape neck_shape(const discretisation::LoopSurface& surface,
                     const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis,
                     double height, double half_width);

}  // namespace memshell::measures
