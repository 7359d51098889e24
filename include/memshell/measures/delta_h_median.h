#pragma once
// The symmetry-breaking indicator of the source paper's budding study (Results, "coat-driven
// budding"), Δh_med: the surface is cut at `levels` heights spread evenly
// strictly between the smallest and largest vertical displacement; on each cut (the level
// set of the displacement, found on the mesh edges it crosses, with H interpolated linearly
// along them) the range [h_min, h_max] of the mean curvature H is taken, and where
// h_min > 0
//     Δh = 2 (h_max − h_min) / (|h_max| + |h_min|).
// Δh_med is the median of Δh over those heights: 0 for an axisymmetric shape (H is constant
// on every horizontal circle), growing as the bud leans or flattens.

#include <Eigen/Core>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::measures {

struct DeltaHMedian {
  double value = 0.0;  ///< the median of Δh (dimensionless); 0 if no height qualifies
  int heights = 0;     ///< heights with a cut and h_min > 0 (those in the median)
};

/// @param[in] mesh          triangles of the sampled points (only faces are read)
/// @param[in] displacement  vertical displacement per vertex of mesh (nm), e.g. u · e_z
/// @param[in] H             mean curvature per vertex (1/nm, H = +1/R on a sphere)
/// @param[in] levels        number of heights, >= 1 (the paper: 20)
DeltaHMedian delta_h_median(const mesh::TriangleMesh& mesh, const Eigen::VectorXd& displacement,
                            const Eigen::VectorXd& H, int levels = 20);

}  // namespace memshell::measures
