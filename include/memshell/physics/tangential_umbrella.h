#pragma once
// The tangential umbrella of a control point: the in-plane offset of a control point from
// the centroid of its neighbours, the quantity whose vanishing fixes where the control
// points sit along the surface (the mesh gauge, assembly/mesh_gauge.h).
//
// At control point c with neighbours x_0 .. x_{k-1} (counter-clockwise, a closed fan or,
// on a boundary, an open one):
//     d = sum_j w_j (x_c - x_j)                    the umbrella vector, constant weights w_j,
//     s = sum_f (x_a - x_c) x (x_b - x_c)          over the fan's faces (a, b) = (j, j + 1),
//     n = s / |s|                                  the area-weighted normal of the fan,
//     g = d - n (n . d)                            the umbrella's tangential part.
// With w_j = 1, d is the gradient of the spring energy Q = 1/2 sum_edges |x_i - x_j|^2 at
// c, and g = 0 puts each control point at the centroid of its neighbours. With the mean
// value weights of a reference fan (mean_value_weights: Floater 2003, in the fan's tangent
// plane) g vanishes at that reference, so g = 0 keeps each control point where it sat among
// its neighbours: a graded mesh stays graded. The function here evaluates the
// scalar w . g for a constant vector w with its exact gradient and Hessian with respect to
// the fan's 3 (k + 1) coordinates (centre first), by hand-derived formulas (the expressions
// are short polynomials and one normalisation; a dual number over up to 3 (k + 1) = 48
// variables would cost a dense 48 x 48 update per operation).
//
// Derivation (u_j = x_j - x_c; d = -sum_j w_j u_j and s depend on the u_j only):
//     A = w . n, B = n . d, w . g = w . d - A B,
//     grad A = ds^T P w / |s|,   grad B = ds^T P d / |s| + dd^T n   (dd = -w_j I per block),
//     hess (w . g) = -(grad A grad B^T + grad B grad A^T) - B hess A - A hess B,
//     hess A = ds^T H(w) ds + S(P w / |s|),
//     hess B = ds^T H(d) ds + S(P d / |s|) + ds^T P dd / |s| + dd^T P ds / |s|,
// with P = I - n n^T, H(v) = [3 (n . v) n n^T - (n . v) I - v n^T - n v^T] / |s|^2 the
// Hessian of v . s / |s| in s, and S(v) the Hessian of v . s in the u (the blocks
// -[v]x at (a, b) and [v]x at (b, a) of each face). The chain rule to the x is linear:
// d/dx_j = d/du_j, d/dx_c = -sum_j d/du_j.

#include <Eigen/Core>

namespace memshell::physics {

/// Most neighbours of one control point (valence) the kernel handles.
inline constexpr int kMaxUmbrellaValence = 15;
inline constexpr int kMaxUmbrellaVariables = 3 * (kMaxUmbrellaValence + 1);

using UmbrellaGradient =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxUmbrellaVariables, 1>;
using UmbrellaHessian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                      kMaxUmbrellaVariables, kMaxUmbrellaVariables>;

/// The area vector s of the fan (its length is twice the fan's area; nm^2).
/// @param[in] x       (k + 1) x 3 positions: the centre, then the neighbours in fan order
/// @param[in] closed  whether face (k - 1, 0) closes the fan
Eigen::Vector3d fan_area_vector(const Eigen::Ref<const Eigen::MatrixX3d>& x, bool closed);

/// The tangential umbrella g (nm) at the fan's centre (header comment).
/// @param[in] weights  the k neighbour weights; empty = all 1
Eigen::Vector3d tangential_umbrella(const Eigen::Ref<const Eigen::MatrixX3d>& x, bool closed,
                                    const Eigen::VectorXd& weights = {});

/// Mean value weights of the fan's centre with respect to its neighbours, projected into the
/// fan's tangent plane (closed fans), scaled to sum to k: sum_j w_j P (x_j - x_c) = 0. Equal
/// for a regular fan. Throws Error if the projected fan is not star-shaped about its centre
/// (an angle outside (0, pi)).
Eigen::VectorXd mean_value_weights(const Eigen::Ref<const Eigen::MatrixX3d>& x);

/// w . g with its gradient and Hessian with respect to the 3 (k + 1) coordinates of x
/// (layout x_c, y_c, z_c, x_0, ...), with neighbour weights (empty = all 1). Throws Error
/// when the valence exceeds kMaxUmbrellaValence or the fan is degenerate (s = 0).
/// @param[out] grad  if non-null: the gradient
/// @param[out] hess  if non-null: the (symmetric) Hessian
double weighted_tangential_umbrella(const Eigen::Ref<const Eigen::MatrixX3d>& x, bool closed,
                                    const Eigen::Vector3d& w, UmbrellaGradient* grad,
                                    UmbrellaHessian* hess, const Eigen::VectorXd& weights = {});

}  // namespace memshell::physics

namespace memshell::physics {

/// The spacing of a point along a loop (a rim, the ghost layer's outer edge): with
/// t = (x_n - x_p) / |x_n - x_p| the direction through its loop neighbours and
/// e = w_p (x_c - x_p) + w_n (x_c - x_n), the value t . e (nm) vanishes where the point
/// divides its neighbours in the ratio w_n : w_p along t. With w_p = 2 s_n / (s_p + s_n),
/// w_n = 2 s_p / (s_p + s_n) from a reference's along-loop distances s_p, s_n it vanishes at
/// that reference. Exact gradient and Hessian with respect to (x_c, x_p, x_n) (9 numbers) by
/// second-order dual numbers.
/// @param[in] x  3 x 3 positions: the point, its previous and its next neighbour
double loop_spacing(const Eigen::Ref<const Eigen::MatrixX3d>& x, const Eigen::Vector2d& weights,
                    Eigen::Matrix<double, 9, 1>* grad, Eigen::Matrix<double, 9, 9>* hess);

/// The weights (w_p, w_n) for which loop_spacing vanishes at x (header comment of it).
/// Throws Error when the point does not lie between its neighbours along t.
Eigen::Vector2d loop_spacing_weights(const Eigen::Ref<const Eigen::MatrixX3d>& x);

}  // namespace memshell::physics
