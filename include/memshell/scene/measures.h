#pragma once
// Per-step measures of a run ([[measure]] entries; summary.json "measures", history.csv
// columns), computed from a converged state of a Scene. Each measure type is the measures'
// (measures/measure_registry.h: one file per type); the scene hands them its state
// (measures/measure_input.h) and resolves each entry's selector on its mesh. What only the
// scene can compute is here:
//  - reaction_force: force (pN) the supports exert ON the membrane in the region: for a rim
//    held by penalties, -sum of the penalty forces on that rim's edges (partition of unity:
//    the sum over control points of dE_pen/dx is the integrated penalty force); for fixed
//    dofs, the Lagrangian gradient dL/dx at the fixed dofs of the region's control points.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/scene/case.h"
#include "memshell/scene/scene.h"

namespace memshell::scene {

/// The measures of the case that can be computed (warns once about the others).
std::vector<Measure> supported_measures(const Case& c, const Log& log);

/// Gradient of the Lagrangian L = E + sum_k lambda_k (G_k - G_k0) with respect to ALL
/// dofs (fixed ones included), layout (x0, y0, z0, x1, ...), pN. Serial element loop;
/// for reactions and checks, not for the Newton loop.
/// @param[in] only  if non-null, only these terms (by pointer) contribute and no constraint
Eigen::VectorXd full_gradient(const Scene& scene, const assembly::State& state,
                              const std::vector<const physics::Term*>* only = nullptr);

/// Reaction (pN, 3-vector) the supports exert on the membrane over the vertices/loop of
/// `where`; see the header comment.
Eigen::Vector3d reaction_force(const Scene& scene, const assembly::State& state,
                               const RegionSelector& where);

/// The measures, in order, with their names. The scene's surface must be at state.x
/// (Scene::surface_at).
std::vector<std::pair<std::string, double>> compute_measures(const Scene& scene,
                                                             const assembly::State& state,
                                                             const std::vector<Measure>& measures);

}  // namespace memshell::scene
