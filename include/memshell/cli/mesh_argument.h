#pragma once
// The MESH argument of the mesh commands and `energy`: a mesh file (stl, obj, ply, off) or,
// when no such file exists, a generator spec (memshell/mesh/generator_spec.h). A generated
// mesh is refused before it is built when its predicted size exceeds the memory budget.

#include <string>

#include "memshell/core/log.h"
#include "memshell/mesh/io/read_mesh.h"

namespace memshell::cli {

/// @param[in] argument          file path or generator spec, as given
/// @param[in] log               receives the importer's repair warnings
/// @param[in] clean             importer options (files only)
/// @param[in] max_memory_bytes  budget (0: 80 % of the physical memory)
/// @param[in] limit_surface     the command builds a Loop limit surface on the mesh (the
///                              run estimate applies), else only the mesh (estimate_mesh)
/// @throws InputError  a directory, neither a file nor a spec, a bad spec, a spec too large
/// @throws MeshError   from the importer
mesh::io::ImportResult load_mesh_argument(const std::string& argument, const Log& log,
                                          const mesh::io::CleanOptions& clean = {},
                                          double max_memory_bytes = 0,
                                          bool limit_surface = false);

}  // namespace memshell::cli
