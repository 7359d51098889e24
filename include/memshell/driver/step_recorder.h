#pragma once
// The history recorder: one converged step as a row of summary.json and history.csv
// (output::StepRecord): energies by category, area, volume, residual, iterations, the
// stability, the case's [[measure]] entries, the path's own columns, and the multipliers
// (global tension and pressure, the local area field, the augmented rims).

#include <cstddef>
#include <optional>
#include <vector>

#include "memshell/assembly/state.h"
#include "memshell/driver/path.h"
#include "memshell/model/case.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"

namespace memshell::driver {

/// @param[in] index  the record's index in summary.json
output::StepRecord record_step(scene::Scene& scene, const model::Case& c,
                               const assembly::State& state, const StepSolution& step,
                               const std::optional<scene::StateStability>& stability,
                               const std::vector<model::Measure>& measures, std::size_t index);

}  // namespace memshell::driver
