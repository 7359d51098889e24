// The weak local area constraint on node patches (weak_local_area.h, node_patches.h):
// properties of the P1 hats and central finite-difference checks of g_a, dg_a and of the
// term's gradient and Hessian on every node patch of real Loop surfaces: a closed icosphere
// (regular and valence-5 nodes), an open irregular disk (rim nodes, ghost control points),
// and the subgrid pair (hats of the input mesh on a once-subdivided control mesh).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/node_patches.h"
#include "memshell/mesh/generators.h"
#include "memshell/physics/area.h"
#include "memshell/physics/weak_local_area.h"

namespace memshell::physics {
namespace {

using discretisation::LoopSurface;
using discretisation::MultiplierMesh;
using discretisation::NodePatches;

struct Case {
  const char* name;
  LoopSurface surface;
  MultiplierMesh mesh;
};

LoopSurface surface_of(const mesh::TriangleMesh& m, int subdivisions = 0) {
  discretisation::LoopSurfaceOptions o;
  o.control.min_subdivision_steps = subdivisions;
  return LoopSurface(m, o);
}

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"icosphere level 1 (closed, valence 5 and 6)", surface_of(mesh::icosphere(10.0, 1)),
               MultiplierMesh::control});
  mesh::TriangleMesh d = mesh::disk(30.0, 10.0);
  mesh::jitter_vertices(d, 0.2, 7);
  c.push_back({"jittered disk (open, irregular)", surface_of(d), MultiplierMesh::control});
  c.push_back({"icosphere level 1 refined once, input hats (subgrid)",
               surface_of(mesh::icosphere(10.0, 1), 1), MultiplierMesh::input});
  c.push_back({"disk refined once, input hats (subgrid, open)", surface_of(mesh::disk(30.0, 12.0), 1),
               MultiplierMesh::input});
  return c;
}

NodePatches patches_of(const Case& c) {
  return discretisation::build_node_patches(c.surface.control_mesh(), c.surface.patches(),
                                            c.surface.elements(), c.mesh);
}

Eigen::MatrixX3d gather(const discretisation::NodePatch& p, const Eigen::MatrixX3d& all) {
  Eigen::MatrixX3d x(static_cast<Eigen::Index>(p.controls.size()), 3);
  for (std::size_t i = 0; i < p.controls.size(); ++i) x.row(i) = all.row(p.controls[i].value);
  return x;
}

double area(const LoopSurface& s, const Eigen::MatrixX3d& x) {
  double A = 0.0;
  const AreaTerm t;
  for (std::size_t e = 0; e < s.elements().size(); ++e) {
    const auto& b = s.elements()[e];
    Eigen::MatrixX3d xe(static_cast<Eigen::Index>(b.controls.size()), 3);
    for (std::size_t i = 0; i < b.controls.size(); ++i) xe.row(i) = x.row(b.controls[i].value);
    A += t.energy(ElementState{b, xe, xe, static_cast<int>(e)});
  }
  return A;
}

Eigen::MatrixX3d perturbed(const LoopSurface& s, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixX3d x = s.control_points();
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c) x(i, c) += amplitude * u(rng);
  return x;
}

TEST(WeakLocalArea, HatsArePartitionOfUnityAndMassesSumToTheArea) {
  for (const Case& c : cases()) {
    const NodePatches np = patches_of(c);
    const Eigen::MatrixX3d X = c.surface.control_points();
    const Eigen::MatrixX3d x = perturbed(c.surface, 0.3, 11);
    // Sum of the hats at every quadrature point of every element is 1.
    std::vector<Eigen::VectorXd> sum(c.surface.elements().size());
    for (std::size_t e = 0; e < sum.size(); ++e)
      sum[e] = Eigen::VectorXd::Zero(c.surface.elements()[e].quadrature_count());
    for (const auto& p : np.patches)
      for (std::size_t k = 0; k < p.elements.size(); ++k) {
        sum[static_cast<std::size_t>(p.elements[k])] += p.hats[k];
        EXPECT_GE(p.hats[k].minCoeff(), 0.0);
      }
    double worst = 0.0;
    for (const auto& s : sum) worst = std::max(worst, (s.array() - 1.0).abs().maxCoeff());
    EXPECT_LT(worst, 1e-14) << c.name;
    // sum_a m_a = A(X), sum_a g_a = A(x) - A(X).
    const WeakLocalAreaTerm term(1.0, std::make_shared<NodePatches>(np));
    double M = 0.0, G = 0.0;
    for (int a = 0; a < np.size(); ++a) {
      const Eigen::MatrixX3d xa = gather(np.patches[a], x), Xa = gather(np.patches[a], X);
      discretisation::ElementBasis items;
      items.controls = np.patches[a].controls;
      double g = 0.0, m = 0.0;
      term.constraint(ElementState{items, xa, Xa, a}, g, m, nullptr, nullptr);
      EXPECT_GT(m, 0.0);
      M += m;
      G += g;
    }
    const double A0 = area(c.surface, X), A1 = area(c.surface, x);
    std::printf("%s: %d nodes, largest union %d controls; sum m_a / A0 - 1 = %.1e, "
                "sum g_a / (A - A0) - 1 = %.1e\n",
                c.name, np.size(), np.max_controls(), M / A0 - 1.0, G / (A1 - A0) - 1.0);
    EXPECT_NEAR(M / A0, 1.0, 1e-13) << c.name;
    EXPECT_NEAR(G / (A1 - A0), 1.0, 1e-10) << c.name;
  }
}

TEST(WeakLocalArea, HatsOfTheInputMeshAreCoarse) {
  // Subgrid: one node per input vertex (12 + 30 on the level-1 icosphere), not per control
  // point (162 after one subdivision).
  const LoopSurface s = surface_of(mesh::icosphere(10.0, 1), 1);
  EXPECT_EQ(discretisation::build_node_patches(s.control_mesh(), s.patches(), s.elements(),
                                               MultiplierMesh::input).size(), 42);
  EXPECT_EQ(discretisation::build_node_patches(s.control_mesh(), s.patches(), s.elements(),
                                               MultiplierMesh::control).size(), 162);
  const LoopSurface twice = surface_of(mesh::icosphere(10.0, 0), 2);
  EXPECT_THROW(discretisation::build_node_patches(twice.control_mesh(), twice.patches(),
                                                  twice.elements(), MultiplierMesh::input),
               InputError);
}

// Central differences of g_a (against dg_a), of dg_a (against d2g_a), of E_a (against the
// term's gradient) and of the gradient (against the Hessian), on every node patch.
TEST(WeakLocalArea, DerivativesMatchFiniteDifferencesOnEveryNodePatch) {
  for (const Case& c : cases()) {
    const auto np = std::make_shared<NodePatches>(patches_of(c));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd lambda(np->size());
    for (int a = 0; a < np->size(); ++a) lambda[a] = 0.3 * u(rng);
    const WeakLocalAreaTerm term(2.5, np, lambda);
    const Eigen::MatrixX3d X = c.surface.control_points();
    const Eigen::MatrixX3d xall = perturbed(c.surface, 0.5, 13);
    double worst_dg = 0, worst_d2g = 0, worst_g = 0, worst_h = 0, asym = 0;
    for (int a = 0; a < np->size(); ++a) {
      const auto& p = np->patches[a];
      discretisation::ElementBasis items;
      items.controls = p.controls;
      Eigen::MatrixX3d x = gather(p, xall);
      const Eigen::MatrixX3d Xa = gather(p, X);
      const int nd = static_cast<int>(3 * x.rows());
      Eigen::VectorXd dg(nd), g(nd);
      Eigen::MatrixXd d2g(nd, nd), h(nd, nd);
      double ga = 0, ma = 0;
      {
        Eigen::Ref<Eigen::VectorXd> r1(dg);
        Eigen::Ref<Eigen::MatrixXd> r2(d2g);
        term.constraint(ElementState{items, x, Xa, a}, ga, ma, &r1, &r2);
      }
      term.gradient(ElementState{items, x, Xa, a}, g);
      term.hessian(ElementState{items, x, Xa, a}, h);
      asym = std::max(asym, (h - h.transpose()).cwiseAbs().maxCoeff() / h.cwiseAbs().maxCoeff());
      const double eps = 1e-5;
      Eigen::VectorXd dgp(nd), dgm(nd), gp(nd), gm(nd);
      Eigen::MatrixXd none(nd, nd);
      for (int i = 0; i < nd; ++i) {
        double& xi = x(i / 3, i % 3);
        const double x0 = xi;
        double gpv = 0, gmv = 0, m = 0;
        xi = x0 + eps;
        {
          Eigen::Ref<Eigen::VectorXd> r1(dgp);
          term.constraint(ElementState{items, x, Xa, a}, gpv, m, &r1, nullptr);
        }
        const double Ep = term.energy(ElementState{items, x, Xa, a});
        term.gradient(ElementState{items, x, Xa, a}, gp);
        xi = x0 - eps;
        {
          Eigen::Ref<Eigen::VectorXd> r1(dgm);
          term.constraint(ElementState{items, x, Xa, a}, gmv, m, &r1, nullptr);
        }
        const double Em = term.energy(ElementState{items, x, Xa, a});
        term.gradient(ElementState{items, x, Xa, a}, gm);
        xi = x0;
        worst_dg = std::max(worst_dg, std::abs((gpv - gmv) / (2 * eps) - dg[i]) /
                                          dg.lpNorm<Eigen::Infinity>());
        worst_g = std::max(worst_g, std::abs((Ep - Em) / (2 * eps) - g[i]) /
                                        g.lpNorm<Eigen::Infinity>());
        worst_d2g = std::max(worst_d2g, ((dgp - dgm) / (2 * eps) - d2g.col(i)).lpNorm<Eigen::Infinity>() /
                                            d2g.lpNorm<Eigen::Infinity>());
        worst_h = std::max(worst_h, ((gp - gm) / (2 * eps) - h.col(i)).lpNorm<Eigen::Infinity>() /
                                        h.lpNorm<Eigen::Infinity>());
      }
    }
    std::printf("%s: FD relative errors dg %.1e, d2g %.1e, gradient %.1e, Hessian %.1e, "
                "asymmetry %.1e\n", c.name, worst_dg, worst_d2g, worst_g, worst_h, asym);
    EXPECT_LT(worst_dg, 1e-7) << c.name;
    EXPECT_LT(worst_d2g, 1e-6) << c.name;
    EXPECT_LT(worst_g, 1e-7) << c.name;
    EXPECT_LT(worst_h, 1e-6) << c.name;
    EXPECT_LT(asym, 1e-14) << c.name;
  }
}

TEST(WeakLocalArea, UzawaUpdateAddsKaTimesTheMeanStrain) {
  // x = s X: J = s^2 everywhere, so g_a / m_a = s^2 - 1 at every node.
  const LoopSurface surf = surface_of(mesh::icosphere(10.0, 1));
  const auto np = std::make_shared<NodePatches>(discretisation::build_node_patches(
      surf.control_mesh(), surf.patches(), surf.elements(), MultiplierMesh::control));
  WeakLocalAreaTerm term(4.0, np, Eigen::VectorXd::Constant(np->size(), 0.5));
  const Eigen::MatrixX3d X = surf.control_points();
  const Eigen::MatrixX3d x = 1.1 * X;
  for (int a = 0; a < np->size(); ++a) {
    discretisation::ElementBasis items;
    items.controls = np->patches[a].controls;
    const double r = term.update_multiplier(
        ElementState{items, gather(np->patches[a], x), gather(np->patches[a], X), a});
    EXPECT_NEAR(r, 0.21, 1e-12);
    EXPECT_NEAR(term.multipliers()[a], 0.5 + 4.0 * 0.21, 1e-12);
  }
}

}  // namespace
}  // namespace memshell::physics
