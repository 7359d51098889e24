#pragma once
// What the tube measures share (tube_radius, neck_axis_ratio, neck_offset,
// neck_ring_radius): the height band between `above_base` and `below_tip` around the
// request's axis (tube_radius.h), and the neck's cross-section over that band as the slab
// of its moments (neck_shape.h).

#include <optional>
#include <vector>

#include "memshell/measures/measure_input.h"
#include "memshell/measures/neck_shape.h"

namespace memshell::measures {

/// The band's keys, above_base and below_tip (nm).
std::vector<MeasureParameter> tube_band_parameters();

/// The cross-section over the request's band, or nothing for an empty band (a tube shorter
/// than above_base + below_tip).
std::optional<NeckShape> band_neck_shape(const MeasureInput& in, const MeasureRequest& r);

}  // namespace memshell::measures
