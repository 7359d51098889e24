#pragma once
// `memshell run CASE --axisymmetric`: the continuation of an AxisymmetricCase solved by the
// 1D stage (memshell/axisymmetric), one solve per value of the case's continuation, each from
// the previous solution. Writes into RunSettings::out_dir what the 3D run writes
// (run_case.h): summary.json and history.csv with the same columns after each converged step,
// and result.pvd with steps/step_NNNN.vtp, the meridian revolved about the z axis.
// A step that does not converge leaves the summary "failed" and throws ConvergenceError
// (exit 3); a stop between steps gives status "interrupted".

#include "memshell/core/log.h"
#include "memshell/scene/axisymmetric_case.h"
#include "memshell/driver/run_case.h"

namespace memshell::driver {

using scene::AxisymmetricCase;

RunResult run_axisymmetric(const AxisymmetricCase& a, const RunSettings& settings, const Log& log);

}  // namespace memshell::driver
