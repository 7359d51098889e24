#pragma once
// Weak (projected) local area incompressibility: one constraint per multiplier node a,
//   g_a(x) = int N_a (J - 1) dA_ref = int N_a (|a_1 x a_2| - |A_1 x A_2|) dxi   (nm^2),
// with N_a the P1 hat of node a (discretisation/node_patches.h), held by the augmented
// Lagrangian with the lumped mass m_a = int N_a dA_ref (nm^2):
//   E_a = lambda_a g_a + K_a g_a^2 / (2 m_a)                               (pN nm),
// lambda_a (pN/nm, the local tension at node a) fixed during a Newton solve and updated
// between solves by Uzawa's rule lambda_a <- lambda_a + K_a g_a / m_a (update_multiplier).
// Why: the pointwise form (local_area.h) holds J = 1 at every quadrature point, about 12
// constraints per control point against 3 dofs; its fixed point over-constrains the surface
// (stiffer shapes, a multiplier that oscillates more under refinement: docs/solver.md "Local
// area incompressibility"). Here the fixed point of the Uzawa iteration is the weak
// constraint g_a = 0 alone (the penalty acts on g_a, which vanishes there), one per node.
// E_a depends on every control point of the node's patch union, so the term lives on the
// node-patch domain (Domain::node_patch): its Hessian
//   (lambda_a + K_a g_a / m_a) d2g_a + (K_a / m_a) dg_a dg_a^T
// couples the whole union, which the assembler's pattern includes.
// Derivatives of j = |a_1 x a_2| (n = unit normal):
//   dj/da_1 = a_2 x n,  dj/da_2 = n x a_1,
//   d2j = (1/j) L^T (I - n n^T) L + [[0, -[n]x], [[n]x, 0]],  L = [-[a_2]x, [a_1]x].

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/discretisation/node_patches.h"
#include "memshell/physics/term.h"

namespace memshell::physics {

class WeakLocalAreaTerm final : public Term {
 public:
  /// @param[in] Ka       penalty modulus (pN/nm), > 0
  /// @param[in] patches  node patches (shared with the scene; the term reads their members)
  /// @param[in] lambda   one multiplier per node patch (pN/nm); empty = all zero
  WeakLocalAreaTerm(double Ka, std::shared_ptr<const discretisation::NodePatches> patches,
                    Eigen::VectorXd lambda = {});
  std::string name() const override { return "local_area"; }
  EnergyCategory category() const override { return EnergyCategory::constraint; }
  Domain domain() const override { return Domain::node_patch; }
  /// e.basis.controls = the patch's controls, e.x / e.X in that order, e.element = patch.
  double energy(const ElementState& e) const override;
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override;
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override;
  void evaluate(const ElementState& e, bool want_gradient, bool want_hessian,
                double& energy_out, Eigen::Ref<Eigen::VectorXd> g,
                Eigen::Ref<Eigen::MatrixXd> h) const override;

  /// The weak constraint g_a (nm^2) and the lumped mass m_a (nm^2) of patch e.element;
  /// with dg non-null also dg_a/dx (3n, layout of e.x), with d2g also its Hessian (3n x 3n).
  void constraint(const ElementState& e, double& g, double& m, Eigen::Ref<Eigen::VectorXd>* dg,
                  Eigen::Ref<Eigen::MatrixXd>* d2g) const;
  /// Uzawa update lambda_a <- lambda_a + Ka g_a / m_a; returns |g_a| / m_a (the hat-weighted
  /// mean of |J - 1| over the node's star) before the update.
  double update_multiplier(const ElementState& e);

  const discretisation::NodePatches& patches() const { return *patches_; }
  Eigen::VectorXd& multipliers() { return lambda_; }
  const Eigen::VectorXd& multipliers() const { return lambda_; }
  double modulus() const { return Ka_; }

 private:
  double Ka_;
  std::shared_ptr<const discretisation::NodePatches> patches_;
  Eigen::VectorXd lambda_;
};

}  // namespace memshell::physics
