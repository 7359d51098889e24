#include "memshell/scene/select_controls.h"

#include <algorithm>

#include "memshell/core/error.h"

namespace memshell::scene {

std::vector<discretisation::ControlId> select_controls(
    const mesh::TriangleMesh& input, const std::vector<std::vector<mesh::VertexId>>& loops,
    const discretisation::ControlMesh& control, const Eigen::MatrixX3d& X,
    const RegionSelector& s) {
  using K = RegionSelector::Kind;
  std::vector<discretisation::ControlId> out;
  const bool geometric =
      s.kind == K::sphere || s.kind == K::cylinder || s.kind == K::box || s.kind == K::half_space;
  if (!geometric) {
    for (auto v : select_vertices(input, loops, s)) out.emplace_back(v.value);
    return out;
  }
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    if (control.ghost[mesh::VertexId(static_cast<int>(i))]) continue;
    if (region_contains(s, X.row(i).transpose())) out.emplace_back(static_cast<int>(i));
  }
  if (out.empty())
    throw InputError(s.describe() + " selects no control point of the mesh", s.file, s.key,
                     s.line);
  return out;
}

}  // namespace memshell::scene
