#pragma once
// A Loop subdivision surface built from a triangle mesh: control mesh (with ghost layer and
// the optional global refinement, control_mesh.h), patches, basis data at the quadrature
// points of every integrated face and of every boundary edge, the control points, and
// the limit-surface services: limit positions / normals / H / K at the input vertices,
// a refined display mesh with H and K, and the fit of control points to given vertices.
//
// Fitting (FitMode):
//  - normal_interpolate ("normal", the default): interpolation along the normals. Every
//    interior input vertex's control value moves along its net normal n_i (the normal of
//    the control net P from the limit tangent masks), Y_i = P_i + t_i n_i, so that its
//    limit point lies in the vertex's tangent plane, n_i . (A Y - P)_i = 0 (A below);
//    boundary vertices are interpolated fully, so the limit rim passes through them.
//    The tangential position of the limit point is left where the control net puts it:
//    on irregular meshes the exact interpolation below forces an O(h) tangential shift of
//    every limit point, and the control net that achieves it folds (measured: int H^2 dA
//    error 26 -> 2.4e4 on a refined random Delaunay sphere; the normal fit gives 8.6e-2 ->
//    9.5e-3, O(h); docs/convergence.md). Where the mesh is symmetric about each vertex
//    (tube, Clifford torus) the two fits agree. fit_residual() is then the tangential
//    offset max_i |limit_i - P_i| (its normal part is zero to round-off).
//  - interpolate: find input-vertex values Y (n_in x 3) such that the limit
//    surface passes through the given positions P at the input vertices:
//        L * from_input * Y = P,
//    where L (n_in x n_control) holds the limit-position masks (loop_limit_mask) and
//    from_input the ghost reflections g = a + b - c and the global refinement, so the
//    ghosts follow the real control points linearly and the system is square. The matrix
//    is not symmetric (mask weights differ between a vertex and its neighbours), so it is
//    solved with Eigen's SparseLU, not CHOLMOD (Cholesky needs symmetric positive
//    definite). Control points X = from_input * Y. fit_residual() = max_i |limit_i - P_i|.
//  - control: Y = P, the input mesh is the control mesh (ghosts by reflection); the
//    limit surface shrinks towards the inside of convex regions; fit_residual() reports
//    the same distance.
//  - quasi_interpolate: one Richardson step from the control fit towards interpolation,
//        Y = P + (P - A P),   A = L * from_input,
//    so the residual is P - A Y = (I - A)^2 P: O(h^4) where (I - A) P = O(h^2) (smooth,
//    regular regions), and the control values move at most |I - A| times the control
//    fit's offset instead of |A^-1|. On irregular meshes it removes most of the wiggle
//    that the exact interpolation adds (int H^2 dA errors 2-4x smaller than interpolate,
//    bounded where interpolate diverges; docs/convergence.md, "Fit modes on irregular
//    meshes"), at an area error between those of interpolate and control. No solve.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "memshell/discretisation/control_mesh.h"
#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/element_patch.h"
#include "memshell/discretisation/quadrature.h"

namespace memshell::mesh {
class Connectivity;
}

namespace memshell::discretisation {

enum class FitMode { interpolate, control, quasi_interpolate, normal_interpolate };

/// "normal" (normal_interpolate) | "interpolate" | "control" | "quasi" (quasi_interpolate);
/// throws InputError (key "--fit")
/// otherwise.
FitMode parse_fit_mode(const std::string& name);
const char* to_string(FitMode mode);

struct LoopSurfaceOptions {
  FitMode fit = FitMode::normal_interpolate;
  int quadrature = 0;  ///< points of the triangle rule (quadrature.h); 0 = default
  int boundary_quadrature = default_line_rule_points;  ///< Gauss points per boundary edge
  RingQuadrature rings;  ///< faces at extraordinary vertices (quadrature.h)
  ControlMeshOptions control;
};

/// A refined triangulation of the limit surface (for display and export).
struct LimitMesh {
  mesh::TriangleMesh mesh;   ///< welded vertices on the limit surface (nm), ccw faces
  Eigen::MatrixX3d normals;  ///< unit normals per vertex (outward for closed surfaces)
  Eigen::VectorXd H;         ///< mean curvature per vertex (1/nm; sphere: +1/R)
  Eigen::VectorXd K;         ///< Gaussian curvature per vertex (1/nm^2)
  /// Input face of each display face.
  mesh::FaceData<mesh::FaceId> source_face;
};

class LoopSurface;
/// A warning when the fit looks ill-conditioned on this mesh (empty if not): the exact
/// interpolation moved control values by more than 0.3 mean edges (it folds: the jittered
/// and random meshes of docs/convergence.md gave int H^2 dA errors of 14 to 550 at 0.39 to
/// 0.9), or any fit by more than one mean edge.
std::string fit_quality_warning(const LoopSurface& surface);

class LoopSurface {
 public:
  /// @param[in] input  manifold oriented triangle mesh (nm); its vertices are fitted per
  ///                   options.fit. Throws MeshError for meshes Loop evaluation cannot take.
  explicit LoopSurface(const mesh::TriangleMesh& input, const LoopSurfaceOptions& options = {});
  ~LoopSurface();
  LoopSurface(LoopSurface&&) noexcept;
  LoopSurface& operator=(LoopSurface&&) noexcept;

  const ControlMesh& control_mesh() const { return *control_; }
  const mesh::Connectivity& connectivity() const { return *conn_; }
  const std::vector<Patch>& patches() const { return patches_; }
  /// One ElementBasis per integrated face (same order as patches()).
  const std::vector<ElementBasis>& elements() const { return elements_; }
  /// One ElementBasis per boundary edge of the real surface (empty if closed).
  const std::vector<ElementBasis>& boundary_edges() const { return boundary_; }
  const TriangleRule& rule() const { return rule_; }
  /// The basis tables the elements share (one per valence and ring depth, and per valence
  /// and local boundary edge).
  const BasisTables& basis_tables() const { return tables_; }
  bool closed() const { return control_->closed; }

  /// Control points (n_control x 3, nm), ghosts included.
  const Eigen::MatrixX3d& control_points() const { return X_; }
  void set_control_points(const Eigen::MatrixX3d& X);
  std::size_t control_count() const { return static_cast<std::size_t>(X_.rows()); }
  /// Gathers an element's control points (n x 3) in the order of its basis rows.
  Eigen::MatrixX3d element_points(const ElementBasis& e) const;

  FitMode fit_mode() const { return fit_; }
  /// max over input vertices of |limit position - given position| after the fit (nm).
  double fit_residual() const { return fit_residual_; }
  /// max_i |Y_i - P_i| / (mean input edge length): how far the fitted control values move
  /// from the input vertices. O(h) -> ~0.1 on smooth meshes; >> 1 flags an ill-conditioned
  /// interpolation (coarse, strongly irregular meshes): prefer --fit control there.
  double fit_amplification() const { return fit_amplification_; }

  /// Limit-position masks: limit positions at the input vertices = L * control points.
  const Eigen::SparseMatrix<double>& limit_operator() const { return L_; }
  /// Limit positions at the input vertices (n_in x 3, nm).
  Eigen::MatrixX3d limit_positions() const;
  /// Unit limit normals at the input vertices (n_in x 3), from the tangent masks.
  Eigen::MatrixX3d limit_normals() const;
  /// H and K at the input vertices: the average over the incident faces of the patch
  /// values at the corner; at an extraordinary vertex (where Loop curvature is not
  /// defined) at the point 1e-3 of the way to the face centroid.
  void vertex_curvatures(Eigen::VectorXd& H, Eigen::VectorXd& K) const;
  /// Each integrated face evaluated on a grid of (splits + 1)(splits + 2)/2 points.
  LimitMesh limit_mesh(int splits) const;

 private:
  void fit(const mesh::TriangleMesh& input);
  /// Y - P of the normal interpolation (FitMode::normal_interpolate), n_in x 3.
  Eigen::MatrixX3d normal_fit_correction(const mesh::TriangleMesh& input,
                                         const Eigen::MatrixX3d& P) const;

  std::unique_ptr<ControlMesh> control_;
  std::unique_ptr<mesh::Connectivity> conn_;
  std::vector<Patch> patches_;
  BasisTables tables_;
  std::vector<ElementBasis> elements_;
  std::vector<ElementBasis> boundary_;
  TriangleRule rule_;
  Eigen::MatrixX3d X_;
  FitMode fit_ = FitMode::interpolate;
  double fit_residual_ = 0.0;
  double fit_amplification_ = 0.0;
  Eigen::SparseMatrix<double> L_, T1_, T2_;
};

}  // namespace memshell::discretisation
