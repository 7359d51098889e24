#pragma once
// The [[boundary]] entries of a Scene (scene.h "Rims"): penalties on the limit surface
// along each rim's boundary edges (position, masked for rollers and sliding rims; slope to
// the reference normal or to an angle), with Uzawa multiplier fields on augmented rims;
// and the frame tension of the one rim that carries the reservoir's tension.

#include <utility>
#include <vector>

#include "memshell/scene/scene_context.h"
#include "memshell/scene/term_set.h"

namespace memshell::physics {
class FrameTensionTerm;
class PositionPenaltyTerm;
class SlopePenaltyTerm;
}  // namespace memshell::physics

namespace memshell::scene {

/// Where a boundary entry or load acts, resolved on the mesh (for measures and output).
struct RimBinding {
  int boundary = -1;                        ///< index into Case::boundaries
  int loop = -1;                            ///< index into Scene::loops()
  std::vector<int> edges;                   ///< indices into LoopSurface::boundary_edges()
  std::vector<const physics::Term*> terms;  ///< the penalty terms of this entry
};

/// An augmented rim (boundary.N.enforcement = "augmented"): its penalties carry multipliers.
struct AugmentedRim {
  std::vector<int> edges;  ///< boundary edge indices
  physics::PositionPenaltyTerm* position = nullptr;
  physics::SlopePenaltyTerm* slope = nullptr;  ///< null for pinned / roller rims
  double tolerance = 1e-6;
};

struct RimTerms {
  std::vector<RimBinding> rims;  ///< one per [[boundary]] entry, in case order
  std::vector<AugmentedRim> augmented;
  std::vector<std::pair<int, physics::SlopePenaltyTerm*>> slopes;  ///< boundary, angle term
  bool anchored = false;  ///< some rim holds every rigid motion
  int slide_axis = -1;    ///< the direction sliding rims hold (-1: none)
};

/// @throws InputError for a roller or sliding rim whose direction is not a coordinate axis,
///         or sliding rims that hold different directions (names boundary[N].direction)
RimTerms add_rim_terms(const SceneContext& ctx, TermSet& terms);

/// The frame tension of the boundary entry that carries the reservoir's tension in any step
/// (frame_tension.h), if there is one.
struct FrameTension {
  physics::FrameTensionTerm* term = nullptr;
  int boundary = -1;  ///< the [[boundary]] entry whose tension it carries
};
/// @throws InputError if several rims carry a tension, or another rim is not held in place
///         (the frame tension pulls every rim)
FrameTension add_frame_tension(const SceneContext& ctx, const std::vector<RimBinding>& rims,
                               TermSet& terms);

}  // namespace memshell::scene
