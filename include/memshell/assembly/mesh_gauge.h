#pragma once
// The mesh gauge: where the control points sit along the surface.
//
// The Helfrich energy is invariant under reparametrisation, so in the continuum a tangential
// motion of the material points changes nothing, and discretely the tangential placement of
// the control points is a near-null direction of the Hessian (docs/solver.md, "The mesh
// gauge"). The gauge fixes it by constraints that say nothing about the shape:
//     c_i = kappa T_i^T g_i(x) = 0,   g_i the tangential umbrella (physics/tangential_umbrella.h)
// at every gauged control point i: two rows per point, T_i = (t_1, t_2) an orthonormal
// pair of tangent directions chosen at the start of a solve (set_frames). The equilibrium is
// then a stationary point of the Lagrangian
//     L = E + lambda^T (G - G0) + eta^T c
// in x, lambda, eta: the energy is made stationary over the meshes whose control points are
// at the tangential centroids of their neighbours, a manifold that contains every shape and
// no second parametrisation of it. Three properties follow:
//  - no modulus: c = 0 does not change when c is scaled (kappa, a row scale in pN/nm, only
//    conditions the Newton system), so the answer depends on no numerical parameter;
//  - symmetric and variational: the Newton system is a symmetric saddle-point matrix whose
//    inertia measures stability on the constraint manifold (solver/kkt_solver.h);
//  - rigid motions: L is invariant, so the 3-2-1 pins of a closed surface carry no
//    reaction.
// The choice of T_i selects two independent combinations of the three components of g_i
// (whose normal component vanishes identically); any pair transverse to n_i gives the same
// solution set, which is why the frames may be re-chosen between solves.
//
// The umbrella's weights (GaugeWeights):
//  - closed surfaces: equal, so the control points spread evenly over the shape. That is
//    what makes the discrete answer better than the start's parametrisation allows
//    (measured: the 1.15 x 1 x 0.9 ellipsoid at fixed area and volume, level 3, relaxes to
//    E = 257.1738 pN nm with equal weights, 258.4994 with the start's weights, which keep
//    the ellipsoid's stretched net on the sphere; docs/solver.md "The mesh gauge");
//  - open surfaces: the mean value weights of the start, which satisfies the gauge then, so
//    a graded patch keeps its grading (equal weights would pull the fine centre of the
//    tether's disk outwards, 24 nm in its first step).
//
// Gauged control points: every control point of a closed surface; on an open one, the
// non-ghost control points whose faces are all integrated (the interior of the real
// surface) and that are not entirely held by a boundary condition. On the rims and on the
// ghost layer's outer edge, where the position across the loop carries the rim condition,
// one row fixes only the spacing along the loop (physics::loop_spacing, with the start's
// weights): without it a rim point could slide along a held rim, a direction the energy
// barely sees.
//
// Storage: the Jacobian J = dc/du (rows x n_free) is kept as two rows per gauged point,
// over the free dofs of its fan in ascending order. Both the eta-weighted Hessian of c and
// the Gram matrix J^T J lie inside the Assembler's Hessian pattern (the control points of a
// fan share a Loop element), so the Newton system's gauge part is added into the Hessian's
// values (solver/newton.h: the gauge rows are solved through K + rho J^T J).

#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/assembler.h"
#include "memshell/assembly/sparse_pattern.h"
#include "memshell/discretisation/control_mesh.h"

namespace memshell::assembly {

enum class GaugeWeights { uniform, reference };

class MeshGauge {
 public:
  /// @param[in] control    the control mesh of the assembler's surface
  /// @param[in] assembler  free dofs and Hessian pattern; must outlive this object
  /// @param[in] reference  n_control x 3 control points (the start of the run): their mean
  ///                       value weights with GaugeWeights::reference
  /// @param[in] weights    the umbrella's weights (header comment)
  /// Throws InputError if the control mesh has a valence the kernel cannot take or (reference
  /// weights) a fan of the reference that is not star-shaped about its control point.
  MeshGauge(const discretisation::ControlMesh& control, const Assembler& assembler,
            const Eigen::MatrixX3d& reference, GaugeWeights weights);
  /// The header's default: uniform on closed surfaces, reference on open ones.
  static GaugeWeights default_weights(const discretisation::ControlMesh& control) {
    return control.closed ? GaugeWeights::uniform : GaugeWeights::reference;
  }

  /// Number of constraint rows (two per interior point, one per loop point).
  int rows() const { return rows_; }
  int gauged_count() const { return static_cast<int>(stencils_.size()); }

  /// Choose the tangent frames at the control points x (n_control x 3) and express the
  /// multipliers eta (rows, may be empty) in them: the tangential force sum_r eta_r t_r of
  /// each point is kept, so a warm start survives the change of frame.
  void set_frames(const Eigen::MatrixX3d& x, Eigen::VectorXd& eta);

  /// The constraint values c (rows) at x with row scale kappa (pN/nm): c = kappa T^T g (pN).
  /// @param[out] jacobian  if non-null: the values of J (jacobian_size()), block by row
  /// @param[in]  eta       with hessian: the multipliers of the rows
  /// @param[out] hessian   if non-null: sum_r eta_r d2c_r/du2 added to these Hessian values
  ///                       (the Assembler's pattern order)
  void evaluate(const Eigen::MatrixX3d& x, double kappa, Eigen::VectorXd& c,
                Eigen::VectorXd* jacobian, const Eigen::VectorXd* eta,
                Eigen::VectorXd* hessian) const;
  int jacobian_size() const { return static_cast<int>(jacobian_free_.size()); }

  /// The upper-triangular CSC pattern of the bordered matrix [K J^T; J 0] (n_free + rows):
  /// the Assembler's columns, then one column per row of J (its fan's free dofs and the
  /// zero diagonal).
  const SparsePattern& extended_pattern() const { return extended_; }
  /// The bordered matrix's values: the Hessian values, then J's rows with their diagonal
  /// -delta, delta = kRowRegularisation times the mean |J| entry. On a sphere the rigid
  /// rotations are tangential, so they leave every row unchanged and three combinations of
  /// the rows are dependent (exactly at a symmetric icosphere in gauge: J of the level-1
  /// icosphere has three zero singular values, the next is 0.17 of its largest); [K J^T; J 0]
  /// is then singular for every shift of K. With -delta I the matrix stays nonsingular, the
  /// dependent multipliers' combinations are fixed by it, and the constrained inertia is
  /// unchanged: In([K J^T; J -delta I]) = In(-delta I) + In(K + J^T J / delta), and for delta
  /// small K + J^T J / delta has the inertia of Z^T K Z on the rows' null space. The step's
  /// rows then hold J dx - delta deta = -c, a relative error of about kRowRegularisation per
  /// Newton iteration, which the next iteration's exact residual removes.
  static constexpr double kRowRegularisation = 1e-6;
  void extended_values(const Eigen::VectorXd& hessian, const Eigen::VectorXd& jacobian,
                       Eigen::VectorXd& out) const;
  /// The control point of each unknown of the bordered matrix (a dof's, a row's centre).
  std::vector<int> extended_groups() const;

  /// r += J^T eta (n_free).
  void add_transpose_product(const Eigen::VectorXd& jacobian, const Eigen::VectorXd& eta,
                             Eigen::Ref<Eigen::VectorXd> r) const;

 private:
  struct Stencil {
    int centre = 0;
    bool loop = false;          // one loop-spacing row (fan = {previous, next}), else two
    int rows = 2;
    int row_start = 0;
    std::vector<int> fan;       // neighbours, counter-clockwise, closed (loop: prev, next)
    Eigen::VectorXd weights;    // mean value / loop weights of the reference (empty: equal)
    std::vector<int> free;      // free index of each of the 3 (k + 1) fan coordinates, or -1
    std::vector<int> order;     // fan coordinates with a free dof, by ascending free index
    int jacobian_start = 0;     // first Jacobian value of row 2 s (row 2 s + 1 follows)
    std::vector<int> hessian_slots;  // pattern position per (a, b) of order, a <= b, packed
  };

  const Assembler& assembler_;
  std::vector<Stencil> stencils_;
  std::vector<Eigen::Matrix<double, 3, 2>> frames_;
  /// Adds a stencil (free dofs, Jacobian layout, Hessian slots); false if it has no free
  /// dof or a coupling outside the Hessian pattern (then it is not gauged).
  bool add_stencil(Stencil s);
  int rows_ = 0;
  std::vector<int> jacobian_free_;  // free dof of each Jacobian value
  SparsePattern extended_;
};

}  // namespace memshell::assembly
