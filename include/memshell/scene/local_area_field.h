#pragma once
// The local area multipliers of a Scene (local_area_terms.h, constraints.area = "local")
// as an AugmentedField: the LocalAreaTerm's field lambda per surface quadrature point
// (pointwise), or the WeakLocalAreaTerm's one multiplier per node (weak, subgrid; weighted
// by the lumped masses m_a, error max |g_a| / m_a). J is measured against the state's
// reference X (the initial configuration; the state is then never re-referenced).

#include "memshell/assembly/assembler.h"
#include "memshell/scene/augmented_field.h"
#include "memshell/scene/local_area_terms.h"
#include "memshell/scene/scene_context.h"

namespace memshell::scene {

class LocalAreaField final : public AugmentedField {
 public:
  /// @param[in] terms      the built local area term (one of the two forms)
  /// @param[in] qp         the reference quadrature (counts and w dA per point)
  /// @param[in] assembler  the scene's, whose elements and node patches it walks
  LocalAreaField(LocalAreaTerms terms, const ReferenceQuadrature& qp,
                 const assembly::Assembler& assembler);

  /// max |J - 1| over all surface quadrature points at state s (weak: max |g_a| / m_a).
  double error(const assembly::State& s) const override;
  /// lambda <- lambda + K_a (J - 1) at every point (weak: lambda_a + K_a g_a / m_a).
  void update(const assembly::State& s) override;
  /// Element after element, point after point (weak: node after node).
  std::vector<double> values() const override;
  void set_values(const std::vector<double>& values) override;

  bool weak() const { return terms_.weak != nullptr; }
  /// K_a of the term (pN/nm).
  double modulus() const;
  /// Reference-area-weighted mean of the multipliers (pN/nm): the tension of the
  /// incompressible membrane (sum of w dA lambda / A0).
  double mean() const;
  /// Spread max - min of the multipliers (pN/nm).
  double spread() const;
  /// Root-mean-square deviation from the mean (pN/nm), sqrt(sum w dA (lambda - mean)^2 / A0):
  /// unlike the spread, not set by a single point.
  double rms_deviation() const;
  /// Weak form: the lumped masses m_a = int N_a dA_ref (nm^2), per node (empty otherwise).
  const std::vector<double>& masses() const { return terms_.node_mass; }

 private:
  /// The multiplier values and their reference-area weights (w dA, or the masses m_a).
  void samples(std::vector<double>& value, std::vector<double>& weight) const;

  LocalAreaTerms terms_;
  const ReferenceQuadrature& qp_;
  const assembly::Assembler& assembler_;
};

}  // namespace memshell::scene
