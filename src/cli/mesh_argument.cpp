#include "memshell/cli/mesh_argument.h"

#include <filesystem>

#include "memshell/core/error.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/io/read_polygon_soup.h"
#include "memshell/scene/resource_estimate.h"

namespace memshell::cli {

mesh::io::ImportResult load_mesh_argument(const std::string& argument, const Log& log,
                                          const mesh::io::CleanOptions& clean,
                                          double max_memory_bytes, bool limit_surface) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(argument, ec))
    throw InputError("is a directory, not a mesh file or generator spec", argument);
  mesh::io::ImportResult out;
  if (fs::exists(argument, ec) || !mesh::is_generator_spec(argument)) {
    if (!fs::exists(argument, ec) && !mesh::io::is_readable_mesh_extension(argument))
      throw InputError("no such mesh file or generator spec", argument);
    const auto bytes = fs::file_size(argument, ec);
    if (!ec)
      scene::require_within_budget(scene::estimate_import(static_cast<double>(bytes)),
                                   max_memory_bytes, argument, "");
    out = mesh::io::import_mesh(argument, log, clean);
    return out;
  }
  const mesh::GeneratorSpec spec = mesh::parse_generator_spec(argument);
  std::string key;
  const double faces = mesh::predicted_face_count(spec, &key);
  scene::MeshSize size;
  size.faces = faces;
  size.vertices = faces / 2;
  size.adjacent_extraordinary = false;
  scene::require_within_budget(
      limit_surface ? scene::estimate_run(size, 0) : scene::estimate_mesh(faces), max_memory_bytes,
      argument, key);
  out.mesh = mesh::generate_mesh(spec);
  return out;
}

}  // namespace memshell::cli
