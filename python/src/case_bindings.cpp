// memshell._core.Case: a case read from a file or built from a Python dict, validated by the
// case file's own schema (model/case_file.h). A dict becomes the TOML table a file would
// have parsed to, so its errors are the file's errors (InputError naming the dotted key).
#include <sstream>

#include <pybind11/stl.h>

#include "bindings.h"
#include "memshell/core/error.h"
#include "memshell/model/case_file.h"
#include "memshell/model/overrides.h"

namespace memshell::python {

namespace {

struct PyCase {
  model::LoadedCase loaded;
};

std::string type_name(py::handle v) { return py::str(py::type::of(v).attr("__name__")); }

void put(toml::table& t, const std::string& key, py::handle v, const std::string& path,
         const std::string& file);

/// Appends the TOML value of a Python value: bool, int, float, str, dict (table), list or
/// tuple or NumPy array (array). NumPy scalars count as the Python number they hold.
void push(toml::array& a, py::handle v, const std::string& path, const std::string& file) {
  toml::table holder;
  put(holder, "v", v, path, file);
  a.push_back(std::move(*holder.get("v")));
}

void put(toml::table& t, const std::string& key, py::handle v, const std::string& path,
         const std::string& file) {
  const bool numpy_bool = py::hasattr(v, "dtype") && py::hasattr(v, "item") &&
                          py::str(v.attr("dtype").attr("kind")).cast<std::string>() == "b";
  if (PyBool_Check(v.ptr()) || numpy_bool) {
    t.insert_or_assign(key, v.attr("__bool__")().cast<bool>());
  } else if (py::isinstance<py::str>(v)) {
    t.insert_or_assign(key, v.cast<std::string>());
  } else if (py::isinstance<py::dict>(v)) {
    toml::table sub;
    for (const auto& [k, item] : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw InputError("keys must be strings, got " + type_name(k), file, path);
      const std::string name = k.cast<std::string>();
      put(sub, name, item, path.empty() ? name : path + "." + name, file);
    }
    t.insert_or_assign(key, std::move(sub));
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) ||
             (py::hasattr(v, "tolist") && py::hasattr(v, "ndim") && v.attr("ndim").cast<int>() > 0)) {
    const py::object seq = py::hasattr(v, "tolist") ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
    toml::array arr;
    std::size_t i = 0;
    for (const auto item : seq) push(arr, item, path + "[" + std::to_string(i++) + "]", file);
    t.insert_or_assign(key, std::move(arr));
  } else if (py::hasattr(v, "__index__") && !py::isinstance<py::float_>(v)) {
    PyObject* index = PyNumber_Index(v.ptr());
    if (!index) throw py::error_already_set();
    t.insert_or_assign(key, py::reinterpret_steal<py::int_>(index).cast<std::int64_t>());
  } else if (py::hasattr(v, "__float__")) {
    t.insert_or_assign(key, py::reinterpret_borrow<py::object>(v).cast<double>());
  } else {
    throw InputError("needs a TOML value (bool, number, string, list or dict), got " +
                         type_name(v),
                     file, path);
  }
}

py::object to_python(const toml::node& n) {
  if (const auto* t = n.as_table()) {
    py::dict d;
    for (const auto& [k, v] : *t) d[py::str(std::string(k.str()))] = to_python(v);
    return d;
  }
  if (const auto* a = n.as_array()) {
    py::list l;
    for (const auto& v : *a) l.append(to_python(v));
    return l;
  }
  if (const auto* b = n.as_boolean()) return py::bool_(b->get());
  if (const auto* i = n.as_integer()) return py::int_(i->get());
  if (const auto* f = n.as_floating_point()) return py::float_(f->get());
  if (const auto* s = n.as_string()) return py::str(s->get());
  std::ostringstream os;  // dates and times: their TOML text
  n.visit([&](const auto& x) { os << x; });
  return py::str(os.str());
}

PyCase from_dict(const py::dict& d, const std::string& file) {
  model::LoadedCase lc;
  lc.file = file;
  toml::table holder;
  put(holder, "case", d, "", file);
  lc.table = std::move(*holder.get("case")->as_table());
  lc.model = model::parse_case(lc.table, file);
  return PyCase{std::move(lc)};
}

/// Sets keys as `--set key=value` arguments do, in order (each recorded among the overrides
/// with its text), then validates the whole case once; on an error the case stays as it was.
void set(PyCase& c, const std::vector<std::tuple<std::string, py::object, std::string>>& items) {
  toml::table table = c.loaded.table;
  for (const auto& [key, value, text] : items) {
    toml::table holder;
    put(holder, "v", value, key, c.loaded.file);
    model::set_key_path(table, key, std::move(*holder.get("v")), c.loaded.file);
  }
  model::Case parsed = model::parse_case(table, c.loaded.file);
  c.loaded.table = std::move(table);
  c.loaded.model = std::move(parsed);
  for (const auto& [key, value, text] : items) c.loaded.overrides.push_back({key, text});
}

py::object get(const PyCase& c, const std::string& key) {
  const toml::node* n = model::find_key_path(c.loaded.table, key);
  if (!n) throw py::key_error(key);
  return to_python(*n);
}

}  // namespace

void bind_case(py::module_& m) {
  py::class_<PyCase>(m, "Case", "A validated case (the model of a case file).")
      .def_static(
          "load",
          [](const std::string& path, const std::vector<std::string>& set_arguments) {
            return PyCase{model::load_case(path, set_arguments)};
          },
          py::arg("path"), py::arg("set") = std::vector<std::string>{})
      .def_static("from_dict", &from_dict, py::arg("data"), py::arg("file"))
      .def("set", &set, py::arg("items"))
      .def("get", &get, py::arg("key"))
      .def("to_dict", [](const PyCase& c) { return to_python(c.loaded.table); })
      .def("to_toml",
           [](const PyCase& c) {
             std::ostringstream os;
             os << c.loaded.table;
             return os.str();
           })
      .def("__copy__", [](const PyCase& c) { return PyCase(c); })
      .def_property_readonly("name", [](const PyCase& c) { return c.loaded.model.name; })
      .def_property_readonly("file", [](const PyCase& c) { return c.loaded.file; })
      .def_property_readonly("description", [](const PyCase& c) { return c.loaded.model.description; })
      .def_property_readonly("parameter",
                             [](const PyCase& c) { return c.loaded.model.continuation.parameter; })
      .def_property_readonly("values",
                             [](const PyCase& c) { return c.loaded.model.continuation.values; })
      .def_property_readonly("overrides", [](const PyCase& c) {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& o : c.loaded.overrides) out.emplace_back(o.key, o.value);
        return out;
      });
}

/// The loaded case of a Python Case (for run_bindings.cpp).
const model::LoadedCase& loaded_case(const py::handle& c) { return c.cast<const PyCase&>().loaded; }

}  // namespace memshell::python
