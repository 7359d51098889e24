#pragma once
// What every section factory of a Scene reads (term_set.h): the case at its first step and
// at every step, the case mesh with its boundary loops, the Loop surface of the reference
// configuration and its quadrature points. Built once by the Scene, read-only afterwards.

#include <vector>

#include <Eigen/Core>

#include "memshell/core/log.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/triangle_mesh.h"
#include "memshell/scene/case.h"

namespace memshell::scene {

/// The quadrature points of the reference limit surface, flat over the surface elements.
struct ReferenceQuadrature {
  std::vector<Eigen::Vector3d> points;     ///< positions (nm)
  std::vector<int> counts;                 ///< points per surface element
  std::vector<double> area;                ///< w dA per point (nm^2)
  std::vector<mesh::FaceId> element_face;  ///< input face of every surface element
};

/// @param[in] surface  the Loop surface at its reference control points
ReferenceQuadrature reference_quadrature(const discretisation::LoopSurface& surface);

struct SceneContext {
  const Case& c;                 ///< the case at its first step
  const std::vector<Case>& all;  ///< the case at every step (a term exists if one needs it)
  const mesh::TriangleMesh& mesh;
  const std::vector<std::vector<mesh::VertexId>>& loops;
  const discretisation::LoopSurface& surface;
  const Eigen::MatrixX3d& X0;  ///< the reference control points
  const ReferenceQuadrature& qp;
  double h;  ///< mean edge length of the case mesh (nm)
  const Log& log;
};

/// The largest reservoir tension of any step, on the membrane or on a rim (pN/nm): the scale
/// of the indefinite in-plane stress that the stabilisation and the area modulus must exceed.
double max_tension(const std::vector<Case>& all);

/// The membrane's pressure and the pressure loads' values, summed (pN/nm^2).
double total_pressure(const Case& c);

}  // namespace memshell::scene
