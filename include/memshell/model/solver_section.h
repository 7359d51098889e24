#pragma once
// [solver]: Newton and stability settings; the schema and the parser.

#include <string>

#include "memshell/model/key_schema.h"

namespace memshell::model {

/// [solver]
struct SolverSettings {
  double tolerance = 1e-10;  ///< relative residual
  int max_iterations = 50;
  bool line_search = true;
  bool trust_region = false;  ///< Levenberg-Marquardt trust region instead (newton.h)
  int threads = 0;        ///< 0 = all cores
  bool stability = true;  ///< inertia / smallest eigenvalues at converged steps
  /// Smallest eigenpairs of the constrained Hessian per step (with stability; 0 = inertia only).
  int eigenvalues = 3;
  /// Re-solve inside a step where the inertia changes to locate the critical point.
  bool locate_critical = true;
  /// Newton's inertia control (minimisation); false = plain root finding, which follows
  /// unstable branches (e.g. a symmetric state past its bifurcation).
  bool inertia_control = true;
  /// Newton update: full (every free dof, with the shear stabilisation), normal (closed
  /// surfaces: each control point along its unit normal, re-chosen per pass; docs/solver.md
  /// "Normal-only updates on closed surfaces"), gauge (every free dof, the mesh gauge in
  /// place of the stabilisation), or automatic: the scene picks (scene.h, Scene::update).
  enum class Update { automatic, full, normal, gauge };
  Update update = Update::automatic;
  /// update = normal: the normals, limit-surface (limit masks) or area-weighted control mesh.
  enum class Normals { limit, control };
  Normals normals = Normals::limit;
  /// update = normal: passes per solve at most.
  int normal_passes = 50;
};

SectionSchema solver_schema();
SolverSettings parse_solver(const Section& s);

}  // namespace memshell::model
