#include "memshell/scene/normal_subspace.h"

#include <cmath>
#include <string>

#include "memshell/core/error.h"
#include "memshell/scene/scene.h"

namespace memshell::scene {

Eigen::MatrixX3d control_mesh_normals(const discretisation::ControlMesh& control,
                                      const Eigen::MatrixX3d& x) {
  Eigen::MatrixX3d n = Eigen::MatrixX3d::Zero(x.rows(), 3);
  for (const auto& f : control.mesh.faces) {
    const Eigen::Vector3d a = x.row(f[0].value), b = x.row(f[1].value), c = x.row(f[2].value);
    // |(b - a) x (c - a)| = 2 x face area: the sum over the incident faces is area-weighted.
    const Eigen::RowVector3d w = (b - a).cross(c - a).transpose();
    for (const auto v : f) n.row(v.value) += w;
  }
  for (Eigen::Index i = 0; i < n.rows(); ++i) {
    const double len = n.row(i).norm();
    if (len > 0.0) n.row(i) /= len;
  }
  return n;
}


std::vector<int> set_normal_directions(const Eigen::MatrixX3d& x, const Eigen::MatrixX3d& normals,
                                       solver::ReducedBasis& basis) {
  // Directions; the held points (no free dof, or too little of the normal free) pin the
  // translation along their normal already.
  std::vector<Eigen::Vector3d> chosen;  // orthonormal: translations pinned so far
  auto add_constraint = [&](Eigen::Vector3d w) {
    for (const auto& q : chosen) w -= q.dot(w) * q;
    const double len = w.norm();
    if (len > 1e-12 && chosen.size() < 3) chosen.push_back(w / len);
  };
  std::vector<Eigen::Vector3d> candidate(basis.size(), Eigen::Vector3d::Zero());
  std::vector<char> active(basis.size(), 0);
  for (Eigen::Index c = 0; c < x.rows(); ++c) {
    const Eigen::Vector3d nc = normals.row(c).transpose();
    const int j = basis.column_of(static_cast<int>(c));
    if (j < 0) {
      if (nc.squaredNorm() > 0.0) add_constraint(nc);
      continue;
    }
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      if (basis.free_mask(j) & (1 << k)) d[k] = nc[k];
    const double len = d.norm();
    if (!(len >= 0.5)) {
      basis.hold(j);
      if (nc.squaredNorm() > 0.0) add_constraint(nc);
      continue;
    }
    d /= len;
    basis.set_direction(j, d);
    candidate[j] = d;
    active[j] = 1;
  }

  // Anchors for the remaining translations: pivoted Gram-Schmidt over the active columns'
  // directions (header comment).
  std::vector<int> anchors;
  while (chosen.size() < 3) {
    int best = -1;
    double best_len = kAnchorThreshold;
    for (int j = 0; j < basis.size(); ++j) {
      if (!active[j]) continue;
      Eigen::Vector3d w = candidate[j];
      for (const auto& q : chosen) w -= q.dot(w) * q;
      if (w.norm() > best_len) best_len = w.norm(), best = j;
    }
    if (best < 0) break;
    active[best] = 0;
    basis.hold(best);
    anchors.push_back(best);
    add_constraint(candidate[best]);
  }
  return anchors;
}

solver::SubspaceUpdate make_normal_update(Scene& scene, NormalSource source, int max_passes,
                                          const std::string& file, int line, const Log& log) {
  if (!scene.surface().closed())
    throw InputError(
        "solver.update = \"normal\" needs a closed surface (on an open one the rim conditions "
        "and the ghost control points need tangential motion); use \"full\"",
        file, "solver.update", line);
  if (scene.has_local_area())
    throw InputError(
        "solver.update = \"normal\" cannot hold local area incompressibility "
        "(constraints.area = \"local\": J = 1 needs the in-plane flow); use \"full\"",
        file, "solver.update", line);
  solver::SubspaceUpdate u;
  u.basis = std::make_shared<solver::ReducedBasis>(scene.assembler());
  u.max_passes = max_passes;
  const std::size_t n_input = scene.surface().control_mesh().input_vertex_count;
  u.refresh = [&scene, source, n_input, log](const assembly::State& s, solver::ReducedBasis& b) {
    Eigen::MatrixX3d n = control_mesh_normals(scene.surface().control_mesh(), s.x);
    if (source == NormalSource::limit) {
      // Limit normals at the input vertices (control points 0..n_input-1 sit there); the
      // edge points of a global refinement keep the control-mesh normal.
      const Eigen::MatrixX3d limit = scene.surface_at(s.x).limit_normals();
      n.topRows(static_cast<Eigen::Index>(n_input)) = limit;
    }
    const std::vector<int> anchors = set_normal_directions(s.x, n, b);
    log.debug("normal pass: " + std::to_string(b.size() - b.held_count()) + " of " +
              std::to_string(b.size()) + " control points move along their normals, " +
              std::to_string(anchors.size()) + " anchors for the rigid-body modes");
  };
  return u;
}

}  // namespace memshell::scene
