#pragma once
// The pieces of the memshell Python module (module.cpp calls each bind_* once). Each file
// converts between Python and one stage's public types; none computes anything itself.

#include <string>

#include <pybind11/pybind11.h>

#include "memshell/core/log.h"
#include "memshell/mesh/io/mesh_problem.h"
#include "memshell/mesh/triangle_mesh.h"

namespace memshell::model {
struct LoadedCase;
}

namespace memshell::python {

namespace py = pybind11;

/// A mesh as Python holds it: the mesh and the problems its import reported (mesh info's
/// "problems").
struct PyMesh {
  mesh::TriangleMesh mesh;
  mesh::io::MeshReport report;
};

/// memshell's C++ exceptions as the package's Python classes (memshell/errors.py).
void bind_errors(py::module_& m);
void bind_mesh(py::module_& m);
void bind_surface(py::module_& m);
void bind_case(py::module_& m);
void bind_run(py::module_& m);

/// The loaded case held by a memshell._core.Case (case_bindings.cpp).
const model::LoadedCase& loaded_case(const py::handle& c);

/// A Log whose warnings go to Python's warnings.warn (category memshell.MemshellWarning);
/// it takes the GIL for each message, so it also serves code running without it.
Log python_warning_log();

}  // namespace memshell::python
