// [[measure]] type = "volume": the volume enclosed by a closed limit surface (nm^3; 0 on an
// open one).
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/measures/measure_input.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest&) {
  return in.surface().closed() ? discretisation::enclosed_volume(in.surface()) : 0.0;
}

}  // namespace

MeasureKind volume_measure() {
  return {.type = "volume", .help = "nm³", .evaluate = evaluate};
}

}  // namespace memshell::measures
