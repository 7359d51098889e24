#pragma once
// Test helper: the current length of a rim, E = int |a_a t^a| dt along a boundary edge
// (Domain::boundary; t = ElementBasis::edge_direction), integrated with the boundary line
// element. The rim terms' tests measure lengths with it (a penalty of k per unit length
// costs k/2 |d|^2 L).

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics::testing {

class RimLength final : public PointwiseTerm<RimLength> {
 public:
  std::string name() const override { return "rim_length"; }
  EnergyCategory category() const override { return EnergyCategory::boundary; }
  Domain domain() const override { return Domain::boundary; }
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
};

}  // namespace memshell::physics::testing

namespace memshell::physics {
MEMSHELL_DECLARE_POINTWISE_TERM(testing::RimLength);
}  // namespace memshell::physics
