// [[measure]] type = "rim_asymmetry": on a flat patch with a rim (rim_frame.h), u on the
// circle `offset` nm outside the rim: mode 0, (max u - min u) / mean u; mode m > 0, the
// cos(m theta) amplitude of u over its mean (rim_asymmetry.h). 0 for an undeformed patch.
#include <algorithm>
#include <cmath>

#include "memshell/measures/rim_asymmetry.h"
#include "memshell/measures/rim_frame.h"

namespace memshell::measures {

namespace {

double evaluate(const MeasureInput& in, const MeasureRequest& r) {
  const RimFrame f = rim_frame(in, r);
  if (std::abs(f.z_rim - f.z_ref) < 1e-12 * f.R) return 0.0;
  const int mode = static_cast<int>(r.value("mode"));
  const RimAsymmetry a = rim_asymmetry(rim_height_field(in), f.centre, f.a + r.value("offset"),
                                       f.z_ref, 360, std::max(6, mode));
  return mode == 0 ? a.range : a.modes[mode];
}

}  // namespace

MeasureKind rim_asymmetry_measure() {
  return {.type = "rim_asymmetry",
          .help = "non-axisymmetry of u around a rim, see `mode`; the rim is `loop` on a flat "
                  "patch in z = 0, u = z - (mean z of the outermost other loop)",
          .parameters = {{.name = "offset",
                          .default_value = "1.0",
                          .unit = "nm",
                          .help = "rim_asymmetry: radius of the sampling circle outside the rim",
                          .min = 0.0},
                         {.name = "mode",
                          .integer = true,
                          .default_value = "0",
                          .help = "rim_asymmetry: 0 = (max u - min u) / mean u on the circle; "
                                  "m > 0 = amplitude of cos(m θ) in u over its mean (3: the "
                                  "Piezo1 trimer)",
                          .min = 0.0,
                          .max = 12.0}},
          .selection = Selection::loop,
          .evaluate = evaluate};
}

}  // namespace memshell::measures
