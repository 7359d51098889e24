#pragma once
// The shape equations of an axisymmetric Helfrich membrane as a first-order system in arc
// length (Juelicher & Seifert 1994, Hamiltonian form), and its boundary conditions, as a
// BvpSystem for the collocation solver.
//
// Energy (per 2 pi, kB = 2 kappa):
//   F/2pi = int [ kB r (H - H0(a))^2 + gamma r - p r^2 sin(psi)/2 ] ds + kG [-cos psi]_0^L
//         + int [ lr (r' - cos psi) + lz (z' - sin psi) + eta (a' - 2 pi r) ] ds,
// with H = (psi' + sin psi / r)/2. The Gaussian term is a boundary term (Gauss-Bonnet) and
// enters only the natural conditions. The momentum conjugate to psi is
// P = kB r (H - H0); we use Q = P / r = kB (H - H0) instead, which stays finite at a pole
// where P/r is 0/0 (the system is then no longer canonical, but equivalent). The Hamiltonian
//   Hm = r Q^2/kB + 2 r Q H0 - Q sin psi + lr cos psi + lz sin psi - gamma r
//        + p r^2 sin(psi)/2 + 2 pi eta r
// is conserved (the Lagrangian does not depend on s), and Hm = 0 because L is free. Hamilton's
// equations in (psi, r, z, Q, lr, lz, a, eta), plus two quadratures:
//   psi' = 2 Q/kB + 2 H0 - sin(psi)/r         r' = cos psi          z' = sin psi
//   Q'   = (lr sin psi - lz cos psi)/r - p r cos(psi)/2
//   lr'  = Q^2/kB - Q sin(psi)/r + gamma - p r sin psi - 2 pi eta
//   lz'  = 0                                 a' = 2 pi r           eta' = -2 r Q dH0/da
//   Eb'  = 2 pi r Q^2 / kB   (bending energy)  V' = pi r^2 sin psi  (volume)
// lz is the axial force: f = -2 pi lz is the force along +z that acts on the inner end
// (a tether's pull), and since lz' = 0 the same axial force is carried across every circle;
// a rim at s = 0 pulled with force F has lz = -F/(2 pi), and F = dE/dz of that rim. For a cylinder
// of radius R: Q = -kB/(2R) (psi = -pi/2), lr = 0, gamma = kB/(4R^2), F = 2 pi sqrt(kB gamma):
// Derenyi's R0 and f0.
//
// Poles (r = 0, sin psi = 0) are regular singular points: sin(psi)/r -> psi', so
// psi' = Q/kB + H0 there, lr sin(psi)/r -> lr psi', and lz = 0 (no point force). The right-
// hand side uses these limits at an end that is a pole (Where::left_end / right_end).
//
// Boundary rows (11 = 10 states + 2 parameters [L, mu] - 1 row the caller adds):
//   s = 0: a = 0, Eb = 0, V = 0, Hm = 0, and three rows for the end;
//   s = L: eta = 0 (a is free there; a = A under a global area constraint, Problem::area, whose
//          multiplier is then eta(L): the tension is gamma - 2 pi eta), and three rows for the end.
// A pole's rows: r = 0, psi = psi_pole, and z = z0 if z is prescribed, else lz = 0.
// A rim's rows, each prescribed or natural (boundary terms of the first variation):
//   r:   r = r0        or  lr = -+ (F_r/(2 pi) + frame_tension r)   (- at s = 0, + at s = L)
//   z:   z = z0        or  lz = -+ F_z/(2 pi)
//   psi: psi = psi0    or  r Q + kG sin psi = 0   (zero moment)
// Everything is solved in scaled units: lengths in `length`, energies in kB (so kB = 1),
// t = s / L in [0, 1] with p[0] = L; p[1] = mu is the load parameter (Load) in scaled units.

#include <Eigen/Core>

#include "memshell/axisymmetric/collocation.h"
#include "memshell/axisymmetric/problem.h"

namespace memshell::axisymmetric {

/// Components of the state vector y.
enum StateIndex : int { kPsi = 0, kR, kZ, kQ, kLr, kLz, kArea, kEta, kBend, kVol, kStateSize };

/// A Problem in scaled units (lengths / length, energies / kB) with its load parameter.
struct ScaledProblem {
  double length = 1.0;  ///< the length unit (nm)
  double kB = 1.0;      ///< the energy unit (pN nm)
  Problem p;            ///< kB = 1, every field scaled
  Load load = Load::pressure;
};

/// Scales `problem`: length = sqrt(kB / gamma) if gamma > 0, else the largest rim radius,
/// else the closed surface's guess radius.
ScaledProblem scale_problem(const Problem& problem, Load load);

/// Physical <-> scaled values of the load (nm, rad, pN, pN/nm^2).
double to_scaled_load(const ScaledProblem& sp, double physical);
double to_physical_load(const ScaledProblem& sp, double scaled);

/// The value of the load in the (physical) problem, e.g. *inner.z for inner_height.
double load_value(const Problem& problem, Load load);
/// A copy of `problem` with the load set to `value` (physical units).
Problem with_load(const Problem& problem, Load load, double value);

/// The collocation system: n = 10, parameters [L, mu].
BvpSystem make_shape_system(const ScaledProblem& sp);

/// Spontaneous curvature at area coordinate a and its derivative (scaled units).
void spontaneous_curvature(const SpontaneousCurvature& h, double a, double& H0, double& dH0);

/// The scaled problem's coat with the load parameter mu in place (Load::coat_H0, coat_area).
SpontaneousCurvature loaded_coat(const ScaledProblem& sp, double mu);

/// The Hamiltonian Hm(y) (scaled units; 0 on solutions).
double hamiltonian(const ScaledProblem& sp, const Eigen::VectorXd& y, double mu);

}  // namespace memshell::axisymmetric
