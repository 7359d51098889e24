// [[measure]] type = "max_H": the largest mean curvature over the input vertices' limit
// points (1/nm; H = 1/R on a sphere).
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  return in.vertex_mean_curvature().maxCoeff();
}

}  // namespace

MeasureKind max_h_measure() {
  return {.type = "max_H", .help = "1/nm", .evaluate = evaluate};
}

}  // namespace memshell::measures
