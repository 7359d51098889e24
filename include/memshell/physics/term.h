#pragma once
// The interface every physics term implements (after MFEM's
// NonlinearFormIntegrator): energy, gradient and Hessian on one element's control points.
// Assembly is generic over it. A term's pointwise density lives apart from the
// quadrature loop (see pointwise_term.h). Terms are held by unique_ptr in the scene,
// which holds only the terms its case asks for.

#include <string>

#include <Eigen/Core>

#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/surface_point.h"

namespace memshell::physics {

/// Where a term's energy is reported in summary.json ("energy" object).
enum class EnergyCategory { bending, gaussian, tension, constraint, stabilisation, load, boundary };
const char* to_string(EnergyCategory c);

/// Which elements a term integrates over: surface triangles, boundary edges, or node
/// patches (the union of the elements around a node, discretisation/node_patches.h; the
/// ElementState's basis then carries only the union's controls, and the term knows the
/// members).
enum class Domain { surface, boundary, node_patch };

/// One element as a term sees it.
struct ElementState {
  const discretisation::ElementBasis& basis;
  /// n x 3 current control points (nm), rows in basis.controls order.
  Eigen::Ref<const Eigen::MatrixX3d> x;
  /// n x 3 reference control points (nm).
  Eigen::Ref<const Eigen::MatrixX3d> X;
  /// Index of the element in the term's domain (for per-element field values).
  int element = 0;
};

/// Derivatives with respect to the 18-number jet (x, a1, a2, a11, a12, a22; variable 3 k + c),
/// for the fused assembly of pointwise terms (add_jet_derivatives).
using JetGradient = Eigen::Matrix<double, 18, 1>;
using JetHessian = Eigen::Matrix<double, 18, 18>;

class Term {
 public:
  virtual ~Term() = default;
  virtual std::string name() const = 0;
  virtual EnergyCategory category() const = 0;
  virtual Domain domain() const { return Domain::surface; }
  /// Energy of the element (pN nm).
  virtual double energy(const ElementState& e) const = 0;
  /// @param[out] g  3n gradient (pN), layout (x0, y0, z0, x1, ...), overwritten
  virtual void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const = 0;
  /// @param[out] h  3n x 3n symmetric Hessian (pN/nm), same layout, overwritten
  virtual void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const = 0;
  /// All three at once (what assembly calls); terms override it to share work.
  /// g and h are written only when the matching want_* flag is set.
  virtual void evaluate(const ElementState& e, bool want_gradient, bool want_hessian,
                        double& energy_out, Eigen::Ref<Eigen::VectorXd> g,
                        Eigen::Ref<Eigen::MatrixXd> h) const {
    energy_out = energy(e);
    if (want_gradient) gradient(e, g);
    if (want_hessian) hessian(e, h);
  }

  /// True if the term is a pointwise density of the jet (PointwiseTerm): then assembly may
  /// sum the jet derivatives of all terms of an element at each quadrature point and apply
  /// the chain rule through the basis once per element (assembler.h, fused path).
  virtual bool has_jet_density() const { return false; }
  /// Pointwise terms only: the density f (per unit parametric measure) at quadrature point
  /// q with current / reference jets x, X; adds wg df/dj to *g and wh d2f/dj2 (full,
  /// symmetric) to *h where non-null. Only the jet variables the term reads are touched.
  virtual double add_jet_derivatives(const ElementState& e, int q,
                                     const discretisation::Jet<double>& x,
                                     const discretisation::Jet<double>& X, double wg,
                                     JetGradient* g, double wh, JetHessian* h) const {
    return 0.0;
  }
};

}  // namespace memshell::physics
