// Basis data of the boundary edges of open surfaces (LoopSurface::boundary_edges): the
// stored derivatives agree with finite differences of the patch basis (loop_basis.h)
// evaluated at shifted parameters, along the edge (central differences) and across it
// into the face (one-sided, second order: points outside the face are not in its patch);
// and the length of the limit boundary curve: O(h^4) on regular rims (tube), slow on
// unstructured rims (disk, annulus) because of tangent kinks at irregular rim vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generators.h"

namespace memshell::discretisation {
namespace {

struct FdErrors {
  double along = 0, across = 0, second_along = 0;
  int points = 0;
  int extraordinary = 0;  ///< boundary elements whose patch has an extraordinary v0
};

/// Largest relative FD errors over all boundary quadrature points of s.
FdErrors boundary_fd_errors(const LoopSurface& s, double h) {
  std::map<int, std::size_t> patch_of_face;
  for (std::size_t i = 0; i < s.patches().size(); ++i) patch_of_face[s.patches()[i].face.value] = i;
  FdErrors e;
  Eigen::MatrixXd b, p, m, i1, i2;
  for (const ElementBasis& edge : s.boundary_edges()) {
    const Patch& patch = s.patches()[patch_of_face.at(edge.face.value)];
    EXPECT_EQ(edge.controls, patch.controls);
    e.extraordinary += patch.valence != 6;
    const Eigen::Vector2d d = edge.edge_direction;
    const Eigen::Vector2d inward(-d(1), d(0));  // the face lies to the left of d
    for (int q = 0; q < edge.quadrature_count(); ++q) {
      const Eigen::Vector2d x = edge.parameters.row(q).transpose();
      const auto stored = edge.at(q);
      loop_basis(patch.valence, x(0), x(1), b);
      EXPECT_LT((b - stored).cwiseAbs().maxCoeff(), 1e-14);
      const double scale = std::max(1.0, b.middleCols(1, 2).cwiseAbs().maxCoeff());
      const double scale2 = std::max(1.0, b.rightCols(3).cwiseAbs().maxCoeff());
      // Along the edge: central differences of N and of dN/dxi.
      loop_basis(patch.valence, x(0) + h * d(0), x(1) + h * d(1), p);
      loop_basis(patch.valence, x(0) - h * d(0), x(1) - h * d(1), m);
      const Eigen::VectorXd dN = b.col(1) * d(0) + b.col(2) * d(1);
      e.along =
          std::max(e.along, ((p.col(0) - m.col(0)) / (2 * h) - dN).cwiseAbs().maxCoeff() / scale);
      const Eigen::VectorXd fd1 =
          ((p.col(1) - m.col(1)) * d(0) + (p.col(2) - m.col(2)) * d(1)) / (2 * h);
      const Eigen::VectorXd d2N =
          b.col(3) * d(0) * d(0) + 2 * b.col(4) * d(0) * d(1) + b.col(5) * d(1) * d(1);
      e.second_along = std::max(e.second_along, (fd1 - d2N).cwiseAbs().maxCoeff() / scale2);
      // Across, into the face: (-3 N(0) + 4 N(h) - N(2h)) / (2h).
      loop_basis(patch.valence, x(0) + h * inward(0), x(1) + h * inward(1), i1);
      loop_basis(patch.valence, x(0) + 2 * h * inward(0), x(1) + 2 * h * inward(1), i2);
      const Eigen::VectorXd dNin = b.col(1) * inward(0) + b.col(2) * inward(1);
      const Eigen::VectorXd fd_in = (-3 * b.col(0) + 4 * i1.col(0) - i2.col(0)) / (2 * h);
      e.across = std::max(e.across, (fd_in - dNin).cwiseAbs().maxCoeff() / scale);
      ++e.points;
    }
  }
  return e;
}

void expect_fd_agreement(const mesh::TriangleMesh& m) {
  const LoopSurface s(m);
  ASSERT_FALSE(s.boundary_edges().empty());
  const FdErrors e = boundary_fd_errors(s, 1e-5);
  EXPECT_GT(e.points, 0);
  EXPECT_GT(e.extraordinary, 0) << "boundary patches should include extraordinary ones";
  EXPECT_LT(e.along, 1e-8);
  EXPECT_LT(e.second_along, 1e-6);
  EXPECT_LT(e.across, 1e-8);  // one-sided O(h^2) with h = 1e-5: ~1e-10 * |N'''|
}

TEST(BoundaryBasis, DiskDerivativesMatchFiniteDifferences) {
  expect_fd_agreement(mesh::disk(1.0, 0.2));
}

TEST(BoundaryBasis, AnnulusDerivativesMatchFiniteDifferences) {
  expect_fd_agreement(mesh::annulus(0.5, 1.0, 0.125));
}

TEST(BoundaryBasis, JitteredDiskDerivativesMatchFiniteDifferences) {
  mesh::TriangleMesh m = mesh::disk(1.0, 0.2);
  mesh::jitter_vertices(m, 0.2, 3);
  expect_fd_agreement(m);
}

struct RimStats {
  double length_error;     ///< relative
  double max_tangent_cos;  ///< max |cos(tangent, radial)|: 0 for a circle
};

/// Rim curves of a surface of revolution about z: length error against `exact` and the
/// largest radial component of the unit tangent at the Gauss points.
RimStats rim_stats(const mesh::TriangleMesh& m, double exact) {
  const LoopSurface s(m);
  double cosine = 0;
  for (const ElementBasis& edge : s.boundary_edges()) {
    const Eigen::MatrixX3d X = s.element_points(edge);
    for (int q = 0; q < edge.quadrature_count(); ++q) {
      const auto B = edge.at(q);
      const Eigen::Vector3d t =
          X.transpose() * (B.col(1) * edge.edge_direction(0) + B.col(2) * edge.edge_direction(1));
      const Eigen::Vector3d x = X.transpose() * B.col(0);
      const Eigen::Vector3d radial = Eigen::Vector3d(x.x(), x.y(), 0).normalized();
      cosine = std::max(cosine, std::abs(radial.dot(t.normalized())));
    }
  }
  return {(boundary_length(s) - exact) / exact, cosine};
}

TEST(BoundaryBasis, RegularRimLengthConvergesAtOrderFour) {
  // Tube rims: every boundary vertex has 3 real faces (control valence 6), so the rim is a
  // quartic box-spline curve. Measured errors -8.0e-5, -5.6e-6, -3.5e-7, -2.1e-8 (p 3.8..4.1).
  std::vector<double> err;
  for (const double h : {0.5, 0.25, 0.125, 0.0625}) {
    const RimStats r = rim_stats(mesh::tube(1.0, 1.0, h), 4 * M_PI);
    std::printf("tube h %.4f: rim length error %.3e, max |cos(t, radial)| %.2e\n", h,
                r.length_error, r.max_tangent_cos);
    err.push_back(std::abs(r.length_error));
    EXPECT_LT(r.max_tangent_cos, 1e-3);
  }
  for (std::size_t i = 1; i < err.size(); ++i) EXPECT_GT(std::log2(err[i - 1] / err[i]), 3.5);
}

TEST(BoundaryBasis, IrregularRimsConvergeSlowlyThroughTangentKinks) {
  // Unstructured disks and annuli: boundary vertices with k != 3 real faces have control
  // valence k + 3 != 6 and the reflection ghosts (g = a + b - c) do not make the rim smooth
  // there: the two rim edges leave the vertex at the characteristic-map angle 2 pi k/(k+3)
  // instead of pi, an O(1) tangent kink (measured max |cos(t, radial)| ~ 0.15 at every h),
  // so the rim sits O(h) off the circle and its length converges slowly. Measured (disk):
  // 4.1e-4, 4.9e-4, 3.8e-4, 1.7e-4; (annulus r 0.5..1): -1.7e-4, 2.7e-4, 2.5e-4, 1.2e-4.
  // Meshes whose rim vertices all have 3 faces avoid the kinks (disk/annulus with
  // regular_rims, next test); boundary subdivision rules (Biermann et al. 2000) would remove
  // them on any mesh. This test records the behaviour of the default generators.
  for (const bool annulus : {false, true}) {
    std::vector<double> err;
    for (const double h : {0.2, 0.1, 0.05, 0.025}) {
      const RimStats r = annulus ? rim_stats(mesh::annulus(0.5, 1.0, h / 1.6), 3 * M_PI)
                                 : rim_stats(mesh::disk(1.0, h), 2 * M_PI);
      std::printf("%s h %.4f: rim length error %.3e, max |cos(t, radial)| %.2e\n",
                  annulus ? "annulus" : "disk", h, r.length_error, r.max_tangent_cos);
      err.push_back(std::abs(r.length_error));
      EXPECT_LT(std::abs(r.length_error), 6e-4);
      EXPECT_GT(r.max_tangent_cos, 0.05);  // the kink: does not shrink with h
    }
    EXPECT_LT(err.back(), 0.6 * *std::max_element(err.begin(), err.end()));
  }
}

TEST(BoundaryBasis, RegularRimsAreSmoothAndConvergeAtFourthOrder) {
  // disk()/annulus() with regular_rims: every rim vertex has 3 faces (control valence 6),
  // the rim strip is regular, and the kink above is gone. Measured rim length errors:
  // disk -2.4e-6, -1.4e-7, -8.6e-9, -5.5e-10; annulus 0.4..1 -2.5e-5, -1.7e-6, -1.1e-7,
  // -6.3e-9 (O(h^4), like the tube's rims), against 2e-4..5e-4 without.
  for (const bool annulus : {false, true}) {
    std::vector<double> err;
    for (const double h : {0.2, 0.1, 0.05, 0.025}) {
      const mesh::TriangleMesh m = annulus ? mesh::annulus(0.4, 1.0, h, 0.0, true)
                                           : mesh::disk(1.0, h, 0.0, true);
      const mesh::Connectivity c(m);
      for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        if (c.is_boundary_vertex(m.vertex(v))) {
          ASSERT_EQ(c.one_ring(m.vertex(v)).size(), 4u) << v;
        }
      }
      const RimStats r = rim_stats(m, annulus ? 2 * M_PI * 1.4 : 2 * M_PI);
      std::printf("regular-rim %s h %.4f: rim length error %.3e, max |cos(t, radial)| %.2e\n",
                  annulus ? "annulus" : "disk", h, r.length_error, r.max_tangent_cos);
      err.push_back(std::abs(r.length_error));
      EXPECT_LT(r.max_tangent_cos, 0.02);
    }
    for (std::size_t l = 1; l < err.size(); ++l) EXPECT_GT(std::log2(err[l - 1] / err[l]), 3.5);
    EXPECT_LT(err.back(), 1e-8);
  }
}

}  // namespace
}  // namespace memshell::discretisation
