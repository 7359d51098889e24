// The extension module memshell._core; the package memshell (python/memshell/__init__.py)
// re-exports it with the Python-side classes.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "memshell/version.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "memshell's C++ stages (use the package memshell, not this module)";
  m.attr("__version__") = memshell::version_string;
  memshell::python::bind_errors(m);
  memshell::python::bind_mesh(m);
  memshell::python::bind_surface(m);
  memshell::python::bind_case(m);
  memshell::python::bind_run(m);
}
