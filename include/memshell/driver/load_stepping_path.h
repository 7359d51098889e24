#pragma once
// Load stepping (Path): one step per listed value of the continuation parameter. Each step
// ramps the scene's numbers from the previous step's to this step's by a load factor
// p in [0, 1] (solver::ramp_parameter: the whole step first, cut back on failure), the
// stabilisation re-referenced after every sub-step, then relaxes (relaxation.h) and
// re-references once more. A critical point between two steps is located by re-solves at
// fixed load factor inside the step (scene/step_stability.h); with
// continuation.branch_switch a bifurcation is left along the most unstable mode.

#include "memshell/driver/path.h"
#include "memshell/solver/load_stepping.h"

namespace memshell::driver {

class LoadSteppingPath final : public Path {
 public:
  explicit LoadSteppingPath(const PathContext& context);
  std::size_t total_steps() const override;
  double parameter_shown(std::size_t i) const override;
  void resume_after(std::size_t steps) override;
  StepSolution solve(std::size_t i, assembly::State& state) override;
  void after_stability(std::size_t i, assembly::State& state, StepSolution& step,
                       std::optional<scene::StateStability>& stability,
                       const std::optional<scene::StateStability>& previous,
                       std::size_t record_index, StabilityCheck& check) override;
  bool last_step(std::size_t i) const override;

 private:
  void branch_switch(std::size_t i, assembly::State& state, StepSolution& step,
                     std::optional<scene::StateStability>& stability, StabilityCheck& check);

  PathContext ctx_;
  const model::Case& c_;
  solver::LoadSteppingOptions options_;
  scene::SceneParameters previous_;  ///< the scene's numbers at the last converged step
};

}  // namespace memshell::driver
