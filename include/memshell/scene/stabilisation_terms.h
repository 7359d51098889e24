#pragma once
// The in-plane stabilisation of a Scene (scene.h "Shear stabilisation"): the Helfrich
// energy has no in-plane stiffness, so a shear term of modulus mu holds the control points'
// tangential motion, against the previous step (default) or the initial configuration,
// optionally through the tangential projection; and, where nothing else holds the reference
// configuration, its dilational part.

#include "memshell/scene/scene_context.h"
#include "memshell/scene/term_set.h"

namespace memshell::physics {
class ShearStabilisationTerm;
class TangentialProjection;
}  // namespace memshell::physics

namespace memshell::scene {

struct StabilisationTerms {
  double mu = 0.0;       ///< the shear modulus (pN/nm; 0: none, the mesh gauge instead)
  bool follows = false;  ///< measured against the previous step (re-referenced)
  physics::ShearStabilisationTerm* shear = nullptr;
  physics::TangentialProjection* projection = nullptr;  ///< material.stabilisation.projection
};

/// The shear term: mu from material.stabilisation.mu or max(1e-3 kB / h^2, 2 gamma_max).
StabilisationTerms add_shear_stabilisation(const SceneContext& ctx, TermSet& terms);

/// The dilational part LocalAreaTerm(Ka = mu, lambda = 0) where nothing holds the reference
/// configuration (no rim, at most the six rigid-body dofs fixed, no displacement load, no
/// local area constraint, a previous-step shear term); returns whether it was added (the
/// state is then re-referenced after every converged step).
bool add_dilational_stabilisation(const SceneContext& ctx, const StabilisationTerms& shear,
                                  bool has_rims, std::size_t fixed_dofs, TermSet& terms);

}  // namespace memshell::scene
