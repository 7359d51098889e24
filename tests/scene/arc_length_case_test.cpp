// Pseudo-arc-length continuation in memshell run (continuation.method = "arc_length";
// solver/arc_length.h, docs/solver.md): the [continuation.arc_length] keys are validated
// with file, line and key, and a coarse cases/tube_pulling_force.toml (a tether under force
// control) passes the force maximum that load control cannot pass: the force rises above
// Derényi's f0 = 2π√(kB γ) (kB = 2κ), turns at a reported limit point where the smallest
// eigenvalue crosses zero, and falls while the tether keeps growing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/run_case.h"
#include "scene/run_test_helpers.h"

namespace memshell::scene {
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

TEST(ArcLengthCase, NonlinearParameterIsRefused) {
  // A coat radius enters H0 at every point nonlinearly: the interpolation between the start
  // and stop cases would not be the case's problem in between.
  const std::string text = kBase +
                           "[material.H0_field]\ntype = \"disk_tanh\"\nradius = 3.0\nwidth = 1.0\n"
                           "value_inside = 0.05\n"
                           "[continuation]\nmethod = \"arc_length\"\n"
                           "parameter = \"material.H0_field.radius\"\nstart = 3.0\nstop = 6.0\n";
  const LoadedCase lc = load_case_from_string(text, "arc.toml");
  RunSettings rs;
  rs.out_dir = fresh_dir("arc", "nonlinear");
  rs.threads = 1;
  try {
    run_case(lc, rs, Log{});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "continuation.parameter");
    EXPECT_NE(std::string(e.what()).find("linearly"), std::string::npos) << e.what();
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

}  // namespace
}  // namespace memshell::scene
