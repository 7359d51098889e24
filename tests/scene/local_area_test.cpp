// Local area incompressibility J = 1 (constraints.area = "local"): the augmented Lagrangian
// LocalAreaTerm with Uzawa updates of its per-point multiplier field, wired into
// `memshell run` (scene.h, run_case.cpp; docs/solver.md "Local area incompressibility").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include "memshell/core/error.h"
#include "memshell/physics/quadrature_field.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/checkpoint.h"
#include "memshell/scene/run_case.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/newton.h"

#include "scene/run_test_helpers.h"

namespace memshell::scene {
namespace {

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("local_area_test", name); }
using test::measure;

RunResult run(const std::string& text, const std::string& name) {
  const LoadedCase lc = load_case_from_string(text, name + ".toml");
  RunSettings rs;
  rs.out_dir = fresh_dir(name);
  rs.threads = 1;
  return run_case(lc, rs, Log());
}

// Ellipsoid (icosphere level 2, 1 x 1 x 1.15) at fixed local area and fixed volume.
const char* kEllipsoid =
    "[case]\nname = \"ellipsoid_local\"\n"
    "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = [1.0, 1.0, 1.15]\n"
    "[material]\nkB = 20.0\n[material.stabilisation]\nmu = 0.01\n"
    "[constraints]\narea = \"local\"\nvolume = \"fixed\"\n"
    "[output]\nformats = []\n";

TEST(LocalArea, SceneBuildsTheTermAndKeepsTheReference) {
  const LoadedCase lc = load_case_from_string(kEllipsoid, "ellipsoid.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  EXPECT_TRUE(scene.has_local_area());
  EXPECT_FALSE(scene.rereferences_state()) << "J is measured against the initial surface";
  EXPECT_EQ(scene.active_terms(),
            (std::vector<std::string>{"bending", "shear_stabilisation", "local_area",
                                      "volume_constraint"}));
  // Default K_a = 1e4 kB / h^2.
  const double h = scene.edge_length();
  EXPECT_NEAR(scene.local_area_modulus(), 1e4 * 20.0 / (h * h), 1e-8);
  const auto s = scene.initial_state();
  EXPECT_LT(scene.local_area_error(s), 1e-12);
  EXPECT_EQ(scene.mean_local_multiplier(), 0.0);
}

TEST(LocalArea, EllipsoidRelaxesAtFixedLocalAreaAndVolume) {
  const RunResult r = run(kEllipsoid, "ellipsoid");
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.summary.steps.size(), 1u);
  const auto& f = r.summary.steps.back();
  const double err = measure(f, "local_area_error");
  std::cout << "ellipsoid: max|J-1| " << err << " after " << measure(f, "local_area_updates")
            << " updates, tension " << measure(f, "local_area_tension") << " pN/nm, E_bending "
            << f.energy.bending << ", area " << f.area << ", newton " << f.newton_iterations
            << "\n";
  EXPECT_LE(err, 1e-6);
  EXPECT_EQ(r.summary.reason.find("Uzawa"), std::string::npos) << r.summary.reason;
  // Total area = integral of J dA over the reference: unchanged to the tolerance.
  const LoadedCase lc = load_case_from_string(kEllipsoid, "ellipsoid.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  EXPECT_NEAR(f.area / scene.initial_area(), 1.0, 1e-6);
  EXPECT_NEAR(*f.volume / scene.initial_volume(), 1.0, 1e-8);
}

// Sphere (icosphere level 2, R = 10 nm) with spontaneous curvature at fixed local area.
const char* kSphereH0 =
    "[case]\nname = \"sphere_h0\"\n"
    "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\n"
    "[material]\nkB = 20.0\nH0 = 0.05\n[material.stabilisation]\nmu = 0.01\n"
    "[constraints]\narea = \"local\"\n[output]\nformats = []\n";

TEST(LocalArea, SphereWithSpontaneousCurvatureHasTheLaplaceMeanTension) {
  // Helfrich sphere of radius R at fixed area, free volume: E = 4 pi kB (1 - H0 R)^2 +
  // lambda (A - A0) is stationary in R for lambda = kB H0 (1 - H0 R) / R (the Laplace law
  // with p = 0); kB = 20, H0 = 0.05, R = 10: lambda = 0.05 pN/nm.
  const std::string text = kSphereH0;
  const RunResult r = run(text, "sphere_h0");
  ASSERT_TRUE(r.converged);
  const auto& f = r.summary.steps.back();
  std::cout << "sphere H0: max|J-1| " << measure(f, "local_area_error") << " after "
            << measure(f, "local_area_updates") << " updates, newton " << f.newton_iterations
            << "\n";
  EXPECT_LE(measure(f, "local_area_error"), 1e-6);
  EXPECT_LE(measure(f, "local_area_updates"), 10.0);  // measured 7 (factor ~0.44 per update)
  const LoadedCase lc = load_case_from_string(text, "sphere.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  const double R = std::sqrt(scene.initial_area() / (4.0 * std::numbers::pi));
  const double laplace = 20.0 * 0.05 * (1.0 - 0.05 * R) / R;
  const double mean = measure(f, "local_area_tension");
  const double spread = measure(f, "local_area_tension_spread");
  std::cout << "sphere H0: R " << R << ", Laplace " << laplace << ", mean " << mean
            << ", spread " << spread << "\n";
  // The area-weighted mean multiplier is the Laplace tension (measured 0.050054 against
  // 0.050016, +0.08 %).
  EXPECT_NEAR(mean, laplace, 0.01 * laplace);
  // The per-point field is NOT uniform: measured spread max - min = 13.2 pN/nm against the
  // mean 0.05 (K_a = 1e4 kB / h^2). J = 1 at every quadrature point is more constraints than
  // there are dofs, so lambda has components that exert no force (null space of the
  // constraint Jacobian's transpose); each Uzawa update K_a (J - 1) feeds them. Known open
  // problem (docs/solver.md): the forces are right, the pointwise field is not a tension
  // map. Recorded here so that a fix shows up.
  EXPECT_GT(spread, 0.0);
}

// The stability criterion of issue 4 (no oscillating multiplier): fails today. Measured with
// the pointwise constraint (docs/solver.md "Local area incompressibility", with the variants
// tried): level 2 rms deviation 2.13 pN/nm (spread 13.2) against the mean 0.05, bending
// energy 66.89 pN nm against 62.88 with a global area constraint (the surface is
// over-constrained: J = 1 at 6 points per element); level 3 rms 4.41, energy 64.19 / 62.84.
// Criteria: a uniform field to 10 % rms of the mean (the level-2 Loop sphere is not round:
// its discrete equilibrium may vary the tension a little) and no stiffening beyond 1 % of the
// global-area energy (which is 0.08 % above 4 pi kB (1 - H0 R)^2 here).
TEST(LocalArea, DISABLED_MultiplierFieldOnTheSphereIsUniform) {
  const std::string text = kSphereH0;
  const RunResult r = run(text, "sphere_h0_uniform");
  ASSERT_TRUE(r.converged);
  const auto& f = r.summary.steps.back();
  EXPECT_LT(measure(f, "local_area_tension_rms"), 0.1 * measure(f, "local_area_tension"));
  std::string global = text;
  global.replace(global.find("area = \"local\""), 14, "area = \"global\"");
  const RunResult g = run(global, "sphere_h0_global");
  ASSERT_TRUE(g.converged);
  EXPECT_NEAR(f.energy.bending, g.summary.steps.back().energy.bending,
              0.01 * g.summary.steps.back().energy.bending);
}

// Clamped disk (R = 60 nm, h = 15 nm, gamma = 0.01 pN/nm) pushed at its centre by 1 pN.
std::string disk(const std::string& area) {
  return "[case]\nname = \"disk\"\n"
         "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
         "[material]\nkB = 40.0\n[constraints]\ntension = 0.01\narea = \"" + area + "\"\n" +
         "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\ndirection = [0.0, 0.0, 1.0]\n"
         "value = 1.0\n"
         "[output]\nformats = []\n"
         "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n"
         "component = \"z\"\n";
}

TEST(LocalArea, ClampedDiskCannotDrawAreaInAndBarelyDeflects) {
  const RunResult free_area = run(disk("none"), "disk_none");
  const RunResult local = run(disk("local"), "disk_local");
  ASSERT_TRUE(free_area.converged);
  ASSERT_TRUE(local.converged);
  const auto& a = free_area.summary.steps.back();
  const auto& b = local.summary.steps.back();
  std::cout << "disk: tip none " << measure(a, "tip") << " nm, local " << measure(b, "tip")
            << " nm; max|J-1| " << measure(b, "local_area_error") << " after "
            << measure(b, "local_area_updates") << " updates, tension "
            << measure(b, "local_area_tension") << " pN/nm; reason '" << local.summary.reason
            << "'\n";
  // A clamped rim cannot draw area in: the only J = 1 shape is flat (A >= the projected
  // area = A0), so the multiplier (the tension) keeps growing and the tip sinks back.
  // Measured: tip 2.775 nm (area none) against 1.424 nm (local), tension 0.0100 -> 0.0998
  // pN/nm, max |J - 1| 1.5e-5 at the cap of 30 updates (noted in the summary reason).
  EXPECT_LT(measure(b, "tip"), 0.6 * measure(a, "tip"));
  EXPECT_GT(measure(b, "tip"), 0.0);
  EXPECT_LT(measure(b, "local_area_error"), 1e-4);
  EXPECT_GT(measure(b, "local_area_tension"), 5.0 * 0.01);
  EXPECT_NE(local.summary.reason.find("Uzawa"), std::string::npos) << local.summary.reason;
}

// The multiplier field is part of the checkpoint (version 3): a resumed run continues with
// the converged field instead of restarting it at 0.
TEST(LocalArea, CheckpointRoundTripKeepsTheMultipliers) {
  Checkpoint c;
  c.case_text = "[case]\nname = \"x\"\n";
  c.state.x = Eigen::MatrixX3d::Random(4, 3);
  c.state.X = c.state.x;
  c.local_area_multipliers = {0.05, -1.25, 3.5e-7};
  const Checkpoint r = parse_checkpoint(checkpoint_bytes(c), "x.bin");
  EXPECT_EQ(r.local_area_multipliers, c.local_area_multipliers);
  std::string cut = checkpoint_bytes(c);
  cut.resize(cut.size() - sizeof(double));
  EXPECT_THROW(parse_checkpoint(cut, "cut.bin"), InputError);
}

TEST(LocalArea, ResumedRunContinuesWithTheConvergedMultipliers) {
  // Two H0 steps on the level-2 sphere; interrupted after the first and resumed.
  std::string text = kSphereH0;
  text.replace(text.find("H0 = 0.05"), 9, "H0 = 0.04");
  text += "[continuation]\nparameter = \"material.H0\"\nstart = 0.04\nstop = 0.05\nsteps = 1\n";
  const LoadedCase lc = load_case_from_string(text, "sphere_resume.toml");
  RunSettings full;
  full.out_dir = fresh_dir("resume_full");
  full.threads = 1;
  const RunResult ref = run_case(lc, full, Log());
  ASSERT_TRUE(ref.converged);
  ASSERT_EQ(ref.summary.steps.size(), 2u);

  RunSettings part = full;
  part.out_dir = fresh_dir("resume_part");
  part.max_steps = 1;
  EXPECT_FALSE(run_case(lc, part, Log()).converged);
  const Checkpoint cp = read_checkpoint(part.out_dir / kCheckpointFile);
  ASSERT_EQ(cp.next_step, 1u);
  // The stored field is the converged one of step 1 (its mean is the step's tension).
  ASSERT_FALSE(cp.local_area_multipliers.empty());
  {
    Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
    scene.set_local_multiplier_values(cp.local_area_multipliers);
    EXPECT_NEAR(scene.mean_local_multiplier(),
                measure(ref.summary.steps[0], "local_area_tension"), 1e-12);
  }

  RunSettings again = part;
  again.max_steps = 0;
  again.resume = part.out_dir;
  const RunResult resumed = run_case(lc, again, Log());
  ASSERT_TRUE(resumed.converged);
  ASSERT_EQ(resumed.summary.steps.size(), 2u);
  const auto& a = resumed.summary.steps[1];
  const auto& b = ref.summary.steps[1];
  // Same Uzawa updates from the same field: same step to round-off (a restart at lambda = 0
  // needs more updates and ends at another point of the tolerance band).
  EXPECT_EQ(measure(a, "local_area_updates"), measure(b, "local_area_updates"));
  EXPECT_NEAR(measure(a, "local_area_tension"), measure(b, "local_area_tension"), 1e-10);
  EXPECT_NEAR(a.energy.total, b.energy.total, 1e-9 * std::abs(b.energy.total));
}

TEST(LocalArea, KeysBelongToLocalArea) {
  std::string text(kEllipsoid);
  text.replace(text.find("area = \"local\""), 14, "area = \"global\"\narea_modulus = 5.0");
  EXPECT_THROW(load_case_from_string(text, "bad.toml"), InputError);
}

}  // namespace
}  // namespace memshell::scene
