#include "memshell/scene/rigid_modes.h"

#include <cmath>
#include <sstream>

#include "memshell/core/error.h"

namespace memshell::scene {

std::vector<assembly::FixedDof> rigid_body_dofs(const mesh::TriangleMesh& mesh,
                                                const discretisation::ControlMesh& control,
                                                const Eigen::MatrixX3d& X0, const Log& log) {
  // 3-2-1 (scene.h): a, then b farthest from a, then c farthest from the line ab.
  const auto& ghost = control.ghost;
  const int n = static_cast<int>(mesh.vertex_count());
  std::vector<int> cand;
  for (int i = 0; i < n; ++i)
    if (!ghost[mesh::VertexId(i)]) cand.push_back(i);
  if (cand.size() < 3) throw MeshError("too few vertices to fix the rigid-body modes", mesh.source);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : cand) centroid += X0.row(i).transpose();
  centroid /= static_cast<double>(cand.size());
  auto pos = [&](int i) -> Eigen::Vector3d { return X0.row(i).transpose(); };
  int a = cand[0];
  for (int i : cand)
    if ((pos(i) - centroid).norm() > (pos(a) - centroid).norm()) a = i;
  int b = cand[0];
  for (int i : cand)
    if ((pos(i) - pos(a)).norm() > (pos(b) - pos(a)).norm()) b = i;
  const Eigen::Vector3d d = (pos(b) - pos(a)).normalized();
  int c = cand[0];
  double best = -1.0;
  for (int i : cand) {
    const double dist = (pos(i) - pos(a)).cross(d).norm();
    if (dist > best) best = dist, c = i;
  }
  // b: fix the two components other than the one most parallel to d.
  int free_b = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d[k]) > std::abs(d[free_b])) free_b = k;
  // c: the component most along the normal of the plane abc (rotation about ab).
  const Eigen::Vector3d nrm = d.cross(pos(c) - pos(a));
  int fix_c = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(nrm[k]) > std::abs(nrm[fix_c])) fix_c = k;
  std::vector<assembly::FixedDof> fixed;
  auto fix = [&](int v, int k) { fixed.push_back({discretisation::ControlId(v), k, X0(v, k)}); };
  for (int k = 0; k < 3; ++k) fix(a, k);
  for (int k = 0; k < 3; ++k)
    if (k != free_b) fix(b, k);
  fix(c, fix_c);
  std::ostringstream os;
  os << "rigid-body modes removed by fixing control points " << a << " (xyz), " << b
     << " (2 components), " << c << " (1 component)";
  log.info(os.str());
  return fixed;
}

std::vector<assembly::FixedDof> in_plane_rigid_dofs(const mesh::TriangleMesh& mesh,
                                                    const discretisation::ControlMesh& control,
                                                    const Eigen::MatrixX3d& X0, int axis,
                                                    const Log& log) {
  // The paper's "Dirichlet conditions to eliminate rigid body motions" (Fig. 1c): fix the
  // in-plane components of the control point nearest the centroid, a, and the component of
  // the point farthest from a, b, that lies most across ab.
  const auto& ghost = control.ghost;
  const int n = static_cast<int>(mesh.vertex_count());
  auto pos = [&](int i) -> Eigen::Vector3d {
    Eigen::Vector3d p = X0.row(i).transpose();
    p[axis] = 0.0;
    return p;
  };
  std::vector<int> cand;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i)
    if (!ghost[mesh::VertexId(i)]) cand.push_back(i), centroid += pos(i);
  if (cand.size() < 2)
    throw MeshError("too few vertices to fix the in-plane rigid-body modes", mesh.source);
  centroid /= static_cast<double>(cand.size());
  int a = cand[0], b = cand[0];
  for (int i : cand)
    if ((pos(i) - centroid).norm() < (pos(a) - centroid).norm()) a = i;
  for (int i : cand)
    if ((pos(i) - pos(a)).norm() > (pos(b) - pos(a)).norm()) b = i;
  const Eigen::Vector3d d = pos(b) - pos(a);
  int across = -1;
  for (int k = 0; k < 3; ++k)
    if (k != axis && (across < 0 || std::abs(d[k]) < std::abs(d[across]))) across = k;
  std::vector<assembly::FixedDof> fixed;
  auto fix = [&](int v, int k) { fixed.push_back({discretisation::ControlId(v), k, X0(v, k)}); };
  for (int k = 0; k < 3; ++k)
    if (k != axis) fix(a, k);
  fix(b, across);
  std::ostringstream os;
  os << "sliding rim: in-plane rigid-body modes removed by fixing control points " << a
     << " (2 in-plane components) and " << b << " ("
     << "xyz"[across] << ")";
  log.info(os.str());
  return fixed;
}

}  // namespace memshell::scene
