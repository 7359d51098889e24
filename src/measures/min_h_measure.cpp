// [[measure]] type = "min_H": the smallest mean curvature over the input vertices' limit
// points (1/nm).
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  return in.vertex_mean_curvature().minCoeff();
}

}  // namespace

MeasureKind min_h_measure() {
  return {.type = "min_H", .help = "1/nm", .evaluate = evaluate};
}

}  // namespace memshell::measures
