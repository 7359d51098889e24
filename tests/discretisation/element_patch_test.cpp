// Patches on real meshes: partition of unity at every quadrature point (faces and
// boundary edges), planar reproduction on a flat disk with ghosts, and C1 continuity:
// positions and normals at shared edge points agree from both adjacent patches, for every
// valence present.
#include "memshell/discretisation/element_patch.h"

#include <gtest/gtest.h>

#include <set>

#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generators.h"

namespace memshell::discretisation {
namespace {

using mesh::Connectivity;

std::vector<mesh::TriangleMesh> test_meshes() {
  std::vector<mesh::TriangleMesh> ms;
  ms.push_back(mesh::icosphere(1.0, 1));
  ms.push_back(mesh::cube_sphere(1.0, 3));
  mesh::TriangleMesh t = mesh::torus(1.414, 1.0, 16, 8);
  mesh::random_edge_flips(t, 0.3, 7);
  ms.push_back(t);
  ms.push_back(mesh::disk(1.0, 0.3));
  ms.push_back(mesh::annulus(0.5, 1.0, 0.2));
  ms.push_back(mesh::icosphere(1.0, 0));  // every face has three valence-5 vertices
  return ms;
}

TEST(ElementPatch, PartitionOfUnityAtEveryQuadraturePoint) {
  for (const mesh::TriangleMesh& m : test_meshes()) {
    const LoopSurface s(m);
    for (const auto* list : {&s.elements(), &s.boundary_edges()}) {
      for (const ElementBasis& e : *list) {
        for (int q = 0; q < e.quadrature_count(); ++q) {
          const Eigen::VectorXd sums = e.at(q).colwise().sum();
          // Derivatives grow towards an extraordinary vertex (the ring quadrature has
          // points down to 2^-48 from it), so their sums vanish relative to their size.
          const Eigen::VectorXd scale = e.at(q).cwiseAbs().colwise().sum();
          EXPECT_NEAR(sums[0], 1.0, 1e-13) << m.source;
          for (int c = 1; c < 6; ++c)
            EXPECT_NEAR(sums[c], 0.0, 1e-11 + 1e-14 * scale[c]) << m.source << " col " << c;
        }
      }
    }
  }
}

TEST(ElementPatch, FlatDiskStaysFlatUpToTheRim) {
  const mesh::TriangleMesh m = mesh::disk(1.0, 0.2);
  const LoopSurface s(m, {.fit = FitMode::control});
  double worst_z = 0.0, worst_n = 0.0, worst_h = 0.0;
  for (const auto* list : {&s.elements(), &s.boundary_edges()}) {
    for (const ElementBasis& e : *list) {
      const Eigen::MatrixX3d pts = s.element_points(e);
      for (int q = 0; q < e.quadrature_count(); ++q) {
        const SurfacePoint<double> sp = surface_point(make_jet<double>(pts, e.at(q)));
        worst_z = std::max(worst_z, std::abs(sp.x.z()));
        worst_n = std::max(worst_n, (sp.normal - Eigen::Vector3d::UnitZ()).norm());
        worst_h = std::max({worst_h, std::abs(sp.H), std::abs(sp.K)});
      }
    }
  }
  EXPECT_LT(worst_z, 1e-15);
  EXPECT_LT(worst_n, 1e-13);
  EXPECT_LT(worst_h, 1e-10);
  EXPECT_FALSE(s.boundary_edges().empty());
}

TEST(ElementPatch, NormalsAreContinuousAcrossEdgesForAllValences) {
  std::set<int> valences;
  for (const mesh::TriangleMesh& m0 : test_meshes()) {
    mesh::TriangleMesh m = m0;
    if (m.source.find("icosphere") != std::string::npos) {
      mesh::jitter_vertices(m, 0.3, 11, mesh::JitterMode::keep_radius);
    }
    const LoopSurface s(m);
    const ControlMesh& cm = s.control_mesh();
    const Connectivity& conn = s.connectivity();
    std::vector<int> element_of(cm.mesh.face_count(), -1);
    for (std::size_t e = 0; e < s.patches().size(); ++e) element_of[s.patches()[e].face.index()] = int(e);
    double worst_x = 0.0, worst_n = 0.0;
    Eigen::MatrixXd b;
    auto eval = [&](int e, const Eigen::Vector2d& xi) {
      const Patch& p = s.patches()[e];
      valences.insert(p.valence);
      loop_basis(p.valence, xi[0], xi[1], b);
      return surface_point(make_jet<double>(s.element_points(s.elements()[e]), b));
    };
    for (std::size_t e = 0; e < s.patches().size(); ++e) {
      const Patch& p = s.patches()[e];
      for (int k = 0; k < 3; ++k) {
        const mesh::HalfedgeId h = Connectivity::halfedge(p.face, (p.rotation + k) % 3);
        const mesh::HalfedgeId ht = conn.twin(h);
        if (!ht.valid()) continue;
        const int other = element_of[Connectivity::face(ht).index()];
        if (other < 0) continue;
        const Patch& po = s.patches()[other];
        const int ko = (Connectivity::local_index(ht) - po.rotation + 3) % 3;
        for (double t : {0.1, 0.37, 0.5, 0.8}) {
          const Eigen::Vector2d xa = (1 - t) * corner_parameter(k) + t * corner_parameter((k + 1) % 3);
          const Eigen::Vector2d xb =
              t * corner_parameter(ko) + (1 - t) * corner_parameter((ko + 1) % 3);
          const SurfacePoint<double> a = eval(int(e), xa), c = eval(other, xb);
          worst_x = std::max(worst_x, (a.x - c.x).norm());
          worst_n = std::max(worst_n, (a.normal - c.normal).norm());
        }
      }
    }
    EXPECT_LT(worst_x, 1e-13) << m.source;
    EXPECT_LT(worst_n, 1e-12) << m.source;
  }
  // The meshes above contain valences 3 .. 8 at least (cube sphere corners: 3).
  EXPECT_TRUE(valences.count(3) && valences.count(4) && valences.count(5) && valences.count(7));
}

}  // namespace
}  // namespace memshell::discretisation
