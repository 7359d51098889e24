// The deliberate distortion shared by the generator specs and the case files (generators.h).
#include "memshell/mesh/generators.h"

namespace memshell::mesh {

void distort_mesh(TriangleMesh& mesh, double flips, double jitter, std::uint64_t seed,
                  JitterMode mode) {
  if (flips > 0) random_edge_flips(mesh, flips, seed);
  if (jitter > 0) jitter_vertices(mesh, jitter, seed + 1, mode);
}

}  // namespace memshell::mesh
