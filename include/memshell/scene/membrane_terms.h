#pragma once
// The membrane's own terms of a Scene (scene.h): bending kB (H - H0)^2 always, Gaussian
// kG K if kG != 0 in any step, tension gamma A if gamma != 0 in any step, pressure on a
// closed surface if the membrane's or a load's pressure is not zero in any step.

#include "memshell/scene/scene_context.h"
#include "memshell/scene/term_set.h"

namespace memshell::physics {
class BendingTerm;
class GaussianTerm;
class TensionTerm;
class PressureTerm;
}  // namespace memshell::physics

namespace memshell::scene {

/// Handles to the terms whose numbers a continuation changes (null: not built).
struct MembraneTerms {
  physics::BendingTerm* bending = nullptr;
  physics::GaussianTerm* gaussian = nullptr;
  physics::TensionTerm* tension = nullptr;
  physics::PressureTerm* pressure = nullptr;
  bool has_H0 = false;  ///< a spontaneous curvature (constant or field) in some step
};

/// @throws InputError for a pressure on an open surface (constraints.pressure)
MembraneTerms add_membrane_terms(const SceneContext& ctx, TermSet& terms);

}  // namespace memshell::scene
