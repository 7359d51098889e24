// Local area incompressibility J = 1 (constraints.area = "local"): the augmented Lagrangian
// LocalAreaTerm with Uzawa updates of its per-point multiplier field, wired into
// `memshell run` (scene.h, driver/relaxation.cpp; docs/solver.md "Local area incompressibility").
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
#include "memshell/driver/run_case.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/newton.h"

#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("local_area_test", name); }
using test::measure;

// The case text with the pointwise form (J = 1 at every quadrature point) instead of the
// default subgrid pair: the tests of the pointwise term and its Uzawa loop.
std::string pointwise(std::string text) {
  return text.replace(text.find("area = \"local\""), 14,
                      "area = \"local\"\nlocal_area_form = \"pointwise\"");
}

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
  const LoadedCase lc = load_case_from_string(pointwise(kEllipsoid), "ellipsoid.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  EXPECT_TRUE(scene.has_local_area());
  EXPECT_FALSE(scene.rereferences_state()) << "J is measured against the initial surface";
  EXPECT_EQ(scene.active_terms(),
            (std::vector<std::string>{"bending", "shear_stabilisation", "local_area",
                                      "volume_constraint"}));
  // Default K_a = 1e4 kB / h^2.
  const double h = scene.edge_length();
  EXPECT_NEAR(scene.local_area_field()->modulus(), 1e4 * 20.0 / (h * h), 1e-8);
  const auto s = scene.initial_state();
  EXPECT_LT(scene.local_area_field()->error(s), 1e-12);
  EXPECT_EQ(scene.local_area_field()->mean(), 0.0);
}

TEST(LocalArea, EllipsoidRelaxesAtFixedLocalAreaAndVolume) {
  const RunResult r = run(pointwise(kEllipsoid), "ellipsoid");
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
  const LoadedCase lc = load_case_from_string(pointwise(kEllipsoid), "ellipsoid.toml");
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
  const std::string text = pointwise(kSphereH0);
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

// The stability criterion (no oscillating multiplier), met by the weak form with
// the subgrid multiplier mesh: constraints.local_area_form = "weak" holds int N_a (J - 1) dA = 0
// for the P1 hats N_a of the INPUT mesh while the displacement lives on the once-subdivided
// control mesh (mesh.refine = 1; a Taylor-Hood-like pair, Bressan and Sangalli 2013).
// Level-1 icosphere (42 multiplier nodes, 162 control points), R = 10, kB = 20, H0 = 0.05,
// mu = 0.01, free volume. Measured (docs/solver.md "Local area incompressibility"):
//   weak, input hats:  E_b 62.9452, rms(lambda) 2.9e-4 pN/nm (mean 0.05007), 1 Uzawa update;
//   global area:       E_b 62.9449;
//   pointwise (old):   E_b 63.0179, rms 0.398, spread 2.16 (13 updates).
// The assertions (rms < 2 % of the mean, energy within 5e-4 of the global-area value) fail
// with the pointwise form on both counts.
TEST(LocalArea, MultiplierFieldOnTheSphereIsUniform) {
  // The default form (local_area_form = "subgrid") is this pair: no refine key needed.
  std::string weak = kSphereH0;
  weak.replace(weak.find("level = 2"), 9, "level = 1");
  {
    const LoadedCase lc = load_case_from_string(weak, "sphere.toml");
    EXPECT_EQ(lc.model.constraints.local_area_form, Constraints::LocalAreaForm::subgrid);
    Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
    EXPECT_TRUE(scene.has_weak_local_area());
    EXPECT_EQ(scene.surface().control_count(), 162u);  // subdivided once: 42 -> 162
  }
  std::string text = kSphereH0;
  text.replace(text.find("level = 2"), 9, "level = 1\nrefine = 1");
  const RunResult r = run(weak, "sphere_h0_uniform");
  ASSERT_TRUE(r.converged);
  const auto& f = r.summary.steps.back();
  std::string global = text;
  global.replace(global.find("area = \"local\""), 14, "area = \"global\"");
  const RunResult g = run(global, "sphere_h0_global");
  ASSERT_TRUE(g.converged);
  const double Eg = g.summary.steps.back().energy.bending;
  std::cout << "weak subgrid sphere: E_b " << f.energy.bending << " (global " << Eg
            << "), lambda mean " << measure(f, "local_area_tension") << " rms "
            << measure(f, "local_area_tension_rms") << " spread "
            << measure(f, "local_area_tension_spread") << ", updates "
            << measure(f, "local_area_updates") << "\n";
  EXPECT_LE(measure(f, "local_area_error"), 1e-6);
  EXPECT_NEAR(measure(f, "local_area_tension"), 0.05, 0.01 * 0.05);
  EXPECT_LT(measure(f, "local_area_tension_rms"), 0.02 * measure(f, "local_area_tension"));
  EXPECT_NEAR(f.energy.bending, Eg, 5e-4 * Eg);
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
  const RunResult local = run(pointwise(disk("local")), "disk_local");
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

// The weak form on a clamped disk: the node constraints are met in 2 updates (the pointwise
// form stops at the cap of 30 with max |J - 1| 1.5e-5, test below), with a uniform tension.
TEST(LocalArea, WeakFormOnTheClampedDiskConverges) {
  std::string text = disk("local");
  text.replace(text.find("area = \"local\""), 14, "area = \"local\"\nlocal_area_form = \"weak\"");
  const RunResult r = run(text, "disk_weak");
  ASSERT_TRUE(r.converged);
  const auto& b = r.summary.steps.back();
  std::cout << "disk weak: tip " << measure(b, "tip") << " nm, tension "
            << measure(b, "local_area_tension") << " rms " << measure(b, "local_area_tension_rms")
            << ", updates " << measure(b, "local_area_updates") << "\n";
  // Measured: tip 1.435 nm (pointwise 1.424, area none 2.775), tension 0.1004 pN/nm, rms
  // 6.5e-4, 2 updates.
  EXPECT_EQ(r.summary.reason.find("Uzawa"), std::string::npos) << r.summary.reason;
  EXPECT_LE(measure(b, "local_area_updates"), 5.0);
  EXPECT_NEAR(measure(b, "tip"), 1.435, 0.05);
  EXPECT_LT(measure(b, "local_area_tension_rms"), 0.02 * measure(b, "local_area_tension"));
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
  std::string text = pointwise(kSphereH0);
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
    scene.local_area_field()->set_values(cp.local_area_multipliers);
    EXPECT_NEAR(scene.local_area_field()->mean(),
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
  for (const char* extra : {"area_modulus = 5.0", "local_area_form = \"weak\"",
                            "local_area_mesh = \"input\""}) {
    std::string text(kEllipsoid);
    text.replace(text.find("area = \"local\""), 14, std::string("area = \"global\"\n") + extra);
    EXPECT_THROW(load_case_from_string(text, "bad.toml"), InputError) << extra;
  }
  std::string text(kEllipsoid);
  text.replace(text.find("area = \"local\""), 14,
               "area = \"local\"\nlocal_area_form = \"pointwise\"\nlocal_area_mesh = \"input\"");
  EXPECT_THROW(load_case_from_string(text, "bad.toml"), InputError);
  // The input multiplier mesh needs at most one subdivision of the control mesh.
  std::string twice(kSphereH0);
  twice.replace(twice.find("level = 2"), 9, "level = 0\nrefine = 2");
  twice.replace(twice.find("area = \"local\""), 14,
                "area = \"local\"\nlocal_area_form = \"weak\"\nlocal_area_mesh = \"input\"");
  const LoadedCase lc = load_case_from_string(twice, "twice.toml");
  EXPECT_THROW(Scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log()), InputError);
  // The default subgrid pair: the same limit, named by its own key; no local_area_mesh.
  std::string sub_twice(kSphereH0);
  sub_twice.replace(sub_twice.find("level = 2"), 9, "level = 0\nrefine = 2");
  const LoadedCase st = load_case_from_string(sub_twice, "twice.toml");
  try {
    Scene(st.model, build_case_mesh(st.model, Log()), {st.model}, Log());
    ADD_FAILURE() << "refine = 2 under the subgrid pair must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mesh.refine") << e.what();
  }
  std::string with_mesh(kEllipsoid);
  with_mesh.replace(with_mesh.find("area = \"local\""), 14,
                    "area = \"local\"\nlocal_area_mesh = \"input\"");
  EXPECT_THROW(load_case_from_string(with_mesh, "bad.toml"), InputError);
}

TEST(LocalArea, WeakSceneHasOneMultiplierPerNode) {
  std::string text(kSphereH0);
  text.replace(text.find("area = \"local\""), 14, "area = \"local\"\nlocal_area_form = \"weak\"");
  const LoadedCase lc = load_case_from_string(text, "weak.toml");
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  ASSERT_TRUE(scene.has_weak_local_area());
  EXPECT_EQ(scene.local_area_field()->values().size(), 162u);  // control points of level 2
  EXPECT_EQ(scene.assembler().node_patches().size(), 162u);
  double M = 0.0;
  for (double m : scene.local_area_field()->masses()) M += m;
  EXPECT_NEAR(M / scene.initial_area(), 1.0, 1e-12);
  EXPECT_LT(scene.local_area_field()->error(scene.initial_state()), 1e-14);
  std::vector<double> lambda(162, 0.0);
  lambda[3] = 1.0;
  scene.local_area_field()->set_values(lambda);
  EXPECT_NEAR(scene.local_area_field()->mean(), scene.local_area_field()->masses()[3] / M, 1e-15);
  EXPECT_THROW(scene.local_area_field()->set_values(std::vector<double>(5, 0.0)), Error);
}

}  // namespace
}  // namespace memshell::scene
