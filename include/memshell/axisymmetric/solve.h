#pragma once
// solve_axisymmetric: one equilibrium of an axisymmetric Helfrich membrane (problem.h) by
// collocation with adaptive mesh refinement (collocation.h, mesh_refinement.h) on the shape
// equations (shape_equations.h). Problem struct in, Solution struct out, physical units.

#include <Eigen/Core>
#include <string>

#include "memshell/axisymmetric/collocation.h"
#include "memshell/axisymmetric/problem.h"
#include "memshell/axisymmetric/shape_equations.h"

namespace memshell::axisymmetric {

struct SolveOptions {
  double tolerance = 1e-8;  ///< scaled collocation residual (mesh_refinement.h)
  int initial_nodes = 41;   ///< mesh points of the initial guess
  int max_nodes = 40000;
  NewtonOptions newton;
};

/// An equilibrium, in physical units (nm, pN, pN nm). kB = 2 kappa.
struct Solution {
  bool converged = false;
  std::string reason;           ///< why not, when not converged
  Eigen::VectorXd s;            ///< arc length at the mesh points (nm), 0 .. arc_length
  Eigen::MatrixXd state;        ///< 10 x nodes: psi, r, z, Q, lr, lz, a, eta, Eb, V (StateIndex)
  Eigen::VectorXd psi, r, z;    ///< tangent angle (rad), radius and height (nm) at the mesh points
  Eigen::VectorXd H;            ///< mean curvature (1/nm), H = Q/kB + H0(a)
  double arc_length = 0.0;      ///< L (nm)
  double area = 0.0;            ///< nm^2
  double volume = 0.0;          ///< int pi r^2 dz (nm^3)
  double axial_force = 0.0;     ///< force along +z on the inner end, -2 pi lz (pN): a tether's pull
  double bending_energy = 0.0;  ///< int kB (H - H0)^2 dA (pN nm)
  double gaussian_energy = 0.0;  ///< kG int K dA = 2 pi kG (cos psi(0) - cos psi(L)) (pN nm)
  double tension_energy = 0.0;   ///< gamma A (pN nm)
  double pressure_work = 0.0;    ///< -p V (pN nm)
  double total_energy = 0.0;     ///< the sum of the four (no work of end forces)
  /// The membrane tension at the outer end (pN/nm): gamma, plus the multiplier of the area
  /// constraint when Problem::area is set (-2 pi eta(L)).
  double tension = 0.0;
  double frame_work = 0.0;  ///< -sum of frame_tension pi r^2 over the ends (pN nm), not in total
  double hamiltonian = 0.0;      ///< max |Hm| over the mesh, scaled (a check: 0 on solutions)
  double max_error = 0.0;        ///< the collocation error estimate reached
  int nodes = 0;
  int newton_iterations = 0;
  int refinements = 0;
};

/// Solves from a built-in initial guess (flat annulus or disk at the rims, a sphere of
/// radius guess_radius or 2 gamma / p for a closed surface). A far-from-flat target is
/// better reached by continuation (continuation.h) or from a nearby solution.
/// Throws InputError for an invalid problem; reports non-convergence in Solution::reason.
Solution solve_axisymmetric(const Problem& problem, const SolveOptions& options = {});

/// Solves from `start` (a solution of a nearby problem: its mesh and values are the guess).
Solution solve_axisymmetric(const Problem& problem, const Solution& start,
                            const SolveOptions& options = {});

/// Radius (nm) where the meridian first crosses height z, walking from the inner end;
/// NaN if it never does.
double radius_at_height(const Solution& solution, double z);

// ---- building blocks shared with continuation -------------------------------------------

/// Scaled <-> physical state (componentwise factors of StateIndex) and mesh.
BvpSolution to_scaled(const ScaledProblem& sp, const Solution& s);
Solution to_physical(const ScaledProblem& sp, const BvpSolution& s);

/// The built-in initial guess, scaled, with `nodes` mesh points; p = [L, mu].
BvpSolution initial_guess(const ScaledProblem& sp, int nodes);

/// The extra row mu = value (x's last entry).
ExtraRows fix_load_row(double value);

}  // namespace memshell::axisymmetric
