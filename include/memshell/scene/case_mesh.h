#pragma once
// The control mesh a case asks for: generated ([mesh] generator + its parameters) or
// imported ([mesh] file, resolved against the case file), then scaled by [mesh] scale.
// Refinement (mesh.refine) and the limit-surface fit (mesh.fit) belong to the
// discretisation and are not applied here.

#include "memshell/core/log.h"
#include "memshell/mesh/triangle_mesh.h"
#include "memshell/scene/case.h"

namespace memshell::scene {

/// @param[in] c                 validated case
/// @param[in] log               receives the importer's repair warnings
/// @param[in] max_memory_bytes  memory budget of the run (0: 80 % of the physical memory)
/// @throws MeshError / InputError from the importer (naming the file and element)
/// @throws InputError  the run's resource estimate (resource_estimate.h) exceeds the budget:
///                     checked from a generator's parameters before the mesh is built and
///                     from the mesh itself after; names the key that makes it too large
///                     (mesh.level, mesh.edge_length, mesh.refine, mesh.file, ...)
mesh::TriangleMesh build_case_mesh(const Case& c, const Log& log, double max_memory_bytes = 0);

}  // namespace memshell::scene
