// memshell's exceptions raised as the Python classes of memshell/errors.py, with the C++
// exception's fields (file, key, line; element; step, residual) as attributes. The classes
// are looked up when an exception is translated, so the module keeps no state of its own.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "memshell/core/error.h"
#include "memshell/core/stop_token.h"

namespace memshell::python {

namespace {

void raise(const char* name, const std::string& message, const py::dict& fields) {
  const py::object cls = py::module_::import("memshell.errors").attr(name);
  const py::object exc = cls(message, **fields);
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise("InputError", e.what(), py::dict(py::arg("file") = e.file(), py::arg("key") = e.key(),
                                             py::arg("line") = e.line()));
    } catch (const MeshError& e) {
      raise("MeshError", e.what(), py::dict(py::arg("file") = e.file(),
                                            py::arg("element") = e.element()));
    } catch (const ConvergenceError& e) {
      raise("ConvergenceError", e.what(),
            py::dict(py::arg("step") = e.step(), py::arg("residual") = e.residual()));
    } catch (const Error& e) {
      raise("Error", e.what(), py::dict());
    }
  });
}

Log python_warning_log() {
  return Log(
      [](LogLevel, const std::string& message) {
        py::gil_scoped_acquire gil;  // the import may run without the GIL
        const py::object category = py::module_::import("memshell.errors").attr("MemshellWarning");
        py::module_::import("warnings").attr("warn")(message, category, 2);
      },
      LogLevel::warning);
}

}  // namespace memshell::python
