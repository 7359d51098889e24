#pragma once
// A field of Uzawa multipliers (augmented Lagrangian): a condition held by a penalty plus
// multipliers that a run's relaxation passes update between Newton solves until the
// condition is met (driver/relaxation.cpp). The local area's lambda (J - 1)
// (local_area_field.h) and the augmented rims' position and slope multipliers
// (rim_field.h) are the two; both give the same four things: the condition's error at a
// state, one update, and their values as flat numbers (for the rollback of a failed
// re-solve and for checkpoints).

#include <vector>

#include "memshell/assembly/state.h"

namespace memshell::scene {

class AugmentedField {
 public:
  virtual ~AugmentedField() = default;
  /// The condition's mismatch at state s, in the units its tolerance is given in (local
  /// area: max |J - 1|; rims: the larger of the slope and position / h mismatch).
  virtual double error(const assembly::State& s) const = 0;
  /// One Uzawa update of every multiplier from the mismatch at state s.
  virtual void update(const assembly::State& s) = 0;
  /// The multipliers, flat, in a fixed order (the checkpoint's record).
  virtual std::vector<double> values() const = 0;
  /// Restores values() of the same scene; throws memshell::Error on a size mismatch.
  virtual void set_values(const std::vector<double>& values) = 0;
};

}  // namespace memshell::scene
