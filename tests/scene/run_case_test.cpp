// Scene and run_case tests.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "memshell/core/error.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/measures.h"
#include "memshell/driver/run_case.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/kkt_solver.h"
#include "memshell/solver/newton.h"

#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

// An ellipsoid with area and volume constraints: every kind of term and constraint.
const char* kConstrainedEllipsoid =
    "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = [1.0, 1.0, 1.15]\n"
    "[material]\nkB = 20.0\n[material.stabilisation]\nmu = 0.01\n"
    "[constraints]\narea = \"global\"\nvolume = \"fixed\"\n";

TEST(SceneTerms, ElementHessiansMatchGradients) {
  const LoadedCase lc = load_case_from_string(kConstrainedEllipsoid, "debug.toml");
  const auto m = build_case_mesh(lc.model, Log());
  Scene scene(lc.model, m, {lc.model}, Log());
  auto s = scene.initial_state();
  std::mt19937 rng(1);
  std::normal_distribution<double> nd;
  for (Eigen::Index i = 0; i < s.x.rows(); ++i)
    for (int k = 0; k < 3; ++k) s.x(i, k) += 0.2 * nd(rng);
  const auto& A = scene.assembler();
  std::vector<const physics::Term*> terms;
  for (const auto& b : A.terms()) terms.push_back(b.term);
  for (const auto& k : A.constraints()) terms.push_back(k.quantity);
  for (const auto* t : terms) {
    double worst = 0.0, scale = 0.0;
    int worst_e = -1;
    for (std::size_t ei = 0; ei < A.surface_elements().size(); ++ei) {
      const auto& e = A.surface_elements()[ei];
      const int n = static_cast<int>(e.controls.size());
      Eigen::MatrixX3d x(n, 3), X(n, 3);
      for (int a = 0; a < n; ++a)
        x.row(a) = s.x.row(e.controls[a].value), X.row(a) = s.X.row(e.controls[a].value);
      Eigen::MatrixXd h(3 * n, 3 * n);
      Eigen::VectorXd g0(3 * n), gp(3 * n), gm(3 * n), d(3 * n);
      for (int i = 0; i < 3 * n; ++i) d[i] = nd(rng);
      physics::ElementState es{e, x, X, static_cast<int>(ei)};
      t->hessian(es, h);
      t->gradient(es, g0);
      const double eps = 1e-5;
      Eigen::MatrixX3d xp = x, xm = x;
      for (int a = 0; a < n; ++a)
        for (int k = 0; k < 3; ++k) xp(a, k) += eps * d[3 * a + k], xm(a, k) -= eps * d[3 * a + k];
      physics::ElementState ep{e, xp, X, static_cast<int>(ei)}, em{e, xm, X, static_cast<int>(ei)};
      t->gradient(ep, gp);
      t->gradient(em, gm);
      const double err = ((gp - gm) / (2 * eps) - h * d).norm();
      scale = std::max(scale, (h * d).norm());
      if (err > worst) worst = err, worst_e = static_cast<int>(ei);
      // gradient vs energy
      const double de = (t->energy(ep) - t->energy(em)) / (2 * eps);
      EXPECT_NEAR(de, g0.dot(d), 1e-5 * (1 + std::abs(de))) << t->name() << " element " << ei;
    }
    EXPECT_LT(worst, 1e-5 * scale) << t->name() << " element " << worst_e << " scale " << scale;
    std::cout << t->name() << " worst " << worst << " scale " << scale << "\n";
  }
}

TEST(SceneTerms, AssembledHessianMatchesGradient) {
  const LoadedCase lc = load_case_from_string(kConstrainedEllipsoid, "debug.toml");
  const auto m = build_case_mesh(lc.model, Log());
  Scene scene(lc.model, m, {lc.model}, Log());
  auto s = scene.initial_state();
  s.multipliers << 0.3, -0.2;
  const auto& A = scene.assembler();
  std::mt19937 rng(2);
  std::normal_distribution<double> nd;
  const int n = A.free_dof_count();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = nd(rng);
  auto v = A.make_values(), vp = A.make_values(), vm = A.make_values();
  A.assemble(s, {true, true}, v);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  const auto& P = A.pattern();
  for (int c = 0; c < P.size; ++c)
    for (int k = P.column_starts[c]; k < P.column_starts[c + 1]; ++k) {
      H(P.row_indices[k], c) = v.hessian[k];
      H(c, P.row_indices[k]) = v.hessian[k];
    }
  const double eps = 1e-5;
  auto sp = s, sm = s;
  A.add_to_free(d, eps, sp.x);
  A.add_to_free(d, -eps, sm.x);
  A.assemble(sp, {true, false}, vp);
  A.assemble(sm, {true, false}, vm);
  auto gl = [&](const assembly::SystemValues& w) {
    Eigen::VectorXd g = w.gradient + w.constraint_gradients * s.multipliers;
    return g;
  };
  const Eigen::VectorXd fd = (gl(vp) - gl(vm)) / (2 * eps);
  std::cout << "global FD error " << (fd - H * d).norm() << " of " << (H * d).norm() << "\n";
  EXPECT_LT((fd - H * d).norm(), 1e-6 * (H * d).norm());
}

// A closed ellipsoid (icosphere level 2 scaled 1 x 1 x 1.15) at fixed area: the bending energy
// is scale invariant, so the minimum is the sphere of that area, 4 pi kB whatever its radius.
const char* kEllipsoid =
    "[case]\nname = \"ellipsoid\"\ndescription = \"ellipsoid relaxing at fixed area\"\n"
    "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = [1.0, 1.0, 1.15]\n"
    "[material]\nkB = 20.0\n[material.stabilisation]\nmu = 0.01\n"
    "[constraints]\narea = \"global\"\n"
    "[[measure]]\ntype = \"max_H\"\n[[measure]]\ntype = \"min_H\"\n";

// A clamped disk (R = 60 nm, h = 15 nm, gamma = 0.01 pN/nm) pushed at its centre.
std::string disk_case(int steps) {
  return "[case]\nname = \"disk\"\ndescription = \"clamped disk under a point force\"\n"
         "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
         "[material]\nkB = 40.0\n[constraints]\ntension = 0.01\n"
         "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\ndirection = [0.0, 0.0, 1.0]\n"
         "ramp = [0.0, 1.0]\n"
         "[continuation]\nsteps = " +
         std::to_string(steps) +
         "\n"
         "[output]\nformats = []\n"
         "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n"
         "component = \"z\"\n"
         "[[measure]]\ntype = \"displacement\"\nname = \"rim\"\npoint = [60.0, 0.0, 0.0]\n"
         "component = \"magnitude\"\n"
         "[[measure]]\ntype = \"reaction_force\"\nname = \"rim_force\"\nloop = \"outer\"\n"
         "component = \"z\"\n"
         "[[measure]]\ntype = \"delta_h_median\"\n";
}

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("run_case_test", name); }
using test::measure;

TEST(RunCase, EllipsoidAtFixedAreaRelaxesToTheSphere) {
  const LoadedCase lc = load_case_from_string(kEllipsoid, "ellipsoid.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("ellipsoid");
  const RunResult r = run_case(lc, rs, Log());
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.summary.status, "converged");
  ASSERT_EQ(r.summary.steps.size(), 1u);
  const auto& f = r.summary.steps.back();
  const double sphere = 4.0 * std::numbers::pi * 20.0;  // 4 pi kB, kB = 2 kappa
  EXPECT_NEAR(f.energy.bending, sphere, 0.01 * sphere);
  EXPECT_GT(f.energy.bending, sphere * 0.999);  // a discrete sphere lies above (measured +0.02%)
  // The start is 2.5 % above (the ellipsoid, H spread about 30 %); the relaxed state is round:
  // H nearly uniform. What is left is the vertex H spread of this level-2 mesh at its twelve
  // valence-5 vertices: 8.7 % with the mesh gauge's evenly spread points (5.4 % where the
  // stabilisation keeps the icosphere's own spacing).
  EXPECT_LT(measure(f, "max_H") - measure(f, "min_H"), 0.10 * measure(f, "max_H"));
  // Free of tension at the sphere (Helfrich sphere with H0 = 0 and free volume).
  EXPECT_NEAR(measure(f, "tension_multiplier"), 0.0, 1e-6);
  EXPECT_EQ(f.negative_eigenvalues.value_or(-1), 0);
  for (const char* file : {"summary.json", "history.csv", "result.pvd", "steps/step_0000.vtp"})
    EXPECT_TRUE(std::filesystem::exists(rs.out_dir / file)) << file;
  const auto j = nlohmann::json::parse(std::ifstream(rs.out_dir / "summary.json"));
  // The default in-plane scheme on a closed surface is the mesh gauge: no stabilisation term.
  EXPECT_EQ(j["in_plane"], "gauge");
  EXPECT_EQ(j["active_terms"], nlohmann::json({"bending", "area_constraint"}));
}

TEST(RunCase, RigidBodyDofsCarryNoReaction) {
  // 3-2-1 fixed dofs on a closed surface: at equilibrium their reactions vanish (the energy
  // and constraints are invariant under rigid motions), so they do not bias the shape.
  // With the stabilisation, which these pins serve (the mesh gauge holds every point).
  const LoadedCase lc = load_case_from_string(std::string(kEllipsoid) + "[solver]\nupdate = \"full\"\n",
                                              "ellipsoid.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  ASSERT_EQ(scene.fixed_dofs().size(), 6u);
  auto s = scene.initial_state();
  solver::NewtonSolver newton(scene.assembler());
  const auto nr = newton.solve(s);
  ASSERT_TRUE(nr.converged()) << nr.message;
  const Eigen::VectorXd g = full_gradient(scene, s);
  double reaction = 0.0;
  for (const auto& f : scene.fixed_dofs())
    reaction = std::max(reaction, std::abs(g[assembly::dof_index(f.control, f.component)]));
  // Scale: the bending forces of the start (pN) before they balance.
  auto s0 = scene.initial_state();
  const std::vector<const physics::Term*> bending{scene.assembler().terms().front().term};
  const double scale = full_gradient(scene, s0, &bending).cwiseAbs().maxCoeff();
  EXPECT_LT(reaction, 1e-8 * scale) << "reaction " << reaction << " scale " << scale;
}

TEST(RunCase, UnfinishedStabilisationPassesAreNotedInTheSummary) {
  // Two passes do not relax the ellipsoid's in-plane stabilisation (8 do, the default):
  // the run is an equilibrium of the stabilised problem and converges, but the summary
  // must say that the bias was not fully removed (it said nothing before).
  const std::string fixed = [&] {  // passes belongs to [material.stabilisation]
    std::string t(kEllipsoid);
    const std::string key = "mu = 0.01\n";
    t.insert(t.find(key) + key.size(), "passes = 2\n");
    return t + "[solver]\nupdate = \"full\"\n";  // the passes are the stabilisation's
  }();
  const LoadedCase lc = load_case_from_string(fixed, "ellipsoid.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("ellipsoid_two_passes");
  const RunResult r = run_case(lc, rs, Log());
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.summary.status, "converged");
  EXPECT_NE(r.summary.reason.find("stabilisation"), std::string::npos) << r.summary.reason;
}

TEST(RunCase, WrittenH0FollowsTheRampedField) {
  // The H0 point data of each written step is the field of that step (it was evaluated
  // once, so a ramped coat showed its first value in every step).
  const std::string text =
      "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
      "[material]\nkB = 40.0\n[material.H0_field]\ntype = \"disk_tanh\"\nradius = 20.0\nwidth = 5.0\n"
      "value_inside = 0.001\nvalue_outside = 0.0\n[constraints]\ntension = 0.01\n"
      "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
      "[continuation]\nparameter = \"material.H0_field.value_inside\"\nvalues = [0.001, 0.003]\n"
      "[output]\nformats = []\nfields = [\"H0\"]\n";
  const LoadedCase lc = load_case_from_string(text, "coat.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("coat_h0");
  ASSERT_TRUE(run_case(lc, rs, Log()).converged);
  auto max_H0 = [&](const char* file) {
    std::ifstream in(rs.out_dir / "steps" / file);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string t = ss.str();
    const auto at = t.find("Name=\"H0\"");
    EXPECT_NE(at, std::string::npos);
    std::istringstream values(t.substr(t.find('>', at) + 1));
    double v = 0.0, m = -1.0;
    while (values >> v) m = std::max(m, v);
    return m;
  };
  EXPECT_NEAR(max_H0("step_0000.vtp"), 0.001, 1e-5);
  EXPECT_NEAR(max_H0("step_0001.vtp"), 0.003, 1e-5);  // the tanh at the centre: 0.99966
}

TEST(RunCase, ClampedDiskUnderPointForce) {
  const LoadedCase lc = load_case_from_string(disk_case(3), "disk.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("disk");
  const RunResult r = run_case(lc, rs, Log());
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.summary.steps.size(), 3u);
  double previous_tip = 0.0;
  for (const auto& st : r.summary.steps) {
    const double force = st.parameter * 1.0;  // ramp [0, 1] pN
    const double tip = measure(st, "tip");
    EXPECT_GT(tip, previous_tip) << "tip grows with the force";
    previous_tip = tip;
    // The clamped rim stays put on the limit surface: the penalty violation (measured 1.5e-3
    // nm, mostly the tension's in-plane pull gamma / k_pos) is below 1e-3 h = 0.015 nm and
    // far below the tip.
    EXPECT_LT(measure(st, "rim"), 1e-3 * 15.0) << "step " << st.step;
    EXPECT_LT(measure(st, "rim"), 1e-2 * tip) << "step " << st.step;
    // The support balances the applied force.
    EXPECT_NEAR(measure(st, "rim_force"), -force, 1e-6 * force);
    EXPECT_LE(st.newton_iterations, 40);
    // An axisymmetric load: H is (nearly) constant on every horizontal cut; what is left is
    // the unstructured mesh's own asymmetry.
    EXPECT_GE(measure(st, "delta_h_median"), 0.0);
    EXPECT_LT(measure(st, "delta_h_median"), 0.2) << "step " << st.step;
  }
  // Nearly linear response at these small deflections (tip / h < 0.2).
  const double t1 = measure(r.summary.steps[0], "tip"), t3 = measure(r.summary.steps[2], "tip");
  EXPECT_NEAR(t3 / t1, 3.0, 0.3);
}

TEST(RunCase, OnlyTheTermsTheCaseNeeds) {
  const LoadedCase lc = load_case_from_string(disk_case(1), "disk.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  EXPECT_EQ(scene.active_terms(),
            (std::vector<std::string>{"bending", "tension", "shear_stabilisation",
                                      "position_penalty", "slope_penalty", "surface_force"}));
  EXPECT_TRUE(scene.fixed_dofs().empty()) << "the clamped rim anchors the disk";
}

TEST(RunCase, ResumeWithoutCheckpointIsAnInputError) {
  const LoadedCase lc = load_case_from_string(disk_case(1), "disk.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("resume");
  rs.resume = rs.out_dir;
  EXPECT_THROW(run_case(lc, rs, Log()), InputError);
}

TEST(Scene, GhostControlPointsNoElementUsesAreNotUnknowns) {
  // A graded annulus has faces with two extraordinary vertices, so the control mesh is
  // refined once and the outer ring of the ghost layer then lies in no integrated patch
  // (control_mesh.h). Kept as unknowns those dofs gave zero rows: the Hessian was singular,
  // every Cholesky failed, and inertia control shifted every Newton step (16 iterations on
  // the 10-degree Piezo step, 11 without; the linear small-slope problem took 18).
  const char* annulus =
      "[mesh]\ngenerator = \"annulus\"\ninner = 11.0\nouter = 30.0\nedge_length = 2.0\n"
      "edge_length_outer = 4.0\n[material]\nkB = 30.0\n[constraints]\ntension = 1.0\n"
      "[[boundary]]\nloop = \"inner\"\ncondition = \"slope\"\nangle_deg = 2.0\n"
      "[[boundary]]\nloop = \"outer\"\ncondition = \"roller\"\n";
  const LoadedCase lc = load_case_from_string(annulus, "annulus.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  const auto& A = scene.assembler();
  ASSERT_GT(A.idle_dof_count(), 0) << "the mesh should need the global refinement";
  EXPECT_EQ(A.free_dof_count() + A.idle_dof_count() + static_cast<int>(scene.fixed_dofs().size()),
            A.dof_count());
  auto s = scene.initial_state();
  assembly::SystemValues v = A.make_values();
  A.assemble(s, {true, true}, v);
  const auto& P = A.pattern();
  for (int col = 0; col < A.free_dof_count(); ++col) {
    const int last = P.column_starts[col + 1] - 1;  // upper CSC: the diagonal closes a column
    ASSERT_EQ(P.row_indices[last], col);
    EXPECT_GT(v.hessian[last], 0.0) << "free dof " << A.free_dof(col) << " has no stiffness";
  }
  // Near the solution the Hessian is positive definite, so the last Newton steps are taken
  // unshifted and converge quadratically (with the zero rows every step was shifted). The
  // first steps may be shifted: the slope penalty is indefinite while the rim is far from
  // its target (docs/solver.md).
  solver::NewtonSolver newton(A);
  const auto nr = newton.solve(s);
  ASSERT_TRUE(nr.converged()) << nr.message;
  ASSERT_GE(nr.history.size(), 4u);
  for (std::size_t k = nr.history.size() - 3; k < nr.history.size(); ++k)
    EXPECT_EQ(nr.history[k].shift, 0.0) << "iteration " << k;
  const auto& h = nr.history;
  const std::size_t n = h.size();
  EXPECT_LT(h[n - 1].relative_residual, 1e-3 * h[n - 2].relative_residual);  // quadratic tail
}

}  // namespace
}  // namespace memshell::scene
