#pragma once
// Stability check of a converged step (solver.stability): the smallest eigenpairs and the
// inertia of the constrained Hessian (scene/step_stability.h), with the warnings a user
// needs to read them: free dofs no term touches, eigenpairs that failed, and a negative
// count that differs between convergence and the stabilisation's re-reference (a mode
// within the stabilisation's prestress of zero: docs/stability.md, "Two counts, one state").

#include <cstddef>
#include <optional>

#include "memshell/assembly/mesh_gauge.h"
#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/core/stop_token.h"
#include "memshell/model/case.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {

class StabilityCheck {
 public:
  /// scene and c must outlive this object.
  StabilityCheck(const scene::Scene& scene, const model::Case& c, StopToken stop, Log log);
  /// With the mesh gauge: its rows and the solver whose row scale they use (both outlive
  /// this check); the eigenpairs are then those on the gauge manifold.
  void set_gauge(const assembly::MeshGauge* gauge, const solver::NewtonSolver* newton) {
    gauge_ = gauge;
    newton_ = newton;
  }
  bool enabled() const;
  /// The stability of step i at `state` (nothing unless enabled()); last: its last solve.
  std::optional<scene::StateStability> analyse(std::size_t i, const assembly::State& state,
                                               double parameter,
                                               const solver::NewtonResult& last);
  /// The same without the warnings (a state re-solved inside the step).
  scene::StateStability reanalyse(const assembly::State& state, double parameter,
                                  const solver::NewtonResult& last) const;
  /// Wall time of the last analysis (s).
  double seconds() const { return seconds_; }

 private:
  const scene::Scene& scene_;
  const model::Case& c_;
  StopToken stop_;
  Log log_;
  const assembly::MeshGauge* gauge_ = nullptr;
  const solver::NewtonSolver* newton_ = nullptr;
  bool warned_inactive_ = false;
  double seconds_ = 0.0;
};

}  // namespace memshell::driver
