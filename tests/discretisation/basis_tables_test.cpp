// Shared basis tables (basis_tables.h):
//  - a ring table holds exactly loop_basis() at every point of ring_rule() for valences
//    3..12 (values and first and second derivatives), at the default and at a fixed depth;
//  - one table per kind: asking again returns the same table, another valence or depth
//    another one;
//  - on meshes with many extraordinary vertices (a random Delaunay sphere, a jittered disk
//    with ghost rims) every element points to the table of its own valence and depth, its
//    columns equal the per-face evaluation at its own parameters, and integrals through
//    the shared tables equal those through per-face evaluation.
#include "memshell/discretisation/basis_tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "memshell/discretisation/element_patch.h"
#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/generators.h"

namespace memshell::discretisation {
namespace {

TEST(BasisTables, RingTablesHoldTheDirectEvaluationAtEveryRingPoint) {
  const TriangleRule rule = triangle_rule(0);
  BasisTables tables;
  Eigen::MatrixXd direct;
  for (int n = 3; n <= 12; ++n) {
    const int default_depth = RingQuadrature{}.depth_for(n, rule.degree);
    for (int depth : {default_depth, 5}) {
      const BasisTable& t = tables.face(n, rule, depth);
      const TriangleRule r = ring_rule(rule, depth);
      ASSERT_EQ(t.parameters.rows(), r.size());
      ASSERT_EQ(t.values->rows(), n + 6);
      ASSERT_EQ(t.values->cols(), 6 * r.size());
      for (int q = 0; q < r.size(); ++q) {
        EXPECT_EQ(t.weights[q], r.weights[q]);
        ASSERT_EQ(Eigen::Vector2d(t.parameters.row(q).transpose()), r.points[q]);
        loop_basis(n, r.points[q].x(), r.points[q].y(), direct);
        // The same evaluation, so the same numbers to the last bit.
        EXPECT_EQ((t.values->middleCols(6 * q, 6) - direct).cwiseAbs().maxCoeff(), 0.0)
            << "valence " << n << ", depth " << depth << ", point " << q;
      }
    }
  }
}

TEST(BasisTables, OneTablePerKind) {
  const TriangleRule rule = triangle_rule(0);
  BasisTables tables;
  const auto* a = tables.face(7, rule, 10).values.get();
  EXPECT_EQ(tables.face(7, rule, 10).values.get(), a);
  EXPECT_NE(tables.face(7, rule, 9).values.get(), a);
  EXPECT_NE(tables.face(5, rule, 10).values.get(), a);
  EXPECT_NE(tables.face(7, triangle_rule(7), 10).values.get(), a);
  EXPECT_EQ(tables.size(), 4);
  const LineRule line = gauss_legendre(4);
  const auto* e0 = tables.edge(7, 0, line).values.get();
  EXPECT_EQ(tables.edge(7, 0, line).values.get(), e0);
  EXPECT_NE(tables.edge(7, 1, line).values.get(), e0);
  EXPECT_EQ(tables.size(), 6);
  // The parameters of edge k run from corner k to corner k + 1.
  const BasisTable& e2 = tables.edge(7, 2, line);
  for (int q = 0; q < line.size(); ++q)
    EXPECT_EQ(Eigen::Vector2d(e2.parameters.row(q).transpose()),
              Eigen::Vector2d(0.0, 1.0 - line.points[q]));
}

/// Integrals through per-face evaluation (evaluate_patch: a table of the face's own).
struct Direct {
  double area = 0.0, willmore = 0.0, gaussian = 0.0, length = 0.0;
};

Direct integrate_directly(const LoopSurface& s) {
  Direct d;
  std::map<int, const Patch*> patch_of_face;
  for (const Patch& p : s.patches()) patch_of_face[p.face.value] = &p;
  for (std::size_t f = 0; f < s.patches().size(); ++f) {
    const Patch& p = s.patches()[f];
    const ElementBasis& shared = s.elements()[f];
    const ElementBasis own = evaluate_patch(p, shared.parameters, shared.weights);
    EXPECT_EQ((own.values() - shared.values()).cwiseAbs().maxCoeff(), 0.0) << "face " << f;
    const Eigen::MatrixX3d pts = s.element_points(own);
    for (int q = 0; q < own.quadrature_count(); ++q) {
      const SurfacePoint<double> sp = surface_point(make_jet<double>(pts, own.at(q)));
      const double dA = sp.area_element * own.weights[q];
      d.area += dA;
      d.willmore += sp.H * sp.H * dA;
      d.gaussian += sp.K * dA;
    }
  }
  for (const ElementBasis& shared : s.boundary_edges()) {
    const ElementBasis own =
        evaluate_patch(*patch_of_face.at(shared.face.value), shared.parameters, shared.weights);
    EXPECT_EQ((own.values() - shared.values()).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::MatrixX3d X = s.element_points(own);
    for (int q = 0; q < own.quadrature_count(); ++q) {
      const auto B = own.at(q);
      const Eigen::Vector3d t = X.transpose() * (B.col(1) * shared.edge_direction(0) +
                                                 B.col(2) * shared.edge_direction(1));
      d.length += own.weights[static_cast<std::size_t>(q)] * t.norm();
    }
  }
  return d;
}

void expect_shared_per_kind(const LoopSurface& s) {
  std::map<int, const Eigen::MatrixXd*> by_valence;
  const int degree = s.rule().degree;
  for (std::size_t f = 0; f < s.patches().size(); ++f) {
    const int n = s.patches()[f].valence;
    const ElementBasis& e = s.elements()[f];
    const TriangleRule r = ring_rule(s.rule(), RingQuadrature{}.depth_for(n, degree));
    ASSERT_EQ(e.quadrature_count(), r.size()) << "face " << f << ", valence " << n;
    const auto it = by_valence.emplace(n, e.table.get()).first;
    EXPECT_EQ(it->second, e.table.get()) << "face " << f << " has a table of its own";
  }
  std::set<const Eigen::MatrixXd*> distinct;
  for (const auto& [n, t] : by_valence) distinct.insert(t);
  EXPECT_EQ(distinct.size(), by_valence.size());
  EXPECT_GE(by_valence.size(), 2u);  // several valences, or the mesh tests nothing
}

TEST(BasisTables, ElementsOfARandomSphereShareTheirValencesTables) {
  const LoopSurface s(mesh::generate_mesh("random_sphere:R=1,n=80,separation=0.5,seed=3"));
  expect_shared_per_kind(s);
  const SurfaceIntegrals shared = integrate_surface(s);
  const Direct direct = integrate_directly(s);
  EXPECT_NEAR(shared.area, direct.area, 1e-14 * direct.area);
  EXPECT_NEAR(shared.willmore, direct.willmore, 1e-14 * direct.willmore);
  EXPECT_NEAR(shared.gaussian, direct.gaussian, 1e-14 * direct.gaussian);
}

TEST(BasisTables, ElementsAndRimEdgesOfAJitteredDiskShareTheirTables) {
  const LoopSurface s(mesh::generate_mesh("disk:R=1,h=0.25,jitter=0.2,seed=2"));
  ASSERT_FALSE(s.boundary_edges().empty());
  expect_shared_per_kind(s);
  const Direct direct = integrate_directly(s);
  EXPECT_NEAR(surface_area(s), direct.area, 1e-14 * direct.area);
  EXPECT_NEAR(willmore_energy(s), direct.willmore, 1e-12 + 1e-14 * direct.willmore);
  EXPECT_NEAR(boundary_length(s), direct.length, 1e-14 * direct.length);
}

}  // namespace
}  // namespace memshell::discretisation
