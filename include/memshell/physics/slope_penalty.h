#pragma once
// Slope (rotation) condition on a rim by penalty on the full unit normal:
//   E = int (k / 2) |n - n*|^2 dS,   dS = |A_a t^a| dt (reference rim length).
// Penalising the vector n (two conditions, one of which, n . tau = 0, holds by itself once
// the rim position is held) fixes the whole tangent plane along the rim. A scalar condition
// such as (n . e - cos phi)^2 would leave the two-fold ambiguity n -> reflected about e and
// a zero second derivative at the target (slow, non-quadratic Newton); |n - n*|^2 has a
// positive-definite Hessian in the free rotation.
// Target normal n*:
//  - SlopeTarget::reference_normal: n* = N, the reference normal (clamped rim);
//  - SlopeTarget::angle: the rim makes angle phi with the plane of unit normal e:
//      n* = cos(phi) e - sin(phi) nu,  nu = unit(tau x e),
//    with tau = a_a t^a the CURRENT rim tangent (surface to its left), so that nu is the
//    in-plane direction pointing away from the surface across the rim (outward for a disk
//    in the plane with n = e). phi > 0: the surface rises along e when crossing the rim
//    outward (a cup opening along e); phi = 0: the tangent plane is the plane itself.
//    Using the current tangent keeps the condition invariant when the rim slides or turns
//    within the plane. Requires tau not parallel to e.
//
// Augmented Lagrangian (optional, set_multipliers): one multiplier l per rim EDGE (stored at
// its quadrature points, pN: the part of the reaction moment per unit rim length that the
// penalty's k s does not carry; it depends on k) on the slope proper,
// the conormal component s = n . b*, b* = unit(tau x n*), of the mismatch (n . tau = 0
// and |n| = 1 leave it the only first-order condition):
//   E = int [ l s + (k / 2) |n - n*|^2 ] dS,
// l held fixed during a Newton solve and updated between solves by Uzawa's rule
// l <- l + k <s>_edge (update_multipliers, <.> the edge mean), so that the slope is met in
// the mean over every rim edge while k stays moderate (a stiff k ill-conditions the tangent
// at a steep rim, docs/tutorials/piezo.md, "Results"). Why per edge and not per
// quadrature point: the limit surface has about one dof per rim edge that turns the rim's
// normal (the ghost ring), so pointwise conditions at three points per edge over-constrain
// it; measured on the piezo annulus, per-point multipliers grow linearly over 24 updates
// while max |n - n*| stalls at the interpolation floor (6e-3). l = 0 is the plain penalty.

#include <string>

#include "memshell/physics/pointwise_term.h"
#include "memshell/physics/quadrature_field.h"

namespace memshell::physics {

enum class SlopeTarget { reference_normal, angle };

class SlopePenaltyTerm final : public PointwiseTerm<SlopePenaltyTerm> {
 public:
  /// @param[in] k    penalty stiffness (pN/nm; energy per length per unit |n - n*|^2)
  /// @param[in] e    unit normal of the plane (angle target only; normalised here)
  /// @param[in] phi  boundary angle (rad, angle target only)
  SlopePenaltyTerm(double k, SlopeTarget target, const Eigen::Vector3d& e = Eigen::Vector3d::UnitZ(),
                   double phi = 0.0);
  std::string name() const override { return "slope_penalty"; }
  EnergyCategory category() const override { return EnergyCategory::boundary; }
  Domain domain() const override { return Domain::boundary; }
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  void set_angle(double phi) { phi_ = phi; }
  double stiffness() const { return k_; }

  /// The target normal n* at a point (both targets), in the jet's scalar type.
  template <class S>
  Eigen::Matrix<S, 3, 1> target_normal(const discretisation::Jet<S>& x,
                                       const PointContext& c) const;
  /// The slope mismatch s = n . unit(tau x n*) at a point (n, n* given).
  template <class S>
  S conormal_mismatch(const discretisation::Jet<S>& x, const PointContext& c,
                      const Eigen::Matrix<S, 3, 1>& n, const Eigen::Matrix<S, 3, 1>& target) const;

  /// Augmented Lagrangian: the multiplier field, one value per quadrature point of the
  /// term's domain (pN; the Uzawa updates keep it constant on each edge). Throws
  /// memshell::Error if it is not a per-point field.
  void set_multipliers(QuadratureField l);
  bool has_multipliers() const { return !l_.is_constant(); }
  QuadratureField& multipliers() { return l_; }
  const QuadratureField& multipliers() const { return l_; }
  /// The edge mean <s> of the slope mismatch (dimensionless, ~ the angle error in rad): what
  /// the Uzawa updates drive to zero.
  double edge_mismatch(const ElementState& e) const;
  /// max |n - n*| over the element's quadrature points (the pointwise error, including the
  /// limit surface's interpolation error that no multiplier per edge removes).
  double point_mismatch(const ElementState& e) const;
  /// Uzawa update l <- l + k <s> on the element (needs multipliers); returns |<s>| before.
  double update_multipliers(const ElementState& e);

 private:
  double k_;
  SlopeTarget target_;
  Eigen::Vector3d e_;
  double phi_;
  QuadratureField l_{0.0};
};

MEMSHELL_DECLARE_POINTWISE_TERM(SlopePenaltyTerm);

}  // namespace memshell::physics
