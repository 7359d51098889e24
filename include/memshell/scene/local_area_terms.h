#pragma once
// Local area incompressibility of a Scene (constraints.area = "local", scene.h): the
// LocalAreaTerm on every surface element with a multiplier per quadrature point
// (local_area_form = "pointwise"), or the WeakLocalAreaTerm on the node patches with one
// multiplier per node ("weak", and "subgrid" on the input mesh's hats), K_a from
// constraints.area_modulus or max(1e4 kB / h^2, 100 gamma_max).

#include <memory>
#include <vector>

#include "memshell/discretisation/node_patches.h"
#include "memshell/scene/scene_context.h"
#include "memshell/scene/term_set.h"

namespace memshell::physics {
class LocalAreaTerm;
class WeakLocalAreaTerm;
}  // namespace memshell::physics

namespace memshell::scene {

struct LocalAreaTerms {
  physics::LocalAreaTerm* pointwise = nullptr;
  physics::WeakLocalAreaTerm* weak = nullptr;
  std::shared_ptr<const discretisation::NodePatches> patches;  ///< weak form
  std::vector<double> node_mass;  ///< weak form: m_a of the initial configuration
};

/// Whether the case's local area pair is the subgrid one (it needs mesh.refine >= 1).
bool subgrid_local_area(const Case& c);

/// Nothing unless constraints.area = "local".
/// @throws InputError if the node patches cannot be built (names constraints.local_area_mesh,
///         or mesh.refine for the subgrid pair)
LocalAreaTerms add_local_area_terms(const SceneContext& ctx, TermSet& terms);

}  // namespace memshell::scene
