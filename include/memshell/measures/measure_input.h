#pragma once
// What a measure is evaluated on (measure_kind.h): the converged state as the scene sees it
// (MeasureInput: the limit surface at the state, the mesh and its loops, the reference limit
// points) and one [[measure]] entry with its selector resolved on that mesh (MeasureRequest).
// The scene fills both (scene/measures.h); measures read nothing else of it.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/measures/measure_kind.h"
#include "memshell/mesh/ids.h"
#include "memshell/mesh/triangle_mesh.h"

namespace memshell::measures {

/// The converged state of one step, shared by the step's measures.
class MeasureInput {
 public:
  /// @param[in] surface    the limit surface at the state (nm)
  /// @param[in] mesh       the input mesh (its vertices index the limit points)
  /// @param[in] loops      its boundary loops
  /// @param[in] reference_positions  limit points of the reference state (nm)
  /// @param[in] reference_normals    their unit normals
  /// @param[in] H0         spontaneous curvature at every surface quadrature point (1/nm,
  ///                       element by element; empty if the case has none)
  MeasureInput(const discretisation::LoopSurface& surface, const mesh::TriangleMesh& mesh,
               const std::vector<std::vector<mesh::VertexId>>& loops,
               const Eigen::MatrixX3d& reference_positions,
               const Eigen::MatrixX3d& reference_normals, const std::vector<double>& H0)
      : surface_(surface),
        mesh_(mesh),
        loops_(loops),
        reference_positions_(reference_positions),
        reference_normals_(reference_normals),
        H0_(H0),
        limit_(surface.limit_positions()) {}

  const discretisation::LoopSurface& surface() const { return surface_; }
  const mesh::TriangleMesh& mesh() const { return mesh_; }
  const std::vector<std::vector<mesh::VertexId>>& loops() const { return loops_; }
  /// Current limit points of the mesh vertices (nm).
  const Eigen::MatrixX3d& limit_positions() const { return limit_; }
  const Eigen::MatrixX3d& reference_positions() const { return reference_positions_; }
  const Eigen::MatrixX3d& reference_normals() const { return reference_normals_; }
  const std::vector<double>& H0() const { return H0_; }
  /// Mean curvature at the vertices' limit points (1/nm), computed once per step.
  const Eigen::VectorXd& vertex_mean_curvature() const {
    if (!H_) {
      Eigen::VectorXd H, K;
      surface_.vertex_curvatures(H, K);
      H_ = std::move(H);
    }
    return *H_;
  }

 private:
  const discretisation::LoopSurface& surface_;
  const mesh::TriangleMesh& mesh_;
  const std::vector<std::vector<mesh::VertexId>>& loops_;
  const Eigen::MatrixX3d& reference_positions_;
  const Eigen::MatrixX3d& reference_normals_;
  const std::vector<double>& H0_;
  Eigen::MatrixX3d limit_;
  mutable std::optional<Eigen::VectorXd> H_;
};

/// An axis a measure is taken around (Selection::axis).
struct MeasureAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< nm
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  /// Only surface points within this distance count (nm; the selector's cylinder radius).
  std::optional<double> radius;
};

/// One [[measure]] entry, its selector resolved on the mesh as its kind's Selection asks.
struct MeasureRequest {
  std::string name;  ///< the column name, for messages
  Component component = Component::z;
  std::map<std::string, double> values;  ///< every declared parameter (given or default)
  int vertex = -1;                       ///< Selection::point: the vertex
  int loop = -1;                         ///< Selection::loop: the loop's index
  MeasureAxis axis;                      ///< Selection::axis
  /// Selection::region: the force (pN) the supports exert on the membrane over the region.
  std::function<Eigen::Vector3d()> reaction;

  /// A declared parameter's value (Error if the kind does not declare it).
  double value(const std::string& key) const;
};

/// The component c of v; `normal` projects on `normal`.
double component_of(const Eigen::Vector3d& v, Component c, const Eigen::Vector3d& normal);

/// Displacement (nm) of vertex i's limit point from its reference, as the request's component.
double vertex_displacement(const MeasureInput& in, int i, Component c);

/// The points centred on their mean and their gyration tensor (1/n) Σ dᵢ dᵢᵀ, the shape
/// measures' common start.
struct Gyration {
  Eigen::MatrixX3d centred;
  Eigen::Matrix3d tensor;
};
Gyration gyration(const Eigen::MatrixX3d& points);

}  // namespace memshell::measures
