#include "memshell/model/solver_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

SectionSchema solver_schema() {
  SectionSchema s{.path = "solver", .help = "Newton's method with the exact tangent."};
  s.keys = {
      {.name = "tolerance",
       .kinds = kind_real,
       .default_value = "1e-10",
       .help = "Relative residual ‖r‖/‖r₀‖ for convergence",
       .min = 0.0,
       .min_exclusive = true,
       .max = 1.0},
      {.name = "max_iterations",
       .kinds = kind_integer,
       .default_value = "50",
       .help = "Newton iterations per step",
       .min = 1.0},
      {.name = "line_search",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Backtracking line search on the energy"},
      {.name = "trust_region",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "Levenberg-Marquardt trust region on the same merit function instead of the "
               "line search: the step of K + tau I, tau adapted by the ratio of actual to "
               "predicted decrease (docs/solver.md \"Trust region\"); for hard starts where "
               "backtracking stalls"},
      {.name = "threads",
       .kinds = kind_integer,
       .default_value = "0",
       .help = "Assembly threads (0 = all cores; `--threads` overrides)",
       .min = 0.0},
      {.name = "stability",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Inertia and smallest eigenvalue of the constrained Hessian at each step"},
      {.name = "eigenvalues",
       .kinds = kind_integer,
       .default_value = "3",
       .help = "With `stability`: number of smallest eigenpairs of the constrained Hessian per "
               "step (shift-invert Lanczos; summary.json `smallest_eigenvalues`, history.csv "
               "`min_eigenvalue`); 0 = the negative-eigenvalue count only. docs/stability.md",
       .min = 0.0,
       .max = 50.0},
      {.name = "locate_critical",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Where the negative count changes between two steps, re-solve inside the step to "
               "locate the critical point (regula falsi on the crossing eigenvalue) and classify "
               "it (summary.json `critical_points`)"},
      {.name = "inertia_control",
       .kinds = kind_boolean,
       .default_value = "true",
       .help = "Shift the Newton Hessian until the constrained Hessian is positive definite "
               "(minimisation: steps descend); false = plain Newton root finding, which also "
               "converges to unstable equilibria (to follow a symmetric branch past a "
               "bifurcation, docs/stability.md)"},
      {.name = "update",
       .kinds = kind_string,
       .default_value = "\"auto\"",
       .help = "`full`: Newton on every free dof with the shear stabilisation "
               "(material.stabilisation); `auto`: `gauge` on closed surfaces without local area "
               "under load stepping, `full` elsewhere; `normal` (closed surfaces, not with "
               "`constraints.area = \"local\"`): each control point moves along its unit normal, "
               "normals frozen per solve and re-computed over passes until a pass starts in "
               "equilibrium to √tolerance (replaces the stabilisation passes; μ may be 0). "
               "docs/solver.md \"Normal-only updates on closed surfaces\"; `gauge`: Newton on "
               "every free dof with the mesh gauge (control points at the tangential centroids "
               "of their neighbours) instead of the shear stabilisation (docs/solver.md \"The "
               "mesh gauge\")",
       .allowed = {"auto", "full", "normal", "gauge"}},
      {.name = "normals",
       .kinds = kind_string,
       .default_value = "\"limit\"",
       .help = "With `update = \"normal\"`: `limit`: limit-surface normal at the vertex (limit "
               "masks); `control`: area-weighted normal of the control mesh",
       .allowed = {"limit", "control"}},
      {.name = "normal_passes",
       .kinds = kind_integer,
       .default_value = "50",
       .help = "With `update = \"normal\"`: normal passes per Newton solve at most",
       .min = 1.0,
       .max = 1000.0},
  };
  return s;
}

SolverSettings parse_solver(const Section& s) {
  SolverSettings k;
  k.tolerance = s.real("tolerance");
  k.max_iterations = s.integer("max_iterations");
  k.line_search = s.boolean("line_search");
  k.trust_region = s.boolean("trust_region");
  if (k.trust_region && s.has("line_search") && !k.line_search)
    s.fail("trust_region", "the trust region is a globalisation: it cannot be combined with "
                           "line_search = false (plain Newton steps)");
  k.threads = s.integer("threads");
  k.stability = s.boolean("stability");
  k.eigenvalues = s.integer("eigenvalues");
  k.locate_critical = s.boolean("locate_critical");
  k.inertia_control = s.boolean("inertia_control");
  const std::string update = s.string("update");
  k.update = update == "normal"  ? SolverSettings::Update::normal
             : update == "gauge" ? SolverSettings::Update::gauge
             : update == "full"  ? SolverSettings::Update::full
                                 : SolverSettings::Update::automatic;
  k.normals = s.string("normals") == "control" ? SolverSettings::Normals::control
                                                : SolverSettings::Normals::limit;
  k.normal_passes = s.integer("normal_passes");
  return k;
}

}  // namespace memshell::model
