#pragma once
// Integrals over the limit surface by the element quadrature (the geometry only; the
// physics terms do the same per element with gradients and Hessians):
//   area = int dA,  volume = 1/3 int x . n dA (closed surfaces, outward n),
//   willmore = int H^2 dA,  gaussian = int K dA,
//   bending = int kB (H - H0)^2 dA + kG int K dA   (kB = 2 kappa; docs/design.md).

#include <optional>

#include "memshell/discretisation/loop_surface.h"

namespace memshell::discretisation {

struct HelfrichModuli {
  double kB = 1.0;  ///< bending modulus kB = 2 kappa (pN nm)
  double kG = 0.0;  ///< Gaussian modulus (pN nm)
  double H0 = 0.0;  ///< spontaneous mean curvature (1/nm; sphere of radius R: H = +1/R)
};

struct SurfaceIntegrals {
  double area = 0.0;                ///< nm^2
  std::optional<double> volume;     ///< nm^3, closed surfaces only
  double willmore = 0.0;            ///< int H^2 dA (dimensionless)
  double gaussian = 0.0;            ///< int K dA (dimensionless)
  double bending = 0.0;             ///< pN nm
  double total = 0.0;               ///< pN nm (= bending for now: no other term here)
  long quadrature_points = 0;
  double wall_time_s = 0.0;         ///< time of the integration alone
};

/// Integrates over all elements of `surface` at its current control points.
SurfaceIntegrals integrate_surface(const LoopSurface& surface, const HelfrichModuli& moduli = {});

/// Single quantities (each one pass over the elements).
double surface_area(const LoopSurface& surface);
double enclosed_volume(const LoopSurface& surface);
double willmore_energy(const LoopSurface& surface);
double gaussian_curvature_integral(const LoopSurface& surface);
/// Total length of the limit boundary curves (nm): sum over boundary edges and Gauss points
/// of w |a_alpha t^alpha|, t the edge's parametric direction; 0 for closed surfaces.
double boundary_length(const LoopSurface& surface);
/// @param[in] moduli  kB = 2 kappa, kG (pN nm), H0 (1/nm)
double bending_energy(const LoopSurface& surface, const HelfrichModuli& moduli);

}  // namespace memshell::discretisation
