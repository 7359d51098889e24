// memshell._core.LoopSurface: the Loop limit surface of a mesh (discretisation/loop_surface.h)
// with the integrals of `memshell energy` and the limit-surface fields as NumPy arrays.
// energy() calls the same integrate_surface as the command line on the same surface, so its
// numbers are the command line's, bit for bit.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include "bindings.h"
#include "memshell/output/energy_report.h"
#include "json_convert.h"
#include "memshell/core/error.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/scene/resource_estimate.h"

namespace memshell::python {

namespace {

struct PySurface {
  discretisation::LoopSurface surface;
  std::string source;
  std::size_t vertices = 0, faces = 0;
  double setup_s = 0;  ///< time to build the surface (control mesh, basis, fit)
  double estimate_s = 0;  ///< time of the resource estimate before it (for benchmarks)
};

PySurface make_surface(const PyMesh& pm, const std::string& fit, int quadrature) {
  if (quadrature < 0)
    throw InputError("needs a number of points >= 0 (0: the default rule)", pm.mesh.source,
                     "quadrature");
  discretisation::LoopSurfaceOptions lo;
  lo.fit = discretisation::parse_fit_mode(fit);
  lo.quadrature = quadrature;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  scene::require_within_budget(scene::estimate_run(scene::mesh_size(pm.mesh), 0), 0,
                               pm.mesh.source, "mesh");
  py::gil_scoped_release nogil;
  const auto t1 = clock::now();
  discretisation::LoopSurface s(pm.mesh, lo);
  const auto t2 = clock::now();
  return PySurface{std::move(s), pm.mesh.source, pm.mesh.vertex_count(), pm.mesh.face_count(),
                   std::chrono::duration<double>(t2 - t1).count(),
                   std::chrono::duration<double>(t1 - t0).count()};
}

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The ranges of the case file's [material] keys, as `memshell energy` checks its flags.
void check_moduli(double kB, double H0, double kG) {
  for (const auto& [v, name] : {std::pair{kB, "kB"}, std::pair{H0, "H0"}, std::pair{kG, "kG"}})
    if (!std::isfinite(v)) throw InputError("needs a finite number, got " + text(v), "", name);
  if (kB < 0)
    throw InputError("the bending modulus kB = 2 kappa must be >= 0 (pN nm), got " + text(kB), "",
                     "kB");
}

/// The fields of `memshell energy --json` (wall_time_s: the surface's setup plus this
/// integration, as the command line times both).
nlohmann::json energy(const PySurface& ps, double kB, double H0, double kG) {
  check_moduli(kB, H0, kG);
  discretisation::HelfrichModuli moduli;
  moduli.kB = kB;
  moduli.kG = kG;
  moduli.H0 = H0;
  discretisation::SurfaceIntegrals r;
  {
    py::gil_scoped_release nogil;
    r = discretisation::integrate_surface(ps.surface, moduli);
  }
  return output::energy_report(
      {.source = ps.source, .vertices = ps.vertices, .faces = ps.faces, .setup_s = ps.setup_s},
      ps.surface, r, moduli);
}

/// The limit surface on a grid of 2^levels segments per input edge.
py::dict refined(const PySurface& ps, int levels) {
  if (levels < 0 || levels > 6)
    throw InputError("needs a number of levels in [0, 6]", ps.source, "levels");
  discretisation::LimitMesh lm;
  {
    py::gil_scoped_release nogil;
    lm = ps.surface.limit_mesh(1 << levels);
  }
  py::dict d;
  lm.mesh.source = ps.source + " (limit surface, " + std::to_string(levels) + " levels)";
  std::vector<std::int32_t> source_face;
  for (const auto f : lm.source_face) source_face.push_back(f.value);
  d["mesh"] = py::cast(PyMesh{std::move(lm.mesh), {}});
  d["normals"] = py::cast(std::move(lm.normals));
  d["H"] = py::cast(std::move(lm.H));
  d["K"] = py::cast(std::move(lm.K));
  d["source_face"] = py::array_t<std::int32_t>(static_cast<py::ssize_t>(source_face.size()),
                                               source_face.data());
  return d;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> curvatures(const PySurface& ps) {
  std::pair<Eigen::VectorXd, Eigen::VectorXd> hk;
  py::gil_scoped_release nogil;
  ps.surface.vertex_curvatures(hk.first, hk.second);
  return hk;
}

}  // namespace

void bind_surface(py::module_& m) {
  // Eigen results are returned by value: pybind11 moves them into the NumPy array (no copy).
  py::class_<PySurface>(m, "LoopSurface", "The Loop subdivision limit surface of a mesh.")
      .def(py::init(&make_surface), py::arg("mesh"), py::arg("fit") = "normal",
           py::arg("quadrature") = 0)
      .def("energy", [](const PySurface& s, double kB, double H0,
                        double kG) { return to_python(energy(s, kB, H0, kG)); },
           py::arg("kB") = 1.0, py::arg("H0") = 0.0, py::arg("kG") = 0.0)
      .def("limit_points", [](const PySurface& s) -> Eigen::MatrixX3d {
        return s.surface.limit_positions();
      })
      .def("normals", [](const PySurface& s) -> Eigen::MatrixX3d { return s.surface.limit_normals(); })
      .def("curvatures", &curvatures)
      .def("refined", &refined, py::arg("levels") = 2)
      .def_property_readonly("control_points",
                             [](const PySurface& s) -> Eigen::MatrixX3d { return s.surface.control_points(); })
      .def_property_readonly("control_count", [](const PySurface& s) { return s.surface.control_count(); })
      .def_property_readonly("closed", [](const PySurface& s) { return s.surface.closed(); })
      .def_property_readonly("fit", [](const PySurface& s) { return to_string(s.surface.fit_mode()); })
      .def_property_readonly("fit_residual", [](const PySurface& s) { return s.surface.fit_residual(); })
      .def_property_readonly("fit_amplification",
                             [](const PySurface& s) { return s.surface.fit_amplification(); })
      .def_property_readonly("source", [](const PySurface& s) { return s.source; })
      .def_property_readonly("estimate_time_s", [](const PySurface& s) { return s.estimate_s; });
}

}  // namespace memshell::python
