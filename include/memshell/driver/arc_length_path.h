#pragma once
// Pseudo-arc-length continuation (Path; solver/arc_length.h, docs/solver.md): one path from
// the first to the last listed parameter value, each converged point a step of the outputs,
// at most continuation.arc_length.max_steps + 1 of them. The relaxation passes run inside
// each point, on its hyperplane (relaxation.h through the solver's hook): well posed at a
// limit point, where a re-solve at fixed parameter is singular. Limit points are found where
// dp/ds changes sign (the vertex of the parabola p(s) through the last three points,
// solver/critical_points.h); other changes of the negative count are crossings of the
// branch, located by re-solves between the two points with the path's reference kept; with
// continuation.branch_switch the first bifurcation is left at the next point along its mode.
//
// The scene's numbers at parameter p are interpolated between the first and the last case
// where they depend linearly on p (loads, tension, kB, pressure, H0 values, constraint
// targets; checked at the midpoint), else rebuilt from the case at p (a coat radius, a coat
// size: H0 at a point is a tanh of it). Rebuilding parses the case and evaluates the fields,
// ~ms, three times per corrector iteration (p, p +- h for dF/dp), so it is kept for the
// parameters that need it.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "memshell/driver/path.h"
#include "memshell/solver/arc_length.h"

namespace memshell::driver {

class ArcLengthPath final : public Path {
 public:
  /// What arc length refuses before any work (InputError naming the key): --resume (the
  /// checkpoint does not hold the path's tangent and step) and augmented rims (their
  /// re-solves would be at fixed parameter).
  static void check_supported(const model::Case& c, bool resuming);

  explicit ArcLengthPath(const PathContext& context);
  std::size_t total_steps() const override;
  double parameter_shown(std::size_t i) const override;
  void resume_after(std::size_t steps) override;
  void begin_step(std::size_t i, assembly::State& state) override;
  StepSolution solve(std::size_t i, assembly::State& state) override;
  void after_stability(std::size_t i, assembly::State& state, StepSolution& step,
                       std::optional<scene::StateStability>& stability,
                       const std::optional<scene::StateStability>& previous,
                       std::size_t record_index, StabilityCheck& check) override;
  bool last_step(std::size_t i) const override;
  std::string end_note() const override;

 private:
  scene::SceneParameters parameters(double p) const;
  void locate(std::size_t i, assembly::State& state, StepSolution& step,
              const scene::StateStability& stability, const scene::StateStability& previous,
              std::size_t record_index);
  output::CriticalPointRecord limit_point(std::size_t i, const assembly::State& state,
                                          const StepSolution& step,
                                          const std::optional<scene::StateStability>& stability,
                                          std::size_t record_index);

  /// A bifurcation to leave at the next point.
  struct Switch {
    assembly::State state;
    double parameter;
    Eigen::VectorXd mode, mode_multipliers;
  };

  PathContext ctx_;
  const model::Case& c_;
  double p0_ = 0.0, p1_ = 0.0;  ///< first and last listed values
  scene::SceneParameters from_, to_;
  bool linear_ = true;
  std::size_t step_ = 0;  ///< the point being solved (the relaxation's step)
  std::unique_ptr<solver::ArcLengthContinuation> arc_;
  solver::ArcLengthPoint point_;
  std::vector<std::pair<double, double>> history_;  ///< (arc length, parameter) per point
  double previous_tangent_ = 0.0;
  double step_start_parameter_ = 0.0;
  std::optional<Switch> switch_;
  std::size_t branch_start_ = 0;  ///< the first point of the branch being followed
  int switches_ = 0;
};

}  // namespace memshell::driver
