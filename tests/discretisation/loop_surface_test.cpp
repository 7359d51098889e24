// LoopSurface services: the fits (exact interpolation: limit points at the vertices, also
// with ghosts on open meshes; the default normal interpolation), limit normals and curvatures at vertices, the display mesh.
#include "memshell/discretisation/loop_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generators.h"

namespace memshell::discretisation {
namespace {

Eigen::MatrixX3d positions(const mesh::TriangleMesh& m) {
  Eigen::MatrixX3d P(m.vertex_count(), 3);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) P.row(i) = m.positions.raw()[i].transpose();
  return P;
}

TEST(LoopSurface, InterpolatingFitPassesThroughTheVertices) {
  mesh::TriangleMesh tube = mesh::tube(1.0, 2.0, 0.3);
  mesh::TriangleMesh sphere = mesh::cube_sphere(2.0, 4);
  mesh::jitter_vertices(sphere, 0.2, 3, mesh::JitterMode::keep_radius);
  for (const mesh::TriangleMesh& m : {sphere, tube, mesh::annulus(0.5, 1.0, 0.2), mesh::icosphere(1.0, 0)}) {
    LoopSurfaceOptions exact;
    exact.fit = FitMode::interpolate;
    const LoopSurface s(m, exact);
    EXPECT_LT(s.fit_residual(), 1e-12) << m.source;
    EXPECT_LT((s.limit_positions() - positions(m)).cwiseAbs().maxCoeff(), 1e-12) << m.source;
    EXPECT_LT(s.fit_amplification(), 1.0) << m.source;
    LoopSurfaceOptions control;
    control.fit = FitMode::control;
    const LoopSurface c(m, control);
    EXPECT_GT(c.fit_residual(), 1e-4) << m.source;  // the control mesh is not interpolated
  }
}

TEST(LoopSurface, NormalFitPutsLimitPointsInTheTangentPlanesAndRimsThroughTheVertices) {
  mesh::TriangleMesh sphere = mesh::cube_sphere(2.0, 4);
  mesh::jitter_vertices(sphere, 0.2, 3, mesh::JitterMode::keep_radius);
  mesh::TriangleMesh disk = mesh::disk(1.0, 0.2);
  mesh::jitter_vertices(disk, 0.2, 5);
  mesh::TriangleMesh bowl = mesh::annulus(0.5, 1.0, 0.2);
  for (auto& x : bowl.positions.raw()) x.z() = 0.3 * x.squaredNorm();  // curved, with rims
  EXPECT_EQ(LoopSurfaceOptions{}.fit, FitMode::normal_interpolate);  // the default
  EXPECT_EQ(parse_fit_mode("normal"), FitMode::normal_interpolate);
  EXPECT_STREQ(to_string(FitMode::normal_interpolate), "normal");
  for (const mesh::TriangleMesh& m : {sphere, disk, bowl}) {
    const LoopSurface s(m);
    const Eigen::MatrixX3d P = positions(m), d = s.limit_positions() - P;
    LoopSurfaceOptions control;
    control.fit = FitMode::control;
    const Eigen::MatrixX3d n = LoopSurface(m, control).limit_normals();  // the net normals
    const mesh::Connectivity conn(m);
    double normal_part = 0.0, rim = 0.0, tangential = 0.0;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      if (conn.is_boundary_vertex(mesh::VertexId(static_cast<std::size_t>(i))))
        rim = std::max(rim, d.row(i).norm());
      else
        normal_part = std::max(normal_part, std::abs(d.row(i).dot(n.row(i)))),
        tangential = std::max(tangential, d.row(i).norm());
    }
    EXPECT_LT(normal_part, 1e-12) << m.source;
    EXPECT_LT(rim, 1e-12) << m.source;
    // The limit points keep the control net's tangential offset (non-zero on these
    // irregular meshes; the flat disk: Y = P inside).
    EXPECT_GT(tangential, 1e-4) << m.source;
    EXPECT_NEAR(s.fit_residual(), std::max(rim, tangential), 1e-14) << m.source;
  }
}

TEST(LoopSurface, VertexNormalsAndCurvaturesOnASphere) {
  const double R = 3.0;
  const LoopSurface s(mesh::icosphere(R, 4));
  const Eigen::MatrixX3d x = s.limit_positions(), n = s.limit_normals();
  Eigen::VectorXd H, K;
  s.vertex_curvatures(H, K);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    EXPECT_GT(n.row(i).dot(x.row(i).normalized()), 1.0 - 1e-4);
    // The 12 valence-5 vertices (0..11) are Loop's flat spots: curvature -> 0 there
    // (subsubdominant eigenvalue < subdominant^2), so only regular vertices are checked.
    if (i < 12) continue;
    EXPECT_NEAR(H[i] * R, 1.0, 0.15);  // neighbours of the flat spots: ~0.89
    EXPECT_NEAR(K[i] * R * R, 1.0, 0.3);
  }
}

TEST(LoopSurface, LimitMeshIsWeldedAndCarriesCurvature) {
  const LoopSurface s(mesh::icosphere(1.0, 3));
  const int k = 3;
  const LimitMesh lm = s.limit_mesh(k);
  const std::size_t F = s.elements().size();
  EXPECT_EQ(lm.mesh.face_count(), F * k * k);
  // Closed and welded: Euler characteristic 2.
  const long V = static_cast<long>(lm.mesh.vertex_count()), E = static_cast<long>(3 * F * k * k / 2);
  EXPECT_EQ(V - E + static_cast<long>(lm.mesh.face_count()), 2);
  for (Eigen::Index v = 0; v < lm.H.size(); ++v) {
    EXPECT_NEAR(lm.mesh.positions.raw()[v].norm(), 1.0, 2e-3);
    EXPECT_NEAR(lm.H[v], 1.0, 1.0);  // flat spots at the valence-5 vertices: H -> 0
    EXPECT_GT(lm.normals.row(v).dot(lm.mesh.positions.raw()[v].normalized().transpose()), 0.99);
  }
}

TEST(LoopSurface, OpenMeshBoundaryEdgesHaveTheSurfaceToTheLeft) {
  // A flat disk: the rim tangent a_alpha t^alpha, turned by the normal (n x t), points
  // into the surface, i.e. towards the centre; arc length sums to 2 pi R.
  const LoopSurface s(mesh::disk(1.0, 0.2));
  double length = 0.0;
  for (const ElementBasis& e : s.boundary_edges()) {
    const Eigen::MatrixX3d pts = s.element_points(e);
    for (int q = 0; q < e.quadrature_count(); ++q) {
      const auto B = e.at(q);
      const Eigen::Vector3d x = pts.transpose() * B.col(0);
      const Eigen::Vector3d t =
          pts.transpose() * (B.col(1) * e.edge_direction[0] + B.col(2) * e.edge_direction[1]);
      length += t.norm() * e.weights[q];
      EXPECT_LT(Eigen::Vector3d::UnitZ().cross(t).dot(x), 0.0);
      EXPECT_NEAR(x.norm(), 1.0, 1e-2);
    }
  }
  EXPECT_NEAR(length, 2 * std::acos(-1.0), 2e-2);
}

}  // namespace
}  // namespace memshell::discretisation
