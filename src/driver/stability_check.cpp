// Stability check of a converged step (stability_check.h).
#include "memshell/driver/stability_check.h"

#include <chrono>
#include <string>
#include <utility>

namespace memshell::driver {

StabilityCheck::StabilityCheck(const scene::Scene& scene, const model::Case& c, StopToken stop,
                               Log log)
    : scene_(scene), c_(c), stop_(std::move(stop)), log_(std::move(log)) {}

bool StabilityCheck::enabled() const { return c_.solver.stability; }

scene::StateStability StabilityCheck::reanalyse(const assembly::State& state, double parameter,
                                                const solver::NewtonResult& last) const {
  const int negative = last.inertia.known() ? last.inertia.negative : -1;
  // With the mesh gauge: the eigenpairs on the gauge manifold (the full Hessian's are not
  // the constrained problem's).
  if (gauge_)
    return scene::analyse_gauged_state(scene_.assembler(), *gauge_, newton_->gauge_scale(), state,
                                       parameter, negative, c_.solver.eigenvalues, stop_);
  return scene::analyse_state(scene_.assembler(), state, parameter, negative,
                              c_.solver.eigenvalues, stop_);
}

std::optional<scene::StateStability> StabilityCheck::analyse(std::size_t i,
                                                             const assembly::State& state,
                                                             double parameter,
                                                             const solver::NewtonResult& last) {
  if (!enabled()) return std::nullopt;
  const auto t0 = std::chrono::steady_clock::now();
  scene::StateStability stability = reanalyse(state, parameter, last);
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stability.pairs.inactive_dofs > 0 && !warned_inactive_) {
    warned_inactive_ = true;
    log_.warning(std::to_string(stability.pairs.inactive_dofs) +
                 " free dofs carry no stiffness (no term touches them: exact zero "
                 "eigenvalues, so negative_eigenvalues is unknown); left out of the eigen "
                 "analysis");
  }
  if (c_.solver.eigenvalues > 0 && !stability.pairs.ok)
    log_.warning("step " + std::to_string(i) +
                 ": smallest eigenpairs not computed: " + stability.pairs.failure);
  // The count of the eigenpairs' Hessian against Newton's (step_stability.h): a difference
  // means a mode within the stabilisation's prestress of zero, so the verdict "stable" or
  // "unstable" of that mode is not the membrane's but the stabilisation's. (Not with
  // normal-only updates: Newton's count is then that of the reduced, normal problem, the
  // eigenpairs' that of the full one.)
  const bool comparable_counts = scene_.update() == model::SolverSettings::Update::full;
  if (comparable_counts && c_.solver.eigenvalues > 0 && stability.negative_here >= 0 &&
      stability.sample.negative >= 0 && stability.negative_here != stability.sample.negative)
    log_.warning("step " + std::to_string(i) + ": " + std::to_string(stability.sample.negative) +
                 " negative eigenvalues at convergence, " +
                 std::to_string(stability.negative_here) +
                 " after the stabilisation's re-reference (the smallest eigenvalues are "
                 "those of the latter; history column negative_rereferenced): a mode lies "
                 "within the in-plane stabilisation's prestress of zero, so its sign is the "
                 "stabilisation's, not the membrane's (docs/stability.md, 'Two counts, one state')");
  return stability;
}

}  // namespace memshell::driver
