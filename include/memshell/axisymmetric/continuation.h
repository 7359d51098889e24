#pragma once
// Pseudo-arc-length continuation of axisymmetric equilibria in one load parameter (Load):
// the tip height or the pulling force of a tether, a rim angle, the pressure. The path
// (x(s), mu(s)) is followed through limit points of mu, e.g. the force maximum of a tether
// pulled under force control, where a load-stepping solve stops.
//
// Each step: predictor x_k + ds tau (tau the unit tangent; the exact tangent at the first
// point, then the secant through the last two points), corrector Newton on the collocation
// equations bordered by the arc-length row  <tau, x - x_pred>_W = 0  on the current mesh.
// W weighs every state entry by 1/(number of entries), L and mu by 1 (scaled units), so the
// step measures an RMS change of the shape and the load together, independent of the mesh.
// A converged point whose collocation error exceeds the tolerance is re-solved at its load
// on a refined mesh before the next step. The step grows by 1.5 after easy corrections,
// halves on failure (down to min_step).
//
// A bud's neck closing onto the axis ends the axisymmetric branch (a pinch-off: the meridian
// would have to cross r = 0). The secant predictor then overshoots into the singular end and
// the corrector comes back on the same branch, which looks like a fold of the load
// (limit_points). With pinch_radius set, the path stops before that, at a neck narrower than
// pinch_radius, and Curve::pinch_load extrapolates the load to a zero neck.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "memshell/axisymmetric/solve.h"

namespace memshell::axisymmetric {

struct ContinuationOptions {
  double start = 0.0;     ///< load at the first point (physical units of the load)
  double stop = 0.0;      ///< the path ends where the load reaches stop
  double step = 0.0;      ///< first arc-length step (scaled units); 0: |stop - start| / 40 scaled
  double max_step = 0.0;  ///< 0: 4 step
  double min_step = 0.0;  ///< 0: step / 1000
  bool adaptive_step = true;
  int max_points = 2000;
  /// The path ends where it first crosses `stop` after this many limit points (a force-
  /// controlled tether: 1, to come back down from the force maximum to a plateau force).
  int limit_points = 0;
  bool keep_solutions = false;  ///< keep every point's Solution in Curve::solutions
  /// The path ends (Curve::pinched) at the first point whose neck_radius (measures.h) is
  /// below this (nm). 0: not checked.
  double pinch_radius = 0.0;
  SolveOptions solve;
};

/// One converged point of the path, physical units.
struct CurvePoint {
  double load = 0.0;          ///< the load parameter
  double axial_force = 0.0;   ///< force on the inner end along +z (pN)
  double inner_height = 0.0;  ///< z at the inner end (nm)
  double total_energy = 0.0;  ///< Solution::total_energy (pN nm)
  double bending_energy = 0.0;
  double arc_length = 0.0;  ///< nm
  double area = 0.0;        ///< nm^2
  double max_error = 0.0;   ///< collocation error estimate
  /// neck_radius (measures.h) of the point (nm): infinite while the meridian has no neck.
  double neck_radius = std::numeric_limits<double>::infinity();
  int nodes = 0;
  int newton_iterations = 0;
};

/// Called with each converged point of a path (the first one too) and its Solution; the path
/// ends there when it returns false (Curve::stopped). A run writes and checks for an
/// interrupt here.
using PointCallback = std::function<bool(const CurvePoint&, const Solution&)>;

struct Curve {
  std::vector<CurvePoint> points;
  std::vector<int> limit_points;  ///< indices i where the load turns between points i-1, i, i+1
  bool reached_stop = false;
  bool pinched = false;  ///< ended at a neck narrower than ContinuationOptions::pinch_radius
  /// pinched: the load where the neck closes, extrapolated linearly in the neck radius from
  /// the last two points.
  double pinch_load = 0.0;
  bool stopped = false;             ///< ended by the PointCallback
  std::string reason;               ///< why the path ended early
  Solution last;                    ///< the last converged solution
  std::vector<Solution> solutions;  ///< one per point, if keep_solutions
};

/// Follows the equilibria of `problem` with `load` from options.start until the load
/// crosses options.stop (after options.limit_points limit points).
/// Throws InputError if the problem is invalid or the load cannot drive it (validate_load),
/// ConvergenceError if the first point does not converge from the built-in guess. A later
/// failure ends the curve early with Curve::reason; the points so far are kept.
Curve trace_load(const Problem& problem, Load load, const ContinuationOptions& options,
                 const PointCallback& on_point = {});

/// The same path from `start`, a solution of `problem` at a nearby load: its mesh and values
/// are the guess of the first point, solved at options.start (a run continuing from its last
/// converged step). ConvergenceError if that first point does not converge.
Curve trace_load(const Problem& problem, Load load, const Solution& start,
                 const ContinuationOptions& options, const PointCallback& on_point = {});

}  // namespace memshell::axisymmetric
