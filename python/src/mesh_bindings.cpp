// memshell._core.Mesh: reading, arrays, generators, mesh info, repair and writing. The
// import goes through the same clean_polygon_soup as `memshell mesh ...`, so a Python mesh
// is refused for the same problems (NaN coordinates, non-manifold edges, ...), with the
// same MeshError naming the element.
#include <cmath>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "json_convert.h"
#include "memshell/core/error.h"
#include "memshell/discretisation/control_mesh.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/io/clean_polygon_soup.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/io/remesh_isotropic.h"
#include "memshell/mesh/io/write_mesh.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"
#include "memshell/output/mesh_report.h"
#include "memshell/scene/resource_estimate.h"

namespace memshell::python {

namespace {

// The position and face arrays are views of the mesh's own storage (no copy): a vertex is
// three contiguous doubles, a face three contiguous int32 ids.
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
static_assert(sizeof(mesh::Face) == 3 * sizeof(std::int32_t));

py::array read_only(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array vertex_view(const py::object& self) {
  const PyMesh& m = self.cast<const PyMesh&>();
  const auto n = static_cast<py::ssize_t>(m.mesh.vertex_count());
  const double* data = n ? m.mesh.positions.raw().front().data() : nullptr;
  return read_only(py::array_t<double>({n, py::ssize_t(3)},
                                       {py::ssize_t(sizeof(Eigen::Vector3d)), py::ssize_t(sizeof(double))},
                                       data, self));
}

py::array face_view(const py::object& self) {
  const PyMesh& m = self.cast<const PyMesh&>();
  const auto n = static_cast<py::ssize_t>(m.mesh.face_count());
  const std::int32_t* data = n ? &m.mesh.faces.raw().front()[0].value : nullptr;
  return read_only(py::array_t<std::int32_t>(
      {n, py::ssize_t(3)}, {py::ssize_t(sizeof(mesh::Face)), py::ssize_t(sizeof(std::int32_t))},
      data, self));
}

/// A soup from a mesh, for cleaning it again (repair).
mesh::io::PolygonSoup soup_of(const mesh::TriangleMesh& m) {
  mesh::io::PolygonSoup soup;
  soup.points = m.positions.raw();
  for (const mesh::Face& f : m.faces) soup.polygons.push_back({f[0].value, f[1].value, f[2].value});
  soup.polygon_group = m.face_group.raw();
  soup.group_names = m.group_names;
  soup.source = m.source;
  return soup;
}

/// The cleaned soup as a mesh, or MeshError naming the first rejected element; the
/// repaired problems become Python warnings, as read_mesh logs them.
PyMesh cleaned(const mesh::io::PolygonSoup& soup, const std::string& source,
               const mesh::io::CleanOptions& options) {
  mesh::io::CleanResult r = mesh::io::clean_polygon_soup(soup, options);
  r.report.throw_if_rejected(source);
  const Log log = python_warning_log();
  for (const auto& p : r.report.problems) log.warning(p.located(source));
  PyMesh out{std::move(r.mesh), std::move(r.report)};
  out.mesh.source = source;
  return out;
}

PyMesh from_arrays(const py::array& V, const py::array& F, const std::string& source) {
  if (V.ndim() != 2 || V.shape(1) != 3)
    throw InputError("vertices must be an (n, 3) array of positions (nm)", source, "vertices");
  if (F.ndim() != 2 || F.shape(1) != 3)
    throw InputError("faces must be an (m, 3) array of vertex indices", source, "faces");
  const char kind = F.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw InputError("faces must hold integers, got dtype " + py::str(F.dtype()).cast<std::string>(),
                     source, "faces");
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(V);
  const auto f = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(F);
  if (!v) throw InputError("vertices must be numbers", source, "vertices");
  mesh::io::PolygonSoup soup;
  soup.source = source;
  const auto pv = v.unchecked<2>();
  for (py::ssize_t i = 0; i < pv.shape(0); ++i)
    soup.points.emplace_back(pv(i, 0), pv(i, 1), pv(i, 2));
  const auto pf = f.unchecked<2>();
  for (py::ssize_t i = 0; i < pf.shape(0); ++i) soup.polygons.push_back({pf(i, 0), pf(i, 1), pf(i, 2)});
  return cleaned(soup, source, {});
}

PyMesh read(const std::string& path, bool remove_degenerate, bool check_self_intersections) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("is a directory, not a mesh file", path);
  if (const auto bytes = fs::file_size(path, ec); !ec)
    scene::require_within_budget(scene::estimate_import(static_cast<double>(bytes)), 0, path, "");
  mesh::io::CleanOptions options;
  options.remove_degenerate = remove_degenerate;
  options.check_self_intersections = check_self_intersections;
  const Log log = python_warning_log();
  py::gil_scoped_release nogil;  // a large file takes a while; other threads go on
  mesh::io::ImportResult r = mesh::io::import_mesh(path, log, options);
  return PyMesh{std::move(r.mesh), std::move(r.report)};
}

/// A generator spec ("icosphere:R=1,level=3"), refused before it is built when its predicted
/// size exceeds the memory budget (as the command line's MESH argument).
PyMesh generate(const std::string& text) {
  const mesh::GeneratorSpec spec = mesh::parse_generator_spec(text);
  std::string key;
  const double faces = mesh::predicted_face_count(spec, &key);
  scene::require_within_budget(scene::estimate_mesh(faces), 0, text, key);
  PyMesh out;
  {
    py::gil_scoped_release nogil;
    out.mesh = mesh::generate_mesh(spec);
  }
  return out;
}

/// The fields of `memshell mesh info --json`, from the same stage functions (topology,
/// quality, control mesh, import report).
nlohmann::json info(const PyMesh& pm) {
  return output::mesh_report(pm.mesh, pm.report, pm.mesh.source);
}

/// `mesh repair`: degenerate and duplicate faces and isolated vertices removed, orientation
/// fixed, and optionally an isotropic remesh at the given edge length (nm).
PyMesh repair(const PyMesh& pm, std::optional<double> remesh) {
  mesh::io::CleanOptions clean;
  clean.remove_degenerate = true;
  PyMesh out = cleaned(soup_of(pm.mesh), pm.mesh.source, clean);
  out.mesh.named_loops = pm.mesh.named_loops;
  if (!remesh) return out;
  mesh::io::RemeshOptions r;
  r.target_edge_length = *remesh;
  if (!(std::isfinite(*remesh) && *remesh > 0))
    throw InputError("the remesh edge length must be a finite number > 0 (nm)", pm.mesh.source,
                     "remesh");
  const mesh::Quality before = mesh::compute_quality(out.mesh, false);
  scene::require_within_budget(scene::estimate_remesh(before.area, r.target_edge_length), 0,
                               pm.mesh.source, "remesh");
  try {
    py::gil_scoped_release nogil;
    out.mesh = mesh::io::remesh_isotropic(out.mesh, r);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    // CGAL's precondition failures (std::logic_error) on meshes it cannot remesh.
    throw MeshError(std::string("remeshing failed (") + e.what() + ")", pm.mesh.source, "remesh");
  }
  out.mesh.source = pm.mesh.source;
  return out;
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<PyMesh>(m, "Mesh", "A manifold, consistently oriented triangle mesh (nm).")
      .def_static("read", &read, py::arg("path"), py::arg("remove_degenerate") = false,
                  py::arg("check_self_intersections") = false)
      .def_static("from_arrays", &from_arrays, py::arg("vertices"), py::arg("faces"),
                  py::arg("source") = "<arrays>")
      .def_static("generate", &generate, py::arg("spec"))
      .def_property_readonly("vertices", &vertex_view)
      .def_property_readonly("faces", &face_view)
      .def_property_readonly("vertex_count", [](const PyMesh& p) { return p.mesh.vertex_count(); })
      .def_property_readonly("face_count", [](const PyMesh& p) { return p.mesh.face_count(); })
      .def_property_readonly("source", [](const PyMesh& p) { return p.mesh.source; })
      .def_property_readonly("named_loops",
                             [](const PyMesh& p) {
                               py::dict d;
                               for (const auto& [name, v] : p.mesh.named_loops) d[py::str(name)] = v.value;
                               return d;
                             })
      .def_property_readonly("group_names", [](const PyMesh& p) { return p.mesh.group_names; })
      .def_property_readonly("face_groups",
                             [](const PyMesh& p) {
                               return py::array_t<int>(static_cast<py::ssize_t>(p.mesh.face_group.size()),
                                                       p.mesh.face_group.raw().data());
                             })
      .def("info", [](const PyMesh& p) { return to_python(info(p)); })
      .def("repair", &repair, py::arg("remesh") = py::none())
      .def(
          "write",
          [](const PyMesh& p, const std::string& path, bool binary) {
            mesh::io::write_mesh(path, p.mesh,
                                 binary ? mesh::io::MeshEncoding::binary : mesh::io::MeshEncoding::ascii);
          },
          py::arg("path"), py::arg("binary") = false);
}

}  // namespace memshell::python
