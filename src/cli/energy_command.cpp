// `memshell energy MESH [--kB X] [--kG X] [--H0 X] [--fit normal|interpolate|control|quasi]
//                        [--quadrature N] [--json]`
// Area, enclosed volume, int H^2 dA, int K dA and the Helfrich bending energy of the Loop
// limit surface of a mesh file or of a generated mesh (for studies):
//   icosphere:R=1,level=3            cube_sphere:R=1,n=8
//   torus:R=1.414,r=1,n=32,m=16      tube:R=1,L=4,h=0.2
//   disk:R=1,h=0.1                   annulus:r=0.5,R=1,h=0.1
//   random_sphere:R=1,n=500,separation=0.5
// with optional perturbations on any of them: jitter=A (fraction of the local shortest
// edge; spheres keep their radius), flips=F (fraction of interior edges), seed=S
// (parsed by memshell/mesh/generator_spec.h).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "memshell/cli/commands.h"
#include "memshell/output/energy_report.h"
#include "memshell/cli/mesh_argument.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/scene/resource_estimate.h"

namespace memshell::cli {

namespace {

// The flags get the ranges of the case file's [material] keys (kB >= 0, all finite).
void check_energy_flags(const EnergyOptions& o) {
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  auto finite = [&](double v, const char* flag) {
    if (!std::isfinite(v)) throw InputError("needs a finite number, got " + text(v), "", flag);
  };
  finite(o.kB, "--kB");
  finite(o.kG, "--kG");
  finite(o.H0, "--H0");
  if (o.kB < 0)
    throw InputError("the bending modulus kB = 2 kappa must be >= 0 (pN nm), got " + text(o.kB),
                     "", "--kB");
  if (o.quadrature < 0)
    throw InputError("needs a number of points >= 0 (0: the default rule)", "", "--quadrature");
}

}  // namespace

int energy(const EnergyOptions& o) {
  using namespace discretisation;
  check_energy_flags(o);
  const mesh::TriangleMesh m =
      load_mesh_argument(o.mesh, stderr_log(LogLevel::warning), {}, o.max_memory_bytes, true).mesh;
  // The limit surface's resource estimate from the mesh itself (a file is known only now).
  scene::require_within_budget(scene::estimate_run(scene::mesh_size(m), 0), o.max_memory_bytes,
                               o.mesh, "MESH");
  const auto t0 = std::chrono::steady_clock::now();
  LoopSurfaceOptions lo;
  lo.fit = parse_fit_mode(o.fit);
  lo.quadrature = o.quadrature;
  const LoopSurface s(m, lo);
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  HelfrichModuli moduli;
  moduli.kB = o.kB;
  moduli.kG = o.kG;
  moduli.H0 = o.H0;
  const SurfaceIntegrals r = integrate_surface(s, moduli);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ControlMesh& cm = s.control_mesh();
  if (const std::string w = fit_quality_warning(s); !w.empty())
    stderr_log().warning("energy: " + w);

  if (o.json) {
    const nlohmann::json j = output::energy_report(
        {.source = m.source, .vertices = m.vertex_count(), .faces = m.face_count(), .setup_s = setup_s},
        s, r, moduli);
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("mesh            %s (%zu vertices, %zu faces, %s)\n", m.source.c_str(),
                m.vertex_count(), m.face_count(), cm.closed ? "closed" : "open");
    std::printf("discretisation  %zu control points (%d ghosts), %zu elements, %d-point rule, "
                "%d global subdivision(s)\n",
                s.control_count(), cm.ghost_count, s.elements().size(), s.rule().size(),
                cm.subdivision_steps);
    std::printf("fit             %s, residual %.3e nm, amplification %.3g\n", to_string(s.fit_mode()),
                s.fit_residual(), s.fit_amplification());
    std::printf("area            %.12g nm^2\n", r.area);
    if (r.volume) std::printf("volume          %.12g nm^3\n", *r.volume);
    std::printf("int H^2 dA      %.12g\n", r.willmore);
    std::printf("int K dA        %.12g\n", r.gaussian);
    std::printf("bending         %.12g pN nm  (kB = 2 kappa = %g, kG = %g, H0 = %g)\n", r.bending,
                o.kB, o.kG, o.H0);
    std::printf("wall time       %.3f s (%ld quadrature points)\n", wall, r.quadrature_points);
  }
  return 0;
}

}  // namespace memshell::cli
