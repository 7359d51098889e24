// `memshell mesh convert MESH -o OUT`: import (weld, validate, orient) a mesh file, or
// generate a spec (memshell/mesh/generator_spec.h), and write in the format given by OUT's
// extension (obj, ply, stl).

#include <iostream>

#include "memshell/cli/commands.h"
#include "memshell/cli/mesh_argument.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/io/write_mesh.h"

namespace memshell::cli {

int mesh_convert(const MeshConvertOptions& o) {
  // Check the output format before the (possibly long) import.
  if (!mesh::io::is_writable_mesh_extension(o.output))
    throw InputError("unknown output mesh format (expected .obj, .ply or .stl)", o.output, "-o");
  const Log log = stderr_log();
  const mesh::TriangleMesh m = load_mesh_argument(o.mesh, log, {}, o.max_memory_bytes).mesh;
  mesh::io::write_mesh(o.output, m);
  std::cout << "wrote " << o.output << ": " << m.vertex_count() << " vertices, " << m.face_count()
            << " faces\n";
  return 0;
}

}  // namespace memshell::cli
