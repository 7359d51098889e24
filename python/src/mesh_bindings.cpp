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

double loop_length(const mesh::TriangleMesh& m, const std::vector<mesh::VertexId>& loop) {
  double l = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    l += (m.positions[loop[(i + 1) % loop.size()]] - m.positions[loop[i]]).norm();
  return l;
}

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

// The "loop_subdivision" block of `mesh info --json`: the same facts from build_control_mesh.
nlohmann::json loop_facts(const mesh::TriangleMesh& m) {
  discretisation::ControlMesh cm;
  try {
    cm = discretisation::build_control_mesh(m);
  } catch (const MeshError& e) {
    return {{"error", e.what()}};
  }
  std::vector<int> faces_at(cm.input_vertex_count, 0);
  for (const auto& f : cm.mesh.faces)
    for (const mesh::VertexId v : f)
      if (v.index() < cm.input_vertex_count) ++faces_at[v.index()];
  int extraordinary = 0;
  for (const int k : faces_at) extraordinary += k != 6;
  return {{"extraordinary_vertices", extraordinary},
          {"multi_extraordinary_faces", cm.multi_ev_faces},
          {"global_subdivision", cm.subdivision_steps > 0},
          {"global_subdivisions", cm.subdivision_steps},
          {"control_points", cm.mesh.vertex_count()},
          {"ghost_control_points", cm.ghost_count}};
}

/// The fields of `memshell mesh info --json`, from the same stage functions (topology,
/// quality, control mesh, import report).
nlohmann::json info(const PyMesh& pm) {
  const mesh::TriangleMesh& m = pm.mesh;
  std::optional<mesh::Connectivity> conn;
  try {
    conn.emplace(m);
  } catch (const MeshError& e) {
    if (!e.file().empty()) throw;
    throw MeshError(e.what(), m.source, e.element());
  }
  const mesh::Topology topo = mesh::compute_topology(m, *conn);
  const mesh::Quality q = mesh::compute_quality(m, topo.closed);
  nlohmann::json j;
  j["file"] = m.source;
  j["vertices"] = topo.vertices;
  j["faces"] = topo.faces;
  j["edges"] = topo.edges;
  j["boundary_loops"] = nlohmann::json::array();
  for (const auto& loop : topo.boundary_loops)
    j["boundary_loops"].push_back({{"vertices", loop.size()},
                                   {"first_vertex", loop.empty() ? -1 : loop.front().value},
                                   {"length", loop_length(m, loop)}});
  j["components"] = topo.components;
  j["genus"] = topo.genus;
  j["euler_characteristic"] = topo.euler_characteristic;
  j["closed"] = topo.closed;
  j["oriented"] = true;  // Connectivity accepts only consistently oriented meshes
  j["valence_histogram"] = nlohmann::json::object();
  for (const auto& [valence, count] : topo.valence_histogram)
    j["valence_histogram"][std::to_string(valence)] = count;
  j["min_angle_deg"] = q.min_angle_deg;
  j["max_aspect_ratio"] = finite_or_null(q.max_aspect_ratio);
  j["bbox"] = {{"min", {q.bbox.min().x(), q.bbox.min().y(), q.bbox.min().z()}},
               {"max", {q.bbox.max().x(), q.bbox.max().y(), q.bbox.max().z()}}};
  j["area"] = q.area;
  if (topo.closed && q.volume) j["volume"] = *q.volume;
  j["loop_subdivision"] = loop_facts(m);
  j["problems"] = nlohmann::json::array();
  for (const auto& p : pm.report.problems)
    j["problems"].push_back({{"kind", p.kind},
                             {"action", mesh::io::to_string(p.action)},
                             {"element_type", p.element_type},
                             {"elements", p.elements},
                             {"count", p.count},
                             {"message", p.message}});
  return j;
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
