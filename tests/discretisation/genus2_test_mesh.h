#pragma once
// A closed genus-2 control mesh for tests: the boundary of a 5 x 3 x 1 slab of unit
// voxels with the voxels (1, 1) and (3, 1) removed (two holes), every unit square split
// into k x k quads and each quad into two triangles. Outward orientation; the valences
// at the slab's edges and corners range over 3 .. 9, so Loop evaluation meets many
// extraordinary vertices (and refines the control mesh once where a face has two).

#include <array>
#include <map>
#include <tuple>
#include <vector>
#include <algorithm>

#include <Eigen/Core>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::discretisation::loop_test {

/// @param[in] k          quads per voxel edge
/// @param[in] smoothing  umbrella-smoothing passes (weight 1/2) that round the slab's
///                       edges, so the limit surface has no crease-like curvature peaks
inline mesh::TriangleMesh genus2_slab(int k, int smoothing = 0) {
  auto solid = [](int x, int y, int z) {
    if (x < 0 || x >= 5 || y < 0 || y >= 3 || z != 0) return false;
    return !(y == 1 && (x == 1 || x == 3));
  };
  mesh::TriangleMesh m;
  m.source = "genus-2 slab";
  std::map<std::array<int, 3>, mesh::VertexId> ids;
  auto vertex = [&](const std::array<int, 3>& p) {  // p in units of 1/k
    auto it = ids.find(p);
    if (it != ids.end()) return it->second;
    const mesh::VertexId v(static_cast<std::int32_t>(m.positions.size()));
    m.positions.raw().push_back(Eigen::Vector3d(p[0], p[1], p[2]) / k);
    ids.emplace(p, v);
    return v;
  };
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 3; ++y) {
      if (!solid(x, y, 0)) continue;
      for (int axis = 0; axis < 3; ++axis)
        for (int side : {-1, 1}) {
          std::array<int, 3> c{x, y, 0};
          std::array<int, 3> nb = c;
          nb[axis] += side;
          if (solid(nb[0], nb[1], nb[2])) continue;
          // The square on this side: origin o, in-plane axes a, b with a x b = side * e_axis.
          const int a = (axis + 1) % 3, b = (axis + 2) % 3;
          std::array<int, 3> o{x * k, y * k, 0};
          if (side > 0) o[axis] += k;
          for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) {
              auto corner = [&](int di, int dj) {
                std::array<int, 3> p = o;
                p[a] += i + di;
                p[b] += j + dj;
                return vertex(p);
              };
              const mesh::VertexId p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1),
                                   p01 = corner(0, 1);
              if (side > 0) {
                m.faces.raw().push_back({p00, p10, p11});
                m.faces.raw().push_back({p00, p11, p01});
              } else {
                m.faces.raw().push_back({p00, p11, p10});
                m.faces.raw().push_back({p00, p01, p11});
              }
            }
        }
    }
  std::vector<Eigen::Vector3d> sum(m.positions.size());
  std::vector<int> count(m.positions.size());
  for (int pass = 0; pass < smoothing; ++pass) {
    std::fill(sum.begin(), sum.end(), Eigen::Vector3d::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (const auto& f : m.faces.raw())
      for (int e = 0; e < 3; ++e) {
        // Each interior edge is seen twice (once per face), so the sums weight all
        // neighbours equally.
        sum[f[e].index()] += m.positions[f[(e + 1) % 3]];
        ++count[f[e].index()];
      }
    for (std::size_t v = 0; v < sum.size(); ++v)
      m.positions.raw()[v] = 0.5 * m.positions.raw()[v] + 0.5 * sum[v] / count[v];
  }
  return m;
}

}  // namespace memshell::discretisation::loop_test
