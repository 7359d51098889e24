#pragma once
// The multipliers of the augmented rims of a Scene (boundary.N.enforcement = "augmented",
// rim_terms.h) as an AugmentedField: per rim quadrature point, three on the position
// penalty and one on the slope penalty, fixed during a Newton solve.

#include <vector>

#include "memshell/assembly/assembler.h"
#include "memshell/physics/quadrature_field.h"
#include "memshell/scene/augmented_field.h"
#include "memshell/scene/rim_terms.h"

namespace memshell::scene {

/// The rim conditions' mismatch at a state over the augmented rims' edges: max |<s>|
/// (slope, the edge mean of n . unit(tau x n*), ~ rad), max |<x_c - x*_c>| (position, nm),
/// both what the multipliers per edge drive to zero, and whether every augmented rim meets
/// its tolerance (position relative to h); slope_pointwise = max |n - n*| over the
/// quadrature points (information: it keeps the limit surface's interpolation error).
struct RimConditionError {
  double slope = 0.0, position = 0.0, slope_pointwise = 0.0;
  bool met = true;
};

class RimField final : public AugmentedField {
 public:
  /// @param[in] rims       the augmented rims (non-empty)
  /// @param[in] h          the mean edge length (nm): the position tolerance's scale
  /// @param[in] assembler  the scene's, whose boundary elements it walks
  RimField(std::vector<AugmentedRim> rims, double h, const assembly::Assembler& assembler);

  /// The larger of the slope mismatch and the position mismatch / h.
  double error(const assembly::State& s) const override;
  /// l <- l + k <mismatch> on every edge of the augmented rims.
  void update(const assembly::State& s) override;
  /// The fields in fields() order, per element and point.
  std::vector<double> values() const override;
  void set_values(const std::vector<double>& values) override;

  RimConditionError condition_error(const assembly::State& s) const;
  /// The multiplier fields (position, slope per rim) for rollback, and their restore.
  std::vector<physics::QuadratureField> fields() const;
  void set_fields(const std::vector<physics::QuadratureField>& l);
  /// Largest |l| of the slope multipliers (pN: the edge-mean part of the reaction moment per
  /// unit rim length; the penalty carries the rest, so it depends on k).
  double max_slope_multiplier() const;

 private:
  std::vector<AugmentedRim> rims_;
  double h_ = 1.0;
  const assembly::Assembler& assembler_;
};

}  // namespace memshell::scene
