#pragma once
// What `memshell run CASE --axisymmetric` writes of one converged 1D solution: its step record
// (the case's measures on the meridian, the energies with the rigid patch and the frame work
// of a sliding rim, as the 3D run counts them) and the surface of revolution (steps/*.vtp).

#include <filesystem>

#include "memshell/axisymmetric/solve.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/axisymmetric_case.h"

namespace memshell::driver {

/// The record of step `step` at the case parameter `parameter`, the 1D load `load`.
output::StepRecord axisymmetric_step_record(const scene::AxisymmetricCase& a, int step,
                                            double parameter, double load,
                                            const axisymmetric::Solution& s);

/// The meridian revolved about z (a .vtp with point fields H, of the cases' +z normal, and
/// psi); `cap`: the flat patch inside the inner rim too.
void write_axisymmetric_surface(const std::filesystem::path& file,
                                const axisymmetric::Solution& s, bool cap);

}  // namespace memshell::driver
