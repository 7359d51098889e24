#pragma once
// The fields `memshell energy --json` prints (docs/reference/output-files.md): the mesh, the
// surface integrals, their cost and the discretisation behind them. One builder for the
// command line and the Python package.

#include <string>

#include <nlohmann/json.hpp>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"

namespace memshell::output {

struct EnergyReportInput {
  std::string source;          ///< the mesh's name
  std::size_t vertices = 0, faces = 0;  ///< of the input mesh
  double setup_s = 0.0;        ///< building the limit surface (s)
};

/// @param[in] s  the limit surface the integrals r were computed on, with moduli
nlohmann::json energy_report(const EnergyReportInput& in, const discretisation::LoopSurface& s,
                             const discretisation::SurfaceIntegrals& r,
                             const discretisation::HelfrichModuli& moduli);

}  // namespace memshell::output
