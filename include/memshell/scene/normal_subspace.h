#pragma once
// Normal-only Newton updates on closed surfaces (solver.update = "normal"; docs/solver.md
// "Normal-only updates on closed surfaces").
//
// The Helfrich energy has no in-plane stiffness: tangential motions of the control points
// are (up to discretisation) reparametrisations. Moving each control point only along its
// unit normal n_i, u = x0 + N s, removes them from the unknowns (as Surface Evolver's
// hessian_normal does), so no shear stabilisation is needed and Newton sees the exact
// reduced Hessian N^T K N. This file chooses N at a state (the refresh of
// solver::SubspaceUpdate):
//  - normals: `limit` = the limit-surface normal at the control point's limit point (the
//    tangent masks, LoopSurface::limit_normals), `control` = the area-weighted normal of the
//    control mesh (sum of the incident faces' cross products);
//  - a control point with fixed components (the scene's 3-2-1 rigid-body choice) moves
//    along its normal restricted to its free components, d = P n / |P n|, if |P n| >= 1/2,
//    and is held otherwise (the fully fixed point is always held);
//  - rigid-body modes: a translation t has the normal part n_i . t at control point i, and
//    the normal part of a rigid motion is (up to a tangential reparametrisation) a
//    zero-energy mode of N^T K N. The translations are removed by anchor points held in
//    the pass: pivoted Gram-Schmidt on the directions d_i, starting from the held points,
//    picks the control point whose direction has the largest component outside the
//    translations pinned so far, until all three are pinned. Three scalar pins against
//    three translations: a translation of the final shape can always satisfy them, so the
//    shape is not biased (the anchor reactions are the net tangential force of the
//    discretisation, not a load). Rotations are not anchored: about an axis of symmetry
//    they are purely tangential and not in the subspace (the sphere: all three), and where
//    they have a normal part that part can vanish as the shape changes, and then an anchor
//    pins a point the final shape need not pass through (measured with six anchors: the
//    1 x 1 x 1.1 ellipsoid stopped at asphericity 0.075 instead of becoming the sphere).
//    On a non-axisymmetric equilibrium they remain near-null modes of N^T K N, handled by
//    the inertia control of KktSolver.

#include <vector>

#include <Eigen/Core>

#include "memshell/core/log.h"
#include "memshell/discretisation/control_mesh.h"
#include "memshell/solver/newton.h"
#include "memshell/solver/reduced_basis.h"

namespace memshell::scene {

class Scene;

enum class NormalSource { limit, control };

/// An anchor candidate needs at least this component (of its unit direction) outside the
/// translations pinned so far (dimensionless; 0.1 = an angle of 6 degrees).
inline constexpr double kAnchorThreshold = 0.1;

/// Area-weighted unit normals of the control mesh at the control points x.
/// @param[in] control  the control mesh (faces ccw: outward on closed surfaces)
/// @param[in] x        n_control x 3 control points (nm)
/// @return n_control x 3 unit normals (a zero row where no face is incident)
Eigen::MatrixX3d control_mesh_normals(const discretisation::ControlMesh& control,
                                      const Eigen::MatrixX3d& x);

/// Sets the directions of basis at control points x with unit normals n (header comment)
/// and holds the anchors; returns the anchored columns (held for the translations).
/// @param[in] x        n_control x 3 control points (nm)
/// @param[in] normals  n_control x 3 unit normals
std::vector<int> set_normal_directions(const Eigen::MatrixX3d& x, const Eigen::MatrixX3d& normals,
                                       solver::ReducedBasis& basis);

/// The subspace update of solver.update = "normal" for this scene (its assembler).
/// @throws InputError (key solver.update) on an open surface or with local area
///         incompressibility (J measured against the reference needs in-plane motion)
solver::SubspaceUpdate make_normal_update(Scene& scene, NormalSource source, int max_passes,
                                          const std::string& file, int line, const Log& log);

}  // namespace memshell::scene
