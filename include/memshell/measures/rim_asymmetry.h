#pragma once
// Non-axisymmetry of the deformation around a rim (the Piezo1 dome edge,
// docs/tutorials/piezo.md): the out-of-plane displacement u(theta) = z - z_ref is
// sampled on the circle of radius `radius` about the rim centre (on the height field of the
// limit surface) and summarised as
//   range = (max u - min u) / |mean u|      (0 for an axisymmetric shape),
//   modes[m] = 2 |c_m| / |c_0|  (m > 0),  c_m = (1/N) sum_k u(theta_k) e^{-i m theta_k},
// the amplitude of cos(m theta) relative to the mean: u = u0 (1 + eps cos(3 theta)) gives
// range = 2 eps and modes[3] = eps. The m = 3 mode is the Piezo1 trimer's symmetry.

#include <vector>

#include <Eigen/Core>

#include "memshell/measures/height_field.h"

namespace memshell::measures {

struct RimAsymmetry {
  double mean = 0.0;          ///< mean u on the circle (nm)
  double range = 0.0;         ///< (max - min) / |mean|
  std::vector<double> modes;  ///< modes[m], m = 0..max_mode: cos(m theta) amplitude / |mean|
  int samples = 0;            ///< points of the circle on the surface
};

/// @param[in] field     height field of the surface (nm)
/// @param[in] centre    rim centre in the xy plane (nm)
/// @param[in] radius    circle radius (nm)
/// @param[in] z_ref     height the displacement is measured from (nm)
/// @param[in] samples   points on the circle, >= 8
/// @param[in] max_mode  highest Fourier mode reported
RimAsymmetry rim_asymmetry(const HeightField& field, const Eigen::Vector2d& centre, double radius,
                           double z_ref, int samples = 360, int max_mode = 6);

}  // namespace memshell::measures
