#include "memshell/discretisation/node_patches.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "memshell/core/error.h"

namespace memshell::discretisation {

MultiplierMesh parse_multiplier_mesh(const std::string& name, const std::string& key) {
  if (name == "control") return MultiplierMesh::control;
  if (name == "input") return MultiplierMesh::input;
  throw InputError("unknown multiplier mesh '" + name + "' (expected \"control\" or \"input\")",
                   "", key);
}

const char* to_string(MultiplierMesh m) {
  return m == MultiplierMesh::control ? "control" : "input";
}

std::vector<ElementBasis> NodePatches::assembly_items() const {
  std::vector<ElementBasis> items(patches.size());
  for (std::size_t a = 0; a < patches.size(); ++a) {
    items[a].controls = patches[a].controls;
    if (!patches[a].elements.empty())
      items[a].face = elements[static_cast<std::size_t>(patches[a].elements.front())].face;
  }
  return items;
}

int NodePatches::max_controls() const {
  std::size_t n = 0;
  for (const NodePatch& p : patches) n = std::max(n, p.controls.size());
  return static_cast<int>(n);
}

NodePatches build_node_patches(const ControlMesh& control, const std::vector<Patch>& patches,
                               const std::vector<ElementBasis>& elements, MultiplierMesh mesh) {
  MEMSHELL_ASSERT(patches.size() == elements.size(),
                  patches.size() << " patches, " << elements.size() << " elements");
  const auto& faces = control.mesh.faces;
  const int nv = static_cast<int>(control.mesh.vertex_count());
  // Nodal weights: for each control-mesh vertex, the (node, value) pairs of the hats that
  // are non-zero there. The hats are P1 on the control faces, so these values and the
  // barycentric coordinates give N_a anywhere on an integrated face.
  std::vector<std::vector<std::pair<int, double>>> weights(static_cast<std::size_t>(nv));
  const bool coarse = mesh == MultiplierMesh::input && control.subdivision_steps > 0;
  if (mesh == MultiplierMesh::input && control.subdivision_steps > 1)
    throw InputError("the multiplier mesh \"input\" needs a control mesh subdivided at most once "
                     "(it is subdivided " + std::to_string(control.subdivision_steps) + " times)",
                     "", "constraints.local_area_multiplier_mesh");
  std::vector<char> corner(static_cast<std::size_t>(nv), 0);
  for (const Patch& p : patches)
    for (int j = 0; j < 3; ++j) corner[faces[p.face][j].index()] = 1;
  if (!coarse) {
    for (int v = 0; v < nv; ++v)
      if (corner[static_cast<std::size_t>(v)]) weights[static_cast<std::size_t>(v)].push_back({v, 1.0});
  } else {
    // After one subdivision an old vertex's neighbours are the edge points of its old edges
    // (old vertices are never adjacent), where its coarse hat is 1/2.
    const int n_in = static_cast<int>(control.input_vertex_count);
    std::vector<std::set<int>> neighbours(static_cast<std::size_t>(n_in));
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int j = 0; j < 3; ++j) {
        const int a = faces[mesh::FaceId(static_cast<int>(f))][j].value;
        const int b = faces[mesh::FaceId(static_cast<int>(f))][(j + 1) % 3].value;
        if (a < n_in) neighbours[static_cast<std::size_t>(a)].insert(b);
        if (b < n_in) neighbours[static_cast<std::size_t>(b)].insert(a);
      }
    for (int a = 0; a < n_in; ++a) {
      if (!corner[static_cast<std::size_t>(a)]) continue;
      weights[static_cast<std::size_t>(a)].push_back({a, 1.0});
      for (int e : neighbours[static_cast<std::size_t>(a)]) {
        MEMSHELL_ASSERT(e >= n_in, "old vertices " << a << " and " << e << " adjacent");
        weights[static_cast<std::size_t>(e)].push_back({a, 0.5});
      }
    }
  }

  // Members of each node, in element order (std::map: nodes ascending).
  std::map<int, std::vector<int>> members;
  for (std::size_t e = 0; e < patches.size(); ++e) {
    std::set<int> nodes;
    for (int j = 0; j < 3; ++j)
      for (const auto& [node, w] : weights[faces[patches[e].face][j].index()]) nodes.insert(node);
    for (int node : nodes) members[node].push_back(static_cast<int>(e));
  }

  NodePatches out;
  out.mesh = mesh;
  out.elements = elements;
  out.patches.reserve(members.size());
  for (const auto& [node, list] : members) {
    NodePatch np;
    np.node = ControlId(node);
    np.elements = list;
    std::set<ControlId> all;
    for (int e : list)
      for (ControlId c : elements[static_cast<std::size_t>(e)].controls) all.insert(c);
    np.controls.assign(all.begin(), all.end());
    for (int e : list) {
      const ElementBasis& b = elements[static_cast<std::size_t>(e)];
      std::vector<int> rows(b.controls.size());
      for (std::size_t i = 0; i < b.controls.size(); ++i)
        rows[i] = static_cast<int>(
            std::lower_bound(np.controls.begin(), np.controls.end(), b.controls[i]) -
            np.controls.begin());
      np.rows.push_back(std::move(rows));
      // Value of the node's hat at each corner of the rotated face, then barycentric.
      const Patch& p = patches[static_cast<std::size_t>(e)];
      const mesh::Face& F = faces[p.face];
      double c[3] = {0.0, 0.0, 0.0};
      for (int j = 0; j < 3; ++j)
        for (const auto& [n2, w] : weights[F[(p.rotation + j) % 3].index()])
          if (n2 == node) c[j] = w;
      Eigen::VectorXd hat(b.quadrature_count());
      for (int q = 0; q < b.quadrature_count(); ++q) {
        const double x1 = b.parameters(q, 0), x2 = b.parameters(q, 1);
        hat[q] = c[0] * (1.0 - x1 - x2) + c[1] * x1 + c[2] * x2;
      }
      np.hats.push_back(std::move(hat));
    }
    out.patches.push_back(std::move(np));
  }
  return out;
}

}  // namespace memshell::discretisation
