// The paper's budding rim (Fig. 1c): a rim held only along z, free to slide in its plane, and
// pulled by the reservoir's tension gamma (`[[boundary]] slide = true, tension = gamma`,
// physics/frame_tension.h), on a membrane with local area incompressibility.
//
// For a fluid membrane the two ways of modelling the reservoir must give the same shape: a
// held rim with the tension gamma A on a membrane free to dilate, or an incompressible
// membrane (J = 1) whose rim slides in and is pulled by gamma. The multiplier of J = 1 is then
// the tension, gamma. They differ only by the frame: the sliding rim draws in by the excess
// area over its length, ΔR = ΔA / (2πR), about 1e-3 R here.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "memshell/core/error.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"

#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

using test::measure;

RunResult run(const std::string& text, const std::string& name) {
  const LoadedCase lc = load_case_from_string(text, name + ".toml");
  RunSettings rs;
  rs.out_dir = test::fresh_dir("sliding_rim_test", name);
  rs.threads = 1;
  return run_case(lc, rs, Log());
}

// A disk of radius 60 nm under a 1 pN point force at its centre (kB = 40 pN nm, gamma =
// 0.01 pN/nm: decay length sqrt(kB / 2 gamma) = 45 nm), once subdivided (the subgrid local
// area form implies mesh.refine = 1, so the free-area run uses it too).
std::string disk(const std::string& constraints, const std::string& rim,
                 const std::string& condition = "clamped") {
  return "[case]\nname = \"disk\"\n"
         "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\nrefine = 1\n"
         "[material]\nkB = 40.0\n[material.stabilisation]\nmu = 0.02\n"
         "[constraints]\n" + constraints +
         "[[boundary]]\nloop = \"outer\"\ncondition = \"" + condition + "\"\n" + rim +
         "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\n"
         "direction = [0.0, 0.0, 1.0]\nvalue = 1.0\n"
         "[continuation]\nparameter = \"load.0.value\"\nvalues = [0.0, 1.0]\n"
         "[output]\nformats = []\n"
         "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n"
         "component = \"z\"\n"
         "[[measure]]\ntype = \"area\"\nname = \"area\"\n";
}

TEST(SlidingRim, IncompressibleDiskPulledByTheReservoirHasTheFreeAreaShape) {
  const RunResult held = run(disk("tension = 0.01\n", ""), "held");
  const RunResult sliding =
      run(disk("area = \"local\"\n", "slide = true\ntension = 0.01\n"), "sliding");
  ASSERT_TRUE(held.converged) << held.summary.reason;
  ASSERT_TRUE(sliding.converged) << sliding.summary.reason;
  const auto& a = held.summary.steps.back();
  const auto& b = sliding.summary.steps.back();
  std::cout << "tip held " << measure(a, "tip") << " nm (area " << measure(a, "area")
            << "), sliding " << measure(b, "tip") << " nm (area " << measure(b, "area")
            << "); tension " << measure(b, "local_area_tension") << " rms "
            << measure(b, "local_area_tension_rms") << " pN/nm, max|J-1| "
            << measure(b, "local_area_error") << "\n";
  // The multiplier of J = 1 is the reservoir's tension (its mean over the disk; the bending
  // stresses move it locally: measured mean 0.010113, rms 1.2e-4 pN/nm). With the wrong sign
  // of the frame tension it would be -gamma; without it, 0.
  EXPECT_NEAR(measure(b, "local_area_tension"), 0.01, 3e-4);
  EXPECT_LT(measure(b, "local_area_tension_rms"), 0.05 * 0.01);
  // Same shape. Measured: tip 2.9932 nm sliding, 3.0015 held (-0.28 %). The frame is 0.12 %
  // of it (the held disk shrunk by ΔR gives 2.9981); the rest is the discretisation of J = 1
  // on this coarse mesh and the path of the previous-step stabilisation. A rim that did not
  // slide would give about half the tip (LocalArea.ClampedDisk...), a rim without the
  // reservoir's pull a tensionless one several times larger.
  EXPECT_NEAR(measure(b, "tip"), measure(a, "tip"), 1e-2 * measure(a, "tip"));
  // The incompressible membrane keeps its area, the held one gains the excess area (14.8
  // nm²), so the sliding rim drew in (measured: the sliding area is off A0 by 0.28 nm²,
  // 2.5e-5 relative, the weak constraint's quadrature against the measure's).
  const double A0 = measure(held.summary.steps.front(), "area");  // the flat step
  EXPECT_GT(measure(a, "area") - A0, 10.0);
  EXPECT_LT(std::abs(measure(b, "area") - A0), 0.05 * (measure(a, "area") - A0));
}

// The rim tension can be the continuation parameter: every step must use its own value (the
// scene carries it in its rim_tensions entry, continuation_parameters.h; before, a ramp kept
// the first value without a word: 0.01011 at both steps).
TEST(SlidingRim, RampedRimTensionActsAtEveryStep) {
  std::string text = disk("area = \"local\"\n", "slide = true\ntension = 0.01\n");
  const std::string ramp_of_force = "parameter = \"load.0.value\"\nvalues = [0.0, 1.0]";
  text.replace(text.find(ramp_of_force), ramp_of_force.size(),
               "parameter = \"boundary[0].tension\"\nvalues = [0.01, 0.02]");
  const RunResult r = run(text, "ramp");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  ASSERT_EQ(r.summary.steps.size(), 2u);
  for (const auto& s : r.summary.steps) {
    SCOPED_TRACE("gamma = " + std::to_string(s.parameter));
    EXPECT_NEAR(measure(s, "local_area_tension"), s.parameter, 0.03 * s.parameter);
  }
  // More tension, a lower tip (measured 2.99 -> 2.72 nm, the decay length 45 -> 32 nm).
  EXPECT_LT(measure(r.summary.steps[1], "tip"), 0.95 * measure(r.summary.steps[0], "tip"));
}

TEST(SlidingRim, KeysAreValidatedAndNamed) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      const LoadedCase lc = load_case_from_string(text, "bad.toml");
      RunSettings rs;
      rs.out_dir = test::fresh_dir("sliding_rim_test", "bad");
      rs.threads = 1;
      run_case(lc, rs, Log());
    } catch (const InputError& e) {
      return e.what() + std::string(" @") + e.key();
    }
    return "";
  };
  const std::string area = "area = \"local\"\n";
  // A free rim cannot slide (it is not held at all).
  std::string e = error_of(disk(area, "slide = true\n", "free"));
  EXPECT_NE(e.find("slide"), std::string::npos) << e;
  // A held rim that does not slide does no work against a rim tension.
  e = error_of(disk(area, "tension = 0.01\n"));
  EXPECT_NE(e.find("tension"), std::string::npos) << e;
  EXPECT_NE(e.find("slide = true"), std::string::npos) << e;
  // The held direction must be a coordinate axis (the position penalty masks components).
  e = error_of(disk(area, "slide = true\ndirection = [1.0, 1.0, 0.0]\n"));
  EXPECT_NE(e.find("x, y or z"), std::string::npos) << e;
  EXPECT_NE(e.find("direction"), std::string::npos) << e;
  // The frame tension pulls every rim of the patch: an annulus whose inner rim is free is
  // refused (the inner rim would be pulled too).
  std::string annulus = disk(area, "slide = true\ntension = 0.01\n");
  const std::string disk_keys = "generator = \"disk\"\nradius = 60.0";
  annulus.replace(annulus.find(disk_keys), disk_keys.size(),
                  "generator = \"annulus\"\ninner = 20.0\nouter = 60.0");
  e = error_of(annulus);
  EXPECT_NE(e.find("every other rim must be held"), std::string::npos) << e;
  EXPECT_NE(e.find("tension"), std::string::npos) << e;
  // A negative tension is out of range.
  e = error_of(disk(area, "slide = true\ntension = -0.01\n"));
  EXPECT_NE(e.find("tension"), std::string::npos) << e;
}

}  // namespace
}  // namespace memshell::scene
