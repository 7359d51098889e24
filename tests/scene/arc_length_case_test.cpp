// Pseudo-arc-length continuation in memshell run (continuation.method = "arc_length";
// solver/arc_length.h, docs/solver.md): the [continuation.arc_length] keys are validated
// with file, line and key, and a coarse cases/tube_pulling_force.toml (a tether under force
// control) passes the force maximum that load control cannot pass: the force rises above
// Derényi's f0 = 2π√(kB γ) (kB = 2κ), turns at a reported limit point where the smallest
// eigenvalue crosses zero, and falls while the tether keeps growing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

using test::fresh_dir;
using test::measure;

const std::string kBase = R"([mesh]
generator = "disk"
radius = 10.0
edge_length = 2.5
[material]
kB = 20.0
[constraints]
tension = 0.1
[[boundary]]
loop = "outer"
condition = "clamped"
[[load]]
type = "patch_force"
center = [0.0, 0.0, 0.0]
radius = 5.0
value = 0.0
)";

/// The InputError's dotted key for a case, and a check that it names the file and a line.
std::string error_key(const std::string& text, const std::string& must_contain) {
  try {
    load_case_from_string(text, "arc.toml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "arc.toml");
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find(must_contain), std::string::npos) << e.what();
    return e.key();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

TEST(ArcLengthCase, KeysAreValidatedWithFileLineAndKey) {
  const std::string cont = "[continuation]\nmethod = \"arc_length\"\n";
  const std::string param = "parameter = \"load.0.value\"\n";
  EXPECT_EQ(error_key(kBase + cont, "needs 'parameter'"), "continuation.method");
  EXPECT_EQ(error_key(kBase + cont + param + "values = [0.0, 1.0]\n", "does not apply"),
            "continuation.values");
  EXPECT_EQ(error_key(kBase + cont + param + "start = 1.0\nstop = 1.0\n", "stop != start"),
            "continuation.stop");
  EXPECT_EQ(error_key(kBase + cont + param + "start = 0.0\nstop = 1.0\nadaptive = true\n",
                      "always adaptive"),
            "continuation.adaptive");
  EXPECT_EQ(error_key(kBase + cont + param +
                          "start = 0.0\nstop = 1.0\n[continuation.arc_length]\n"
                          "initial_step = 0.1\nmin_step = 0.2\n",
                      "must not exceed"),
            "continuation.arc_length.initial_step");
  EXPECT_EQ(error_key(kBase + cont + param +
                          "start = 0.0\nstop = 1.0\n[continuation.arc_length]\n"
                          "initial_step = 0.5\nmax_step = 0.2\n",
                      "must not exceed"),
            "continuation.arc_length.max_step");
  EXPECT_EQ(error_key(kBase + cont + param +
                          "start = 0.0\nstop = 1.0\n[continuation.arc_length]\ninitial_step = -1.0\n",
                      ""),
            "continuation.arc_length.initial_step");
  EXPECT_EQ(error_key(kBase + cont + param +
                          "start = 0.0\nstop = 1.0\n[continuation.arc_length]\nmax_steps = 0\n",
                      ""),
            "continuation.arc_length.max_steps");
  EXPECT_EQ(error_key(kBase + "[continuation]\n" + param +
                          "start = 0.0\nstop = 1.0\n[continuation.arc_length]\nmax_steps = 5\n",
                      "only to method"),
            "continuation.arc_length");
  // Defaults: first step |stop - start| / steps, min_step initial_step / 2^max_cutbacks.
  const LoadedCase ok =
      load_case_from_string(kBase + cont + param + "start = 0.0\nstop = 2.0\nsteps = 8\n", "arc.toml");
  EXPECT_DOUBLE_EQ(ok.model.continuation.arc_length.initial_step, 0.25);
  EXPECT_DOUBLE_EQ(ok.model.continuation.arc_length.min_step, 0.25 / 256.0);
  EXPECT_DOUBLE_EQ(ok.model.continuation.arc_length.max_step, 2.0);
}

TEST(ArcLengthCase, NonlinearParameterFollowsTheCaseAtEveryPoint) {
  // A coat radius enters H0 at every point nonlinearly (a tanh of it): interpolating the
  // scene's numbers between the start and stop cases would not be the case's problem in
  // between, so they are rebuilt from the case at each p. Every arc point must then be the
  // equilibrium that load stepping finds at exactly that radius (the stabilisation against
  // the initial disk, so that both paths solve the same problem).
  const std::string coat = "[material.H0_field]\ntype = \"disk_tanh\"\nradius = 3.0\nwidth = 1.0\n"
                           "value_inside = 0.05\n[material.stabilisation]\nreference = \"initial\"\n"
                           "[output]\nformats = []\n";
  const LoadedCase arc_case = load_case_from_string(
      kBase + coat +
          "[continuation]\nmethod = \"arc_length\"\nparameter = \"material.H0_field.radius\"\n"
          "start = 3.0\nstop = 6.0\nsteps = 4\n",
      "arc.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("arc", "nonlinear");
  rs.threads = 1;
  rs.quiet = true;
  const RunResult arc = run_case(arc_case, rs, Log{});
  ASSERT_EQ(arc.summary.status, "converged") << arc.summary.reason;
  const auto& pts = arc.summary.steps;
  ASSERT_GE(pts.size(), 3u);
  EXPECT_DOUBLE_EQ(pts.back().parameter, 6.0);
  // Load stepping to an interior point's radius and to the end, in one step each from 3.
  for (const std::size_t k : {pts.size() / 2, pts.size() - 1}) {
    const double radius = pts[k].parameter;
    char values[96];
    std::snprintf(values, sizeof values, "values = [3.0, %.17g]\n", radius);
    const LoadedCase load_case = load_case_from_string(
        kBase + coat + "[continuation]\nparameter = \"material.H0_field.radius\"\n" + values,
        "load.toml");
    rs.out_dir = fresh_dir("arc", "nonlinear_load");
    const RunResult load = run_case(load_case, rs, Log{});
    ASSERT_TRUE(load.converged) << load.summary.reason;
    EXPECT_NEAR(pts[k].energy.total, load.summary.steps.back().energy.total,
                1e-8 * std::abs(load.summary.steps.back().energy.total))
        << "radius " << radius;
  }
}

TEST(ArcLengthCase, AugmentedRimIsRefused) {
  // boundary.enforcement = "augmented": its Uzawa re-solves are at fixed parameter
  // (singular at the limit points arc length is for).
  std::string text = kBase;
  const std::string clamped = "condition = \"clamped\"";
  text.replace(text.find(clamped), clamped.size(), clamped + "\nenforcement = \"augmented\"");
  text += "[continuation]\nmethod = \"arc_length\"\nparameter = \"load.0.value\"\nstart = 0.0\n"
          "stop = 1.0\n";
  RunSettings rs;
  rs.out_dir = fresh_dir("arc", "augmented");
  rs.threads = 1;
  try {
    run_case(load_case_from_string(text, "arc.toml"), rs, Log{});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "boundary[0].enforcement") << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

TEST(ArcLengthCase, TetherUnderForceControlPassesTheForceMaximum) {
  // cases/tube_pulling_force.toml on a coarse mesh (centre edge 3 nm = 0.42 R0, rim 12 nm),
  // a few points past the maximum.
  const double kB = 20.0, gamma = 0.1;
  const double f0 = 2.0 * std::numbers::pi * std::sqrt(kB * gamma);  // 8.886 pN
  const LoadedCase lc = load_case(std::string(MEMSHELL_SOURCE_DIR) + "/cases/tube_pulling_force.toml",
                                  {"mesh.edge_length=3.0", "mesh.edge_length_outer=12.0",
                                   "continuation.arc_length.max_steps=18", "output.formats=[]",
                                   "output.every=100"});
  RunSettings rs;
  rs.out_dir = fresh_dir("arc", "tether");
  rs.threads = 1;
  const RunResult r = run_case(lc, rs, Log{});
  ASSERT_TRUE(r.converged);
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 19u);
  EXPECT_EQ(r.summary.status, "converged");
  EXPECT_NE(r.summary.reason.find("max_steps"), std::string::npos) << r.summary.reason;
  // Equilibrium: the clamped rim holds the applied force at every point.
  for (const auto& s : steps)
    EXPECT_NEAR(measure(s, "rim_force"), -s.parameter, 1e-6 * std::max(1.0, s.parameter));
  // The force maximum lies above f0 (the overshoot) and is the reported limit point.
  std::size_t top = 0;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i].parameter > steps[top].parameter) top = i;
  EXPECT_GT(steps[top].parameter, 1.1 * f0);
  ASSERT_GT(top, 2u);
  ASSERT_LT(top + 2, steps.size()) << "the path did not go past the maximum";
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points.front();
  EXPECT_EQ(cp.type, "limit_point");
  EXPECT_NEAR(cp.parameter, steps[top].parameter, 0.01 * steps[top].parameter);
  EXPECT_GT(cp.cosine, 0.5);  // not a bifurcation: the critical mode does work against the load
  // The tether grows all along; the force rises before the maximum and falls after it; the
  // smallest eigenvalue crosses zero there (one negative eigenvalue on the falling branch,
  // unstable under force control).
  for (std::size_t i = 1; i < steps.size(); ++i) {
    EXPECT_GT(measure(steps[i], "tip"), measure(steps[i - 1], "tip")) << "step " << i;
    if (i <= top) {
      EXPECT_GT(steps[i].parameter, steps[i - 1].parameter) << "step " << i;
    }
    if (i > top + 1) {
      EXPECT_LT(steps[i].parameter, steps[i - 1].parameter) << "step " << i;
    }
  }
  EXPECT_EQ(steps[top - 1].negative_eigenvalues, 0);
  EXPECT_EQ(steps.back().negative_eigenvalues, 1);
  ASSERT_TRUE(steps.back().min_eigenvalue.has_value());
  EXPECT_LT(*steps.back().min_eigenvalue, 0.0);
}

/// cases/vesicle_pear.toml's vesicle (level 2, area and reduced volume v = 0.8 held by global
/// multipliers, previous-step stabilisation, also under load stepping), H0 ramped from the mesh's own 0.06 /nm, with the
/// [continuation] section given.
std::string vesicle_case(const std::string& continuation) {
  return std::string("[case]\nname = \"arc_vesicle\"\n[mesh]\nfile = \"") + MEMSHELL_SOURCE_DIR +
         "/meshes/vesicle_pear_prolate_v08.obj\"\n"
         "[material]\nkB = 20.0\nH0 = 0.06\n"
         "[material.stabilisation]\nmu = 0.002\nreference = \"previous_step\"\npasses = 1\n"
         "[constraints]\narea = \"global\"\nreduced_volume = 0.8\n"
         "[solver]\ntolerance = 1e-10\nmax_iterations = 60\nstability = false\n"
         "update = \"full\"\n"  // the stabilisation on both paths: the same discrete problem
         "[output]\nformats = []\nevery = 100\n"
         "[continuation]\nparameter = \"material.H0\"\n" +
         continuation;
}

TEST(ArcLengthCase, ClosedVesicleWithAreaAndVolumeConstraintsReachesTheLoadSteppingPoint) {
  // Arc length on a closed vesicle with global area and volume constraints. The
  // start (H0 = 0.12) is one Newton solve from a mesh relaxed at H0 = 0.06, so the
  // stabilisation holds a large in-plane strain there. run_case used to re-reference the
  // start after it converged: that left it off the path (|F| = 5.6e-3 pN along soft in-plane
  // modes) and no first corrector converged, down to ds = 6e-6 (exit 3). Now the path object
  // owns the reference (arc_length.h): with passes = 1 it is never moved, so every point is an
  // equilibrium against the mesh, the same problem as one load step from the mesh to p = stop.
  RunSettings rs;
  rs.threads = 1;
  rs.out_dir = fresh_dir("arc", "vesicle_arc");
  const RunResult arc = run_case(
      load_case_from_string(vesicle_case("method = \"arc_length\"\nstart = 0.12\nstop = 0.125\n"
                                         "steps = 2\n"),
                            "arc_vesicle.toml"),
      rs, Log{});
  ASSERT_TRUE(arc.converged);
  EXPECT_EQ(arc.summary.status, "converged");
  const auto& path = arc.summary.steps;
  ASSERT_GE(path.size(), 3u);  // the start, at least one corrected point, p = stop
  EXPECT_EQ(path.back().parameter, 0.125);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_GT(path[i].parameter, path[i - 1].parameter) << "point " << i;  // no fold here
    EXPECT_LE(path[i].newton_iterations, 8) << "point " << i;  // measured 3 to 5
  }
  rs.out_dir = fresh_dir("arc", "vesicle_load");
  const RunResult load = run_case(
      load_case_from_string(vesicle_case("values = [0.125]\n"), "arc_vesicle.toml"), rs, Log{});
  ASSERT_TRUE(load.converged);
  const auto& a = path.back();
  const auto& b = load.summary.steps.back();
  std::printf("arc vesicle: %zu points, E %.12g (arc) %.12g (load step), relative %.2e\n",
              path.size(), a.energy.total, b.energy.total,
              std::abs(a.energy.total - b.energy.total) / std::abs(b.energy.total));
  // The same equilibrium: energies, area and volume to 1e-8.
  EXPECT_NEAR(a.energy.total, b.energy.total, 1e-8 * std::abs(b.energy.total));
  EXPECT_NEAR(a.energy.bending, b.energy.bending, 1e-8 * std::abs(b.energy.bending));
  EXPECT_NEAR(a.area, b.area, 1e-8 * b.area);
  ASSERT_TRUE(a.volume && b.volume);
  EXPECT_NEAR(*a.volume, *b.volume, 1e-8 * *b.volume);
}

// The budding model (local area J = 1 by Uzawa updates of the multiplier field, a sliding
// rim pulled by the reservoir's tension) on a very coarse disk, H0 = 0 -> 0.01 in the Monge
// regime: arc length runs the Uzawa updates inside each point, on its hyperplane
// (arc_length.h), and must reach the same end point as load stepping, every point meeting
// J = 1 to the area tolerance. Before, constraints.area = "local" was refused under arc
// length; without the updates inside the point the path would be that of the penalty alone
// (lambda = 0), J = 1 met only to K_a's accuracy. The shear stabilisation against the initial disk
// in both runs: the same problem (against the previous step, load stepping's end point
// would be in equilibrium against the step before, the path's against its own points).
const std::vector<std::string> kCoarseBud = {
    "mesh.edge_length=40.0", "mesh.edge_length_outer=100.0", "material.H0_field.width=20.0",
    "material.stabilisation.reference=\"initial\"",
    "solver.stability=false", "output.formats=[]", "output.every=100", "continuation.stop=0.01"};

TEST(ArcLengthCase, LocalAreaPathReachesTheLoadSteppingPointWithJEqualToOneAtEveryPoint) {
  std::vector<std::string> arc_sets = kCoarseBud;
  arc_sets.insert(arc_sets.end(), {"continuation.arc_length.initial_step=0.004",
                                   "continuation.arc_length.max_step=0.004"});
  const RunResult arc = test::run_source_case("budding_snap_arc.toml", arc_sets, "arc", "bud_arc");
  ASSERT_TRUE(arc.converged);
  EXPECT_EQ(arc.summary.status, "converged") << arc.summary.reason;
  EXPECT_TRUE(arc.summary.reason.empty()) << arc.summary.reason;  // every point relaxed
  const auto& path = arc.summary.steps;
  ASSERT_GE(path.size(), 3u);  // the start, a corrected point, p = stop
  EXPECT_EQ(path.back().parameter, 0.01);
  int updates = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_LE(measure(path[i], "local_area_error"), 1e-6) << "point " << i;
    updates += static_cast<int>(measure(path[i], "local_area_updates"));
    if (i > 0) {
      EXPECT_GT(path[i].parameter, path[i - 1].parameter) << "point " << i;  // no fold here
      EXPECT_GE(measure(path[i], "local_area_updates"), 1.0) << "point " << i;  // weak form
    }
  }
  std::vector<std::string> load_sets = kCoarseBud;
  load_sets.push_back("continuation.steps=2");
  const RunResult load = test::run_source_case("budding_h0.toml", load_sets, "arc", "bud_load");
  ASSERT_TRUE(load.converged);
  const auto& a = path.back();
  const auto& b = load.summary.steps.back();
  ASSERT_EQ(b.parameter, 0.01);
  std::printf("local-area bud: %zu arc points, %d Uzawa updates; E %.12g (arc) %.12g (load), "
              "relative %.2e; height %.9g / %.9g nm; max |J - 1| %.2e / %.2e\n",
              path.size(), updates, a.energy.total, b.energy.total,
              std::abs(a.energy.total - b.energy.total) / std::abs(b.energy.total),
              measure(a, "bud_height"), measure(b, "bud_height"), measure(a, "local_area_error"),
              measure(b, "local_area_error"));
  // The same equilibrium: both are Uzawa iterates converged to max |J - 1| <= 1e-6, from
  // different multiplier histories (measured: energy equal to 2.4e-12 relative, height to
  // 1e-7 nm, on the 40 -> 100 nm disk).
  EXPECT_NEAR(a.energy.total, b.energy.total, 1e-8 * std::abs(b.energy.total));
  EXPECT_NEAR(measure(a, "bud_height"), measure(b, "bud_height"),
              1e-6 * std::abs(measure(b, "bud_height")));
  EXPECT_NEAR(measure(a, "coat_area"), measure(b, "coat_area"), 1e-6 * measure(b, "coat_area"));
  EXPECT_NEAR(a.area, b.area, 1e-8 * b.area);
}

}  // namespace
}  // namespace memshell::scene
