// The tube measures' band (tube_band.h).
#include "memshell/measures/tube_band.h"

#include "memshell/measures/tube_radius.h"

namespace memshell::measures {

std::vector<MeasureParameter> tube_band_parameters() {
  return {{.name = "above_base",
           .default_value = "0.0",
           .unit = "nm",
           .help = "tube_radius, neck_*: the height band starts this far above the base plane "
                   "(through `axis_point`, normal `axis`)",
           .min = 0.0},
          {.name = "below_tip",
           .default_value = "0.0",
           .unit = "nm",
           .help = "tube_radius, neck_*: the height band ends this far below the tip",
           .min = 0.0}};
}

std::optional<NeckShape> band_neck_shape(const MeasureInput& in, const MeasureRequest& r) {
  const TubeRadius t = tube_radius(in.surface(), r.axis.point, r.axis.direction,
                                   r.value("above_base"), r.value("below_tip"));
  if (!(t.band_high > t.band_low)) return std::nullopt;
  return neck_shape(in.surface(), r.axis.point, r.axis.direction, 0.5 * (t.band_low + t.band_high),
                    0.5 * (t.band_high - t.band_low));
}

}  // namespace memshell::measures
