#pragma once
// Critical points of a continuation in one parameter p: where an eigenvalue
// crosses zero between steps, the critical point is located by bisection on the step and
// classified as a limit point or a bifurcation.
//
// Detection: between two converged steps a and b, the number of negative eigenvalues of
// the constrained Hessian changes (KktSolver::constrained_inertia), or, if a count is not
// known, the smallest computed eigenvalue changes sign.
//
// Location: the eigenvalue with index j = min(neg_a, neg_b) (ascending; the one that
// crosses zero) is a continuous function mu_j(p) with opposite signs at the two ends. Its
// root is bracketed and found by the Illinois variant of regula falsi (superlinear,
// never leaves the bracket; Dowell & Jarratt 1971), safeguarded: two regula-falsi steps
// that do not halve the bracket are followed by a bisection (mu_j may be kinked: the
// smallest of several eigenvalues, e.g. a flat in-plane mode until the crossing one passes
// below it, so successive estimates may agree far from the root). It stops when the
// bracket is shorter than tolerance * |b - a|. A sample that fails (Newton does not converge there) or an index j
// that was not computed falls back to bisection, on the negative count where mu_j is not
// available.
//
// Classification (Seydel 2010, "Practical Bifurcation and Stability Analysis", sec. 5.5):
// at a critical point the Jacobian of the extended residual F(u, lambda; p) (free dofs and
// constraints) has the null vector q = [phi; nu] (eigen_analysis.h, eq. (1) with mu = 0).
// If q^T dF/dp != 0 the augmented Jacobian [J, dF/dp] has full rank and the branch turns
// back: a limit point (fold). If q^T dF/dp = 0 branches cross: a bifurcation (here, the
// symmetric branch loses stability to a mode that the load does not drive, e.g. a
// symmetry-breaking mode). Measured by the cosine |q^T dF/dp| / (|q| |dF/dp|) against a
// tolerance; dF/dp = 0 (the load does not act at all) also counts as a bifurcation.

#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace memshell::solver {

enum class CriticalType { limit_point, bifurcation };
const char* to_string(CriticalType t);

/// Stability data of one converged state at parameter p.
struct StabilitySample {
  double parameter = 0.0;
  /// Smallest eigenvalues of the constrained Hessian, ascending (may be empty).
  Eigen::VectorXd eigenvalues;
  /// Negative eigenvalue count, -1 if unknown.
  int negative = -1;
};

/// Whether a critical point lies between two samples (see the header comment).
bool crosses_critical(const StabilitySample& a, const StabilitySample& b);

struct Classification {
  CriticalType type = CriticalType::bifurcation;
  /// |q^T dF/dp| / (|q| |dF/dp|) in [0, 1]; 0 if dF/dp = 0.
  double cosine = 0.0;
};

/// |q^T f| / (|q| |f|), 0 if either vanishes (not clamped to 1: rounding may exceed it).
double alignment_cosine(const Eigen::VectorXd& q, const Eigen::VectorXd& f);

/// dF/dp by the central difference (F(p + h) - F(p - h)) / 2h, F(p + h) evaluated first.
/// F may change the problem (e.g. set the scene to its parameter): the caller sets it back.
/// Exact up to rounding where F is linear in p, else with the error h^2 |F_ppp| / 6.
Eigen::VectorXd central_difference(const std::function<Eigen::VectorXd(double)>& F, double p,
                                   double h);

/// The limit point of a path through three consecutive points (s_k, p_k), arc length s and
/// parameter p, between which dp/ds changed sign: the vertex of the parabola p(s) through
/// them, if its s lies within [s0, s2]; nothing if the parabola is degenerate (a straight
/// line, or non-finite) or its vertex lies outside.
std::optional<double> parabola_vertex(double s0, double p0, double s1, double p1, double s2,
                                      double p2);

/// @param[in] null_vector  q = [phi; nu] (n + m), the critical mode with its multipliers
/// @param[in] dF_dp        derivative of the extended residual [r_x; r_c] w.r.t. p (n + m)
/// @param[in] tolerance    cosines below it mean bifurcation
Classification classify_critical(const Eigen::VectorXd& null_vector,
                                 const Eigen::VectorXd& dF_dp, double tolerance = 1e-3);

struct LocateOptions {
  /// Stop when the bracket is shorter than tolerance * |b - a| (of the first bracket).
  double tolerance = 1e-3;
  /// Samples (re-solves) at most.
  int max_samples = 12;
};

struct CriticalLocation {
  bool ok = false;  ///< false: no sign change to follow or every sample failed
  /// The estimate: the regula-falsi root of the final bracket (parameter units).
  double parameter = 0.0;
  /// mu_j at the bracket end nearest the estimate (pN/nm).
  double eigenvalue = 0.0;
  /// Index j of the crossing eigenvalue (ascending).
  int index = 0;
  int samples = 0;
  /// The final bracket (lower: the end on a's side).
  StabilitySample lower, upper;
};

/// Re-solve at parameter p (from the last converged state before the crossing) and return
/// its stability data, or nothing if Newton did not converge.
using SampleAt = std::function<std::optional<StabilitySample>(double p)>;

/// Locate the critical parameter between a and b (crosses_critical(a, b) must hold).
CriticalLocation locate_critical(const StabilitySample& a, const StabilitySample& b,
                                 const SampleAt& sample, const LocateOptions& options = {});

}  // namespace memshell::solver
