// [[measure]] type = "displacement": the limit-surface displacement (nm) of the vertex
// nearest `point`, as its `component` (x, y, z, along the reference normal, or the length).
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  return vertex_displacement(in, r.vertex, r.component);
}

}  // namespace

MeasureKind displacement_measure() {
  return {.type = "displacement",
          .help = "of a point, nm",
          .selection = Selection::point,
          .uses_component = true,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
