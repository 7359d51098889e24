#pragma once
// Measures of axisymmetric solutions and curves that the 3D cases report too: the
// area-weighted radius of a tube over a band of heights, and the force maximum of a
// displacement-controlled pull located between the sampled points.

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/solve.h"

namespace memshell::axisymmetric {

/// Area-weighted mean distance from the axis, int r dA / int dA, over the part of the
/// meridian with z_lo <= z <= z_hi (nm): the meridian taken as straight between mesh
/// points (second order in the mesh size), clipped at the band's edges, integrated exactly.
/// NaN if no part of the meridian lies in the band.
double mean_radius(const Solution& solution, double z_lo, double z_hi);

/// The footprint of a rim: the first radius, walking outwards from the inner end, where
/// u = z - z(L) has fallen to fraction * u(0) (cubic Hermite in s between mesh points, with
/// the slopes from psi; nm). The measure
/// of the 3D Piezo case (footprint_radius) on the same profile. NaN if it never falls so far.
double footprint_radius(const Solution& solution, double fraction);

/// A bud's neck: the narrowest circle of the meridian beyond its widest one, walking out
/// from the inner end (the smallest mesh-point radius after r first stops rising; nm).
/// Infinite while r rises all the way (no equator yet).
double neck_radius(const Solution& solution);

struct ForceMaximum {
  bool converged = false;
  double height = 0.0;  ///< inner-end height at the maximum (nm)
  double force = 0.0;   ///< the maximal axial force (pN)
  int solves = 0;
};

/// The maximum of axial_force over inner_height, from a displacement-controlled curve of
/// `problem` (trace_load with Load::inner_height): successive parabolic interpolation through
/// the three best points, each new point solved from the nearest curve solution, until the
/// height moves by less than height_tol (nm).
ForceMaximum locate_force_maximum(const Problem& problem, const Curve& curve,
                                  const SolveOptions& options, double height_tol = 1e-6);

}  // namespace memshell::axisymmetric
