#pragma once
// An in-plane regularisation that sees only the tangential motion of the control points
// (Sauer, Duong, Mandadapu & Steigmann
// 2017, J Comput Phys 330, their projected schemes 'P': the stabilisation acts on the
// in-plane motion only, so it does not change the shape equation).
//
// Why: the shear stabilisation (shear_stabilisation.h) resists every motion that shears
// the net, including the normal motion of a surface that bends and tilts: measured against
// the previous step it biases an open, tensed patch by O(mu x the strain of one step)
// (docs/solver.md: the demo patch's tip moves by 6 % between 1 and 20 passes). Here the
// wrapped term is evaluated at the control points
//   x~_i = x0_i + P_i (x_i - x0_i),   P_i = I - n_i n_i^T,
// x0 a base configuration (the last converged state) and n_i a unit normal at control
// point i there (a zero row: P_i = I, the point is fully regularised). The energy
//   E~(x) = E(x~(x)),  g~_i = P_i g_i(x~),  H~_ij = P_i H_ij(x~) P_j
// is exact and symmetric (Cholesky and the energy merit of the line search still apply).
// A control point moving along its normal changes nothing: the normal equilibrium
// n_i . dE_physics/dx_i = 0 holds exactly at every converged state, whatever mu is, and
// the regularisation only chooses where the control points sit along the surface (its
// influence is that of the parametrisation, a discretisation error that falls with h).
// The normals are frozen between set_base calls (one Newton solve), so within a step a
// large tilt of the surface turns part of the new tangential motion into old-normal
// motion (the cosine of the tilt): steps are small against a radian of rotation.

#include <memory>
#include <string>

#include <Eigen/Core>

#include "memshell/physics/term.h"

namespace memshell::physics {

class TangentialProjection final : public Term {
 public:
  /// Most control points of one element the projection handles (valence-12 patches have
  /// 18; the scratch is on the stack).
  static constexpr int kMaxControls = 48;

  /// @param[in] inner  the regularisation to project (e.g. ShearStabilisationTerm); owned
  explicit TangentialProjection(std::unique_ptr<Term> inner);
  std::string name() const override { return inner_->name(); }
  EnergyCategory category() const override { return inner_->category(); }
  Domain domain() const override { return inner_->domain(); }

  /// @param[in] base     n_control x 3 configuration x0 (nm), rows by ControlId
  /// @param[in] normals  n_control x 3 unit normals at x0, or zero rows (no projection)
  /// @throws Error on mismatched sizes or a row that is neither unit nor zero
  void set_base(const Eigen::Ref<const Eigen::MatrixX3d>& base,
                const Eigen::Ref<const Eigen::MatrixX3d>& normals);

  double energy(const ElementState& e) const override;
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override;
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override;
  void evaluate(const ElementState& e, bool want_gradient, bool want_hessian, double& energy_out,
                Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::MatrixXd> h) const override;

 private:
  using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxControls, 3>;
  /// x~ of the element (rows in the element's control order).
  void project_points(const ElementState& e, Points& xt) const;

  std::unique_ptr<Term> inner_;
  Eigen::MatrixX3d base_;
  Eigen::MatrixX3d normals_;
};

}  // namespace memshell::physics
