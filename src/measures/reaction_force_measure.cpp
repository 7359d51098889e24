// [[measure]] type = "reaction_force": the force (pN) the supports exert on the membrane over
// a loop or region. The scene sums it (scene/measures.h): for a rim held by penalties minus
// the penalty forces on that rim, for fixed dofs the Lagrangian gradient there.
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput&, const MeasureRequest& r) {
  // "normal" has no single direction over a region: z.
  return component_of(r.reaction(), r.component, Eigen::Vector3d::UnitZ());
}

}  // namespace

MeasureKind reaction_force_measure() {
  return {.type = "reaction_force",
          .help = "on a loop or point, pN",
          .selection = Selection::region,
          .uses_component = true,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
