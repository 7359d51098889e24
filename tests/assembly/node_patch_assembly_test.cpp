// Node-patch work items in the Assembler (Domain::node_patch): a term whose value at a node
// depends on all elements around it (the weak local area constraint) assembles into the
// fixed pattern with the union's couplings, matches central finite differences of the
// assembled energy and gradient, and is bitwise identical for 1 and 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "memshell/assembly/assembler.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/node_patches.h"
#include "memshell/mesh/generators.h"
#include "memshell/physics/area.h"
#include "memshell/physics/weak_local_area.h"

namespace memshell::assembly {
namespace {

using discretisation::LoopSurface;

struct NodeSetup {
  LoopSurface surface;
  std::shared_ptr<discretisation::NodePatches> patches;
  std::unique_ptr<physics::WeakLocalAreaTerm> term;
  std::unique_ptr<physics::AreaTerm> area;
  std::unique_ptr<Assembler> assembler;
};

NodeSetup make(const mesh::TriangleMesh& m, std::vector<FixedDof> fixed = {}) {
  NodeSetup s{LoopSurface(m), nullptr, nullptr, nullptr, nullptr};
  s.patches = std::make_shared<discretisation::NodePatches>(discretisation::build_node_patches(
      s.surface.control_mesh(), s.surface.patches(), s.surface.elements(),
      discretisation::MultiplierMesh::control));
  Eigen::VectorXd lambda(s.patches->size());
  for (int a = 0; a < lambda.size(); ++a) lambda[a] = 0.2 * std::sin(1.0 + a);
  s.term = std::make_unique<physics::WeakLocalAreaTerm>(3.0, s.patches, lambda);
  s.area = std::make_unique<physics::AreaTerm>();
  // A surface term too, so that surface and node-patch items share the assembly.
  s.assembler = std::make_unique<Assembler>(
      static_cast<int>(s.surface.control_count()), s.surface.elements(),
      s.surface.boundary_edges(),
      std::vector<TermBinding>{{s.area.get(), std::nullopt}, {s.term.get(), std::nullopt}},
      std::move(fixed), std::vector<GlobalConstraint>{}, s.patches->assembly_items());
  return s;
}

State perturbed(const NodeSetup& s, unsigned seed) {
  State st = s.assembler->make_state(s.surface.control_points());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int f = 0; f < s.assembler->free_dof_count(); ++f) {
    const int d = s.assembler->free_dof(f);
    st.x(d / 3, d % 3) += u(rng);
  }
  return st;
}

void check_fd(const NodeSetup& s, const char* name, int stride = 1) {
  const Assembler& A = *s.assembler;
  State st = perturbed(s, 3);
  SystemValues v = A.make_values();
  A.assemble(st, {}, v);
  const Eigen::VectorXd g = v.gradient;
  const Eigen::VectorXd h = v.hessian;
  const double eps = 1e-5;
  double worst_g = 0, worst_h = 0, missing = 0;
  SystemValues w = A.make_values();
  const auto& P = A.pattern();
  for (int f = 0; f < A.free_dof_count(); f += stride) {
    const int d = A.free_dof(f);
    const double x0 = st.x(d / 3, d % 3);
    st.x(d / 3, d % 3) = x0 + eps;
    A.assemble(st, {}, w);
    const double Ep = w.energy.total;
    const Eigen::VectorXd gp = w.gradient;
    st.x(d / 3, d % 3) = x0 - eps;
    A.assemble(st, {}, w);
    const double Em = w.energy.total;
    const Eigen::VectorXd col = (gp - w.gradient) / (2 * eps);
    st.x(d / 3, d % 3) = x0;
    worst_g = std::max(worst_g, std::abs((Ep - Em) / (2 * eps) - g[f]) / g.lpNorm<Eigen::Infinity>());
    for (int r = 0; r < A.free_dof_count(); ++r) {
      const int pos = r <= f ? P.find(r, f) : P.find(f, r);
      if (pos < 0) {
        missing = std::max(missing, std::abs(col[r]));  // a coupling outside the pattern
        continue;
      }
      worst_h = std::max(worst_h, std::abs(col[r] - h[pos]) / h.lpNorm<Eigen::Infinity>());
    }
  }
  std::printf("%s: %d free dofs, %d nonzeros, %d colours; FD gradient %.1e, Hessian %.1e, "
              "largest FD entry outside the pattern %.1e\n",
              name, A.free_dof_count(), P.nonzeros(), A.colour_count(), worst_g, worst_h, missing);
  EXPECT_LT(worst_g, 1e-7) << name;
  EXPECT_LT(worst_h, 1e-6) << name;
  EXPECT_EQ(missing, 0.0) << name;
}

TEST(NodePatchAssembly, ClosedSurfaceMatchesFiniteDifferences) {
  check_fd(make(mesh::icosphere(10.0, 1)), "icosphere level 1");
}

TEST(NodePatchAssembly, OpenSurfaceWithFixedDofsMatchesFiniteDifferences) {
  std::vector<FixedDof> fixed{{discretisation::ControlId(0), 0, 0.0},
                              {discretisation::ControlId(0), 2, 0.0},
                              {discretisation::ControlId(3), 1, 0.5}};
  check_fd(make(mesh::disk(30.0, 15.0), fixed), "disk", 7);  // every 7th column (time)
}

TEST(NodePatchAssembly, PatternHoldsTheTwoRingCouplings) {
  // Node patches couple control points two rings apart (the union of a node's element
  // patches); elements alone couple only points that share a patch.
  NodeSetup s = make(mesh::icosphere(10.0, 2));
  Assembler elements_only(static_cast<int>(s.surface.control_count()), s.surface.elements(), {},
                          {{s.area.get(), std::nullopt}});
  std::printf("level 2 icosphere: pattern nonzeros %d with node patches, %d without\n",
              s.assembler->pattern().nonzeros(), elements_only.pattern().nonzeros());
  EXPECT_GT(s.assembler->pattern().nonzeros(), elements_only.pattern().nonzeros());
  EXPECT_EQ(s.assembler->node_patches().size(), s.patches->patches.size());
}

TEST(NodePatchAssembly, BitwiseIdenticalForOneAndTwoThreads) {
  NodeSetup s = make(mesh::icosphere(10.0, 3));  // 1280 elements + 642 nodes: the parallel path
  const State st = perturbed(s, 9);
  SystemValues a = s.assembler->make_values(), b = s.assembler->make_values();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  s.assembler->assemble(st, {}, a);
  omp_set_num_threads(2);
  s.assembler->assemble(st, {}, b);
  omp_set_num_threads(saved);
  EXPECT_EQ(a.energy.total, b.energy.total);
  EXPECT_TRUE((a.gradient.array() == b.gradient.array()).all());
  EXPECT_TRUE((a.hessian.array() == b.hessian.array()).all());
}

}  // namespace
}  // namespace memshell::assembly
