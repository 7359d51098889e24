// [[measure]] type = "footprint_radius": on a flat patch with a rim (rim_frame.h), the mean
// over 64 rays of the radius where u has fallen to `fraction` of its rim value (nm;
// footprint_radius.h). An undeformed patch has no footprint: the rim radius.
#include <cmath>

#include "memshell/measures/footprint_radius.h"
#include "memshell/measures/rim_frame.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const RimFrame f = rim_frame(in, r);
  const double u_rim = f.z_rim - f.z_ref;
  if (std::abs(u_rim) < 1e-12 * f.R) return f.a;
  const Footprint fp = footprint_radius(rim_height_field(in), f.centre, f.a, f.R, f.z_ref, u_rim,
                                        r.value("fraction"), 64, 2000);
  return fp.rays > 0 ? fp.mean : f.R;
}

}  // namespace

MeasureKind footprint_radius_measure() {
  return {.type = "footprint_radius",
          .help = "radius where u falls to `fraction` of its rim value, mean over 64 rays, nm; "
                  "the rim is `loop` on a flat patch in z = 0, u = z - (mean z of the "
                  "outermost other loop)",
          .parameters = {{.name = "fraction",
                          .default_value = "0.1",
                          .help = "footprint_radius: u has fallen to this fraction of its rim "
                                  "value",
                          .min = 0.0,
                          .min_exclusive = true,
                          .max = 1.0}},
          .selection = Selection::loop,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
