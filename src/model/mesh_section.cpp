#include "memshell/model/mesh_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/mesh/generators.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> generator_params = {
    "radius", "level", "edge_length", "edge_length_outer", "regular_rims", "inner", "outer",
    "length", "R", "r", "n_major", "n_minor"};

// Keys a generator takes but does not require.
bool optional_param(const std::string& p) {
  return p == "edge_length_outer" || p == "regular_rims";
}

std::vector<std::string> params_of(MeshSpec::Generator g) {
  using G = MeshSpec::Generator;
  switch (g) {
    case G::icosphere:
      return {"radius", "level"};
    case G::disk:
      return {"radius", "edge_length", "edge_length_outer", "regular_rims"};
    case G::annulus:
      return {"inner", "outer", "edge_length", "edge_length_outer", "regular_rims"};
    case G::tube:
      return {"radius", "length", "edge_length"};
    case G::torus:
      return {"R", "r", "n_major", "n_minor"};
    case G::none:
      break;
  }
  return {};
}

}  // namespace

SectionSchema mesh_schema() {
  SectionSchema s{.path = "mesh",
                  .help =
                      "The membrane: a mesh file (STL, OBJ, PLY, OFF; path relative to the "
                      "case file) or a generated surface. Faces are counter-clockwise seen "
                      "from outside (outward normals on closed surfaces, +z on flat "
                      "patches)."};
  const double pos = 0.0;
  s.keys = {
      {.name = "file", .kinds = kind_string, .help = "Mesh file, relative to the case file"},
      {.name = "generator",
       .kinds = kind_string,
       .help = "Generated surface",
       .allowed = {"icosphere", "disk", "annulus", "tube", "torus"}},
      {.name = "radius",
       .kinds = kind_real,
       .unit = "nm",
       .help = "icosphere, disk, tube: radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "level",
       .kinds = kind_integer,
       .help = "icosphere: subdivisions of the icosahedron",
       .min = 0.0,
       .max = 8.0},
      {.name = "edge_length",
       .kinds = kind_real,
       .unit = "nm",
       .help = "disk, annulus, tube: target edge length (graded disk: at the centre; graded "
               "annulus: at the inner rim)",
       .min = pos,
       .min_exclusive = true},
      {.name = "edge_length_outer",
       .kinds = kind_real,
       .unit = "nm",
       .help = "disk, annulus (optional): edge length at the outer rim; the edge length then "
               "grows linearly in the radius from `edge_length` (geometrically ring by ring)",
       .min = pos,
       .min_exclusive = true},
      {.name = "regular_rims",
       .kinds = kind_boolean,
       .help = "disk, annulus (optional, default false): give the ring inside each rim the "
               "rim's point count and never flip a rim-strip edge, so every rim vertex has 3 "
               "faces and the Loop limit rim is smooth (rim length O(h^4) instead of a "
               "tangent kink at each rim vertex with another face count)"},
      {.name = "inner",
       .kinds = kind_real,
       .unit = "nm",
       .help = "annulus: inner radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "outer",
       .kinds = kind_real,
       .unit = "nm",
       .help = "annulus: outer radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "length",
       .kinds = kind_real,
       .unit = "nm",
       .help = "tube: length along z",
       .min = pos,
       .min_exclusive = true},
      {.name = "R",
       .kinds = kind_real,
       .unit = "nm",
       .help = "torus: major radius",
       .min = pos,
       .min_exclusive = true},
      {.name = "r",
       .kinds = kind_real,
       .unit = "nm",
       .help = "torus: minor radius (< R)",
       .min = pos,
       .min_exclusive = true},
      {.name = "n_major",
       .kinds = kind_integer,
       .help = "torus: segments around the major circle",
       .min = 3.0},
      {.name = "n_minor",
       .kinds = kind_integer,
       .help = "torus: segments around the tube",
       .min = 3.0},
      {.name = "scale",
       .kinds = kind_vector3,
       .default_value = "[1.0, 1.0, 1.0]",
       .help = "Scale x, y, z after generating/reading (e.g. an ellipsoid from an icosphere)",
       .min = pos,
       .min_exclusive = true},
      {.name = "fit",
       .kinds = kind_string,
       .default_value = "\"normal\"",
       .help = "`normal`: move control points along the normals until each vertex's limit "
               "point lies in its tangent plane (rims: through the vertices); "
               "`interpolate`: limit points exactly at the vertices (folds on irregular "
               "meshes); `control`: use the vertices as control points",
       .allowed = {"normal", "interpolate", "control"}},
      {.name = "refine",
       .kinds = kind_integer,
       .default_value = "0",
       .help = "Global Loop subdivisions of the control mesh before solving",
       .min = 0.0,
       .max = 6.0},
      // Distortion on purpose (tools/stress, docs/stability.md, "Stiff and extreme cases"): the same
      // operations and seeds as the generator specs of `memshell energy` / `mesh info`.
      {.name = "flips",
       .kinds = kind_real,
       .default_value = "0.0",
       .help = "Distort the mesh: try to flip this fraction of the interior edges at random "
               "(safe flips only: valence >= 4, new angles >= 20 deg, no fold), before "
               "`jitter` and `scale`",
       .min = 0.0,
       .max = 1.0},
      {.name = "jitter",
       .kinds = kind_real,
       .default_value = "0.0",
       .help = "Distort the mesh: move every interior vertex in its tangent plane by a random "
               "amount up to this fraction of its shortest edge (< 0.5: no triangle inverts; "
               "icosphere: kept on the sphere), after `flips`, before `scale`",
       .min = 0.0},
      {.name = "seed",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Random seed of `flips` (seed) and `jitter` (seed + 1)",
       .min = 0.0,
       .max = 2000000000.0},
  };
  s.notes =
      "Give exactly one of `file` and `generator`. Each generator takes exactly its own keys: "
      "icosphere {radius, level}; disk {radius, edge_length [, edge_length_outer, "
      "regular_rims]} (rim loop \"outer\"); annulus {inner, outer, edge_length [, "
      "edge_length_outer, regular_rims]} (loops \"inner\", "
      "\"outer\"); tube {radius, length, "
      "edge_length} (loops \"bottom\", \"top\"); torus {R, r, n_major, n_minor}. "
      "`flips`, `jitter` and `seed` distort any mesh, generated or read (the stress suite's "
      "distorted-mesh rows, docs/stability.md, 'Stiff and extreme cases').";
  return s;
}

MeshSpec parse_mesh(const Section& s, const std::string& file) {
  MeshSpec m;
  using G = MeshSpec::Generator;
  const bool has_file = s.has("file"), has_gen = s.has("generator");
  if (has_file && has_gen) s.fail("generator", "give either 'file' or 'generator', not both");
  if (!has_file && !has_gen)
    throw InputError(
        "no mesh: give 'file' (a mesh file, relative to the case file) or 'generator' "
        "(icosphere, disk, annulus, tube, torus)",
        file, "mesh", s.table_line());
  if (has_file) {
    for (const auto& p : generator_params) s.forbid(p, "applies only to a generated mesh");
    m.file = s.string("file");
    fs::path p(m.file);
    if (p.is_relative()) p = fs::path(file).parent_path() / p;
    m.resolved_file = p.lexically_normal().string();
    std::error_code ec;
    if (fs::is_directory(p, ec))
      s.fail("file", "'" + m.resolved_file + "' is a directory, not a mesh file");
    if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
      s.fail("file", "'" + m.resolved_file + "' is not a regular file");
    if (!fs::is_regular_file(p, ec))
      s.fail("file", "mesh file '" + m.file + "' not found (looked for '" + m.resolved_file + "')");
  } else {
    const std::string g = s.string("generator");
    m.generator = enum_of<G>(g, {{"icosphere", G::icosphere},
                                 {"disk", G::disk},
                                 {"annulus", G::annulus},
                                 {"tube", G::tube},
                                 {"torus", G::torus}});
    const auto own = params_of(m.generator);
    std::string own_list;
    for (const auto& p : own) own_list += (own_list.empty() ? "" : ", ") + p;
    for (const auto& p : generator_params)
      if (std::find(own.begin(), own.end(), p) == own.end())
        s.forbid(p, "does not apply to generator '" + g + "' (it takes " + own_list + ")");
    for (const auto& p : own)
      if (!optional_param(p)) s.require(p);
    auto real = [&](const char* k) { return s.has(k) ? s.real(k) : 0.0; };
    auto integer = [&](const char* k) { return s.has(k) ? s.integer(k) : 0; };
    m.radius = real("radius");
    m.level = integer("level");
    m.edge_length = real("edge_length");
    m.edge_length_outer = real("edge_length_outer");
    m.regular_rims = s.has("regular_rims") && s.boolean("regular_rims");
    m.inner = real("inner");
    m.outer = real("outer");
    m.length = real("length");
    m.R = real("R");
    m.r = real("r");
    m.n_major = integer("n_major");
    m.n_minor = integer("n_minor");
    if (m.generator == G::annulus && !(m.inner < m.outer))
      s.fail("inner", "annulus needs inner < outer radius");
    if (m.generator == G::torus && !(m.r < m.R)) s.fail("r", "torus needs r < R");
    const double size = m.generator == G::annulus ? m.outer - m.inner
                        : m.generator == G::tube  ? std::min(m.radius, m.length)
                                                  : m.radius;
    if (m.edge_length > 0.0 && m.edge_length > size)
      s.fail("edge_length", "edge_length is larger than the surface it should mesh");
    if (m.edge_length_outer > 0.0 && m.edge_length_outer > size)
      s.fail("edge_length_outer", "edge_length_outer is larger than the surface it should mesh");
    if (m.edge_length_outer > 0.0 &&
        std::abs(m.edge_length_outer - m.edge_length) > mesh::max_edge_length_grading * size)
      s.fail("edge_length_outer",
             "edge length grades too fast: |edge_length_outer - edge_length| must be at most " +
                 std::to_string(mesh::max_edge_length_grading) + " x the meshed width");
  }
  const Eigen::Vector3d scale = s.vector3("scale");
  if ((scale.array() <= 0.0).any()) s.fail("scale", "scale factors must be > 0");
  m.scale = scale;
  const std::string fit = s.string("fit");
  m.fit = fit == "control"       ? MeshSpec::Fit::control
          : fit == "interpolate" ? MeshSpec::Fit::interpolate
                                 : MeshSpec::Fit::normal;
  m.refine = s.integer("refine");
  m.flips = s.real("flips");
  m.jitter = s.real("jitter");
  // The bound keeps every vertex inside its star (mesh/jitter_vertices.cpp); the schema's
  // max is inclusive, so the open end is checked here.
  if (!(m.jitter < 0.5))
    s.fail("jitter", "jitter must be < 0.5 (a larger move can invert a triangle)");
  m.seed = s.integer("seed");
  return m;
}

std::string to_string(MeshSpec::Generator g) {
  switch (g) {
    case MeshSpec::Generator::none:
      return "none";
    case MeshSpec::Generator::icosphere:
      return "icosphere";
    case MeshSpec::Generator::disk:
      return "disk";
    case MeshSpec::Generator::annulus:
      return "annulus";
    case MeshSpec::Generator::tube:
      return "tube";
    case MeshSpec::Generator::torus:
      return "torus";
  }
  return "?";
}

}  // namespace memshell::model
