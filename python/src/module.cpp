// The extension module memshell._core; the package memshell (python/memshell/__init__.py)
// re-exports it with the Python-side classes.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "memshell/solver/mpi_session.h"
#include "memshell/version.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "memshell's C++ stages (use the package memshell, not this module)";
  m.attr("__version__") = memshell::version_string;
  // MPI and PETSc for the interpreter's lifetime in a build with the PETSc backend (its
  // serial LDL^T needs MPI too; solver/mpi_session.h), ended when the module goes.
  m.add_object("_mpi_session",
               pybind11::capsule(new memshell::solver::MpiSession(), [](void* p) {
                 delete static_cast<memshell::solver::MpiSession*>(p);
               }));
  memshell::python::bind_errors(m);
  memshell::python::bind_mesh(m);
  memshell::python::bind_surface(m);
  memshell::python::bind_case(m);
  memshell::python::bind_run(m);
}
