#include "rim_length.h"

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

template <class S>
S testing::RimLength::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return curve_speed(x, c.edge_direction());
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(testing::RimLength);

}  // namespace memshell::physics
