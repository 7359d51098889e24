// The history recorder (step_recorder.h).
#include "memshell/driver/step_recorder.h"

#include "memshell/discretisation/surface_integrals.h"
#include "memshell/scene/measures.h"

namespace memshell::driver {

output::StepRecord record_step(scene::Scene& scene, const model::Case& c,
                               const assembly::State& state, const StepSolution& step,
                               const std::optional<scene::StateStability>& stability,
                               const std::vector<model::Measure>& measures, std::size_t index) {
  const auto& surf = scene.surface_at(state.x);
  const auto& e = step.last.energy;
  using EC = physics::EnergyCategory;
  output::StepRecord rec;
  rec.step = static_cast<int>(index);
  rec.parameter = step.parameter;
  rec.energy.bending = e.category(EC::bending);
  rec.energy.gaussian = e.category(EC::gaussian);
  rec.energy.tension = e.category(EC::tension);
  rec.energy.constraint =
      e.category(EC::constraint) + e.category(EC::stabilisation) + e.category(EC::boundary);
  rec.energy.total = e.total;
  rec.area = discretisation::surface_area(surf);
  if (surf.closed()) rec.volume = discretisation::enclosed_volume(surf);
  rec.residual = step.last.relative_residual;
  rec.newton_iterations = step.iterations;
  if (c.solver.stability && step.last.inertia.known())
    rec.negative_eigenvalues = step.last.inertia.negative;
  if (stability && stability->sample.eigenvalues.size() > 0) {
    const Eigen::VectorXd& ev = stability->sample.eigenvalues;
    rec.smallest_eigenvalues.assign(ev.data(), ev.data() + ev.size());
    rec.min_eigenvalue = ev[0];
  }
  rec.measures = scene::compute_measures(scene, state, measures);
  rec.measures.insert(rec.measures.end(), step.measures.begin(), step.measures.end());
  // Multipliers: L = E + lambda_A (A - A0) + lambda_V (V - V0); lambda_A is the tension, the
  // pressure (inside minus outside, work -p V) is -lambda_V.
  if (scene.area_constraint() >= 0)
    rec.measures.emplace_back("tension_multiplier", state.multipliers[scene.area_constraint()]);
  if (scene.volume_constraint() >= 0)
    rec.measures.emplace_back("pressure_multiplier", -state.multipliers[scene.volume_constraint()]);
  // Local area: max |J - 1|, the mean multiplier lambda (the membrane tension, pN/nm) and its
  // variation over the surface.
  const RelaxationReport& r = step.relaxation;
  if (scene.has_local_area()) {
    rec.measures.emplace_back("local_area_error", r.area_error);
    rec.measures.emplace_back("local_area_tension", scene.local_area_field()->mean());
    rec.measures.emplace_back("local_area_tension_spread", scene.local_area_field()->spread());
    rec.measures.emplace_back("local_area_tension_rms", scene.local_area_field()->rms_deviation());
    rec.measures.emplace_back("local_area_updates", static_cast<double>(r.area_updates));
  }
  if (scene.has_rim_multipliers()) {
    rec.measures.emplace_back("rim_slope_error", r.rim_error.slope);
    rec.measures.emplace_back("rim_position_error", r.rim_error.position);
    rec.measures.emplace_back("rim_slope_error_pointwise", r.rim_error.slope_pointwise);
    rec.measures.emplace_back("rim_slope_multiplier_max",
                              scene.rim_field()->max_slope_multiplier());
    rec.measures.emplace_back("rim_multiplier_updates", static_cast<double>(r.rim_updates));
  }
  return rec;
}

}  // namespace memshell::driver
