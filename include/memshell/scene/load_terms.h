#pragma once
// The [[load]] entries of a Scene (scene.h "Point forces"): surface forces spread over the
// faces around a vertex or over a region (weight 1 / A_patch), band pressures (on a region
// or an axial band profile), and displacement loads as fixed control-point dofs.

#include <vector>

#include "memshell/assembly/problem.h"
#include "memshell/scene/scene_context.h"
#include "memshell/scene/term_set.h"

namespace memshell::physics {
class SurfaceForceTerm;
class BandPressureTerm;
}  // namespace memshell::physics

namespace memshell::scene {

/// What a continuation changes of one load: its force, its band pressure, or its fixed dofs.
struct LoadHandle {
  int load = -1;  ///< index into Case::loads
  physics::SurfaceForceTerm* force = nullptr;
  physics::BandPressureTerm* band = nullptr;
  std::vector<int> band_elements;                 ///< surface elements with the band pressure
  std::vector<std::vector<double>> band_profile;  ///< axis band: per element, qp (empty: 1)
  std::vector<int> fixed;                         ///< indices into the fixed dofs (displacement)
};

struct LoadTerms {
  std::vector<LoadHandle> loads;  ///< one per [[load]] entry (pressure loads: no handle)
  bool anchored = false;          ///< a displacement load holds the surface
};

/// Adds the loads' terms and appends the displacement loads' dofs to `fixed`.
/// @throws InputError for an axial band that holds no quadrature point (names the load)
LoadTerms add_load_terms(const SceneContext& ctx, std::vector<assembly::FixedDof>& fixed,
                         TermSet& terms);

}  // namespace memshell::scene
