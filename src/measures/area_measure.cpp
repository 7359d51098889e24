// [[measure]] type = "area": the area of the limit surface (nm^2).
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  return discretisation::surface_area(in.surface());
}

}  // namespace

MeasureKind area_measure() {
  return {.type = "area", .help = "nm²", .evaluate = evaluate};
}

}  // namespace memshell::measures
