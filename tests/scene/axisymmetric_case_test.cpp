// scene::axisymmetric_case: how a case's geometry, rims, load and continuation become the 1D
// problem, and which key is named when a case is not axisymmetric.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <filesystem>

#include "memshell/core/error.h"
#include "memshell/scene/axisymmetric_case.h"

namespace {

using namespace memshell;
namespace ax = memshell::axisymmetric;

const std::string kDisk =
    "[case]\nname = \"disk\"\n"
    "[mesh]\ngenerator = \"disk\"\nradius = 30.0\nedge_length = 3.0\n"
    "[material]\nkB = 20.0\nkG = -5.0\nH0 = 0.01\n"
    "[constraints]\ntension = 0.1\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"displacement\"\ncenter = [0.0, 0.0, 0.0]\nradius = 5.0\n"
    "direction = [0.0, 0.0, -1.0]\nvalue = 0.0\n"
    "[continuation]\nparameter = \"load.0.value\"\nvalues = [1.0, 2.0]\n"
    "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n"
    "component = \"z\"\n"
    "[[measure]]\ntype = \"reaction_force\"\nname = \"rim\"\nloop = \"outer\"\ncomponent = \"z\"\n"
    "[[measure]]\ntype = \"symmetry\"\nname = \"sym\"\n";

const std::string kAnnulus =
    "[case]\nname = \"annulus\"\n"
    "[mesh]\ngenerator = \"annulus\"\ninner = 11.0\nouter = 100.0\nedge_length = 5.0\n"
    "[material]\nkB = 30.0\n"
    "[constraints]\ntension = 0.1\n"
    "[[boundary]]\nloop = \"inner\"\ncondition = \"slope\"\nangle_deg = 10.0\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"roller\"\ndirection = [0.0, 0.0, 1.0]\n"
    "[continuation]\nparameter = \"boundary.0.angle_deg\"\nvalues = [5.0, 20.0]\n"
    "[[measure]]\ntype = \"footprint_radius\"\nname = \"footprint\"\nloop = \"inner\"\n"
    "[[measure]]\ntype = \"displacement\"\nname = \"z_outer\"\npoint = [100.0, 0.0, 0.0]\n"
    "component = \"z\"\n";

scene::AxisymmetricCase mapped(const std::string& text, const std::vector<std::string>& set = {}) {
  return scene::axisymmetric_case(scene::load_case_from_string(text, "case.toml", set));
}

/// The key of the InputError that mapping the case throws ("" if it maps).
std::string refused_key(const std::string& text, const std::vector<std::string>& set) {
  try {
    mapped(text, set);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

TEST(AxisymmetricCase, DisplacedPatchBecomesAClampedInnerRim) {
  const auto a = mapped(kDisk);
  EXPECT_EQ(a.load, ax::Load::inner_height);
  ASSERT_EQ(a.loads.size(), 2u);
  EXPECT_EQ(a.loads[0], -1.0);  // direction -z
  EXPECT_EQ(a.loads[1], -2.0);
  EXPECT_EQ(a.parameters[1], 2.0);
  EXPECT_EQ(a.problem.inner.kind, ax::End::Kind::rim);
  EXPECT_EQ(*a.problem.inner.r, 5.0);
  EXPECT_EQ(*a.problem.inner.psi, 0.0);
  EXPECT_EQ(*a.problem.inner.z, -1.0);  // the first value
  EXPECT_EQ(*a.problem.outer.r, 30.0);
  EXPECT_EQ(*a.problem.outer.z, 0.0);
  EXPECT_EQ(*a.problem.outer.psi, 0.0);
  EXPECT_EQ(a.problem.kB, 20.0);
  EXPECT_EQ(a.problem.kG, -5.0);
  EXPECT_EQ(a.problem.H0.H0, -0.01);  // the 1D normal is -z on the flat disk, the case's +z
  EXPECT_EQ(a.problem.tension, 0.1);
  EXPECT_EQ(a.cap_radius, 5.0);
  ASSERT_EQ(a.measures.size(), 2u);
  EXPECT_EQ(a.measures[0].kind, scene::AxisymmetricMeasure::Kind::inner_height);
  EXPECT_EQ(a.measures[1].kind, scene::AxisymmetricMeasure::Kind::outer_force);
  ASSERT_EQ(a.skipped_measures.size(), 1u);
  EXPECT_EQ(a.skipped_measures[0], "sym");
}

TEST(AxisymmetricCase, InnerSlopeAndRollerMapToAngleAndFreeHeight) {
  const auto a = mapped(kAnnulus);
  EXPECT_EQ(a.load, ax::Load::inner_angle);
  ASSERT_EQ(a.loads.size(), 2u);
  EXPECT_NEAR(a.loads[1], -20.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(*a.problem.inner.psi, -5.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(*a.problem.inner.r, 11.0);
  EXPECT_EQ(*a.problem.inner.z, 0.0);
  EXPECT_EQ(*a.problem.outer.r, 100.0);
  EXPECT_FALSE(a.problem.outer.z.has_value());
  EXPECT_FALSE(a.problem.outer.psi.has_value());
  EXPECT_EQ(a.cap_radius, 0.0);
  ASSERT_EQ(a.measures.size(), 2u);
  EXPECT_EQ(a.measures[0].kind, scene::AxisymmetricMeasure::Kind::footprint);
  EXPECT_EQ(a.measures[1].kind, scene::AxisymmetricMeasure::Kind::outer_height);
}

scene::AxisymmetricCase mapped_file(const std::string& name, const std::vector<std::string>& set) {
  const auto path = std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / name;
  return scene::axisymmetric_case(scene::load_case(path.string(), set));
}

std::string refused_file_key(const std::string& name, const std::vector<std::string>& set) {
  try {
    mapped_file(name, set);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

TEST(AxisymmetricCase, BuddingCasesMapToAPoleASlidingRimAndACoatByArea) {
  constexpr double pi = std::numbers::pi;
  for (const std::string name : {"budding_h0.toml", "budding_area.toml"}) {
    SCOPED_TRACE(name);
    const auto a = mapped_file(name, {});
    const ax::Problem& p = a.problem;
    EXPECT_EQ(p.inner.kind, ax::End::Kind::pole);
    EXPECT_FALSE(p.inner.z.has_value());
    EXPECT_FALSE(p.outer.r.has_value());  // sliding
    EXPECT_EQ(p.outer.guess_r, 400.0);
    EXPECT_EQ(*p.outer.z, 0.0);
    EXPECT_EQ(*p.outer.psi, 0.0);
    EXPECT_EQ(p.outer.frame_tension, 0.002);
    ASSERT_TRUE(p.area.has_value());  // local area: the disk's
    EXPECT_NEAR(*p.area, pi * 400.0 * 400.0, 1e-6);
    EXPECT_EQ(p.tension, 0.0);
    EXPECT_EQ(p.kB, 320.0);
    EXPECT_EQ(p.H0.profile, ax::SpontaneousCurvature::Profile::radius);
    EXPECT_EQ(p.H0.coat_width, 10.0);
    EXPECT_EQ(p.H0.H0, 0.0);
    std::vector<std::string> kinds;
    for (const auto& m : a.measures) kinds.push_back(m.name);
    EXPECT_EQ(kinds, (std::vector<std::string>{"bud_height", "max_H", "delta_h_med", "coat_area"}));
    EXPECT_EQ(a.measures[0].kind, scene::AxisymmetricMeasure::Kind::inner_height);
    EXPECT_EQ(a.measures[3].kind, scene::AxisymmetricMeasure::Kind::coat_area);
  }
  const auto h0 = mapped_file("budding_h0.toml", {});
  EXPECT_EQ(h0.load, ax::Load::coat_H0);
  ASSERT_EQ(h0.loads.size(), 21u);
  EXPECT_NEAR(h0.loads[20], -0.04, 1e-15);  // the 1D normal: -H0
  EXPECT_NEAR(h0.problem.H0.coat_area, pi * 80.0 * 80.0, 1e-9);
  const auto area = mapped_file("budding_area.toml", {});
  EXPECT_EQ(area.load, ax::Load::coat_area);
  EXPECT_NEAR(area.loads[1], pi * 35.682 * 35.682, 1e-9);
  EXPECT_EQ(area.problem.H0.coat_H0, -0.02);
}

TEST(AxisymmetricCase, BuddingKeysWithoutA1DCounterpartAreNamed) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> refusals = {
      {{"material.H0_field.center=[5.0, 0.0, 0.0]"}, "material.H0_field.center"},
      {{"material.H0_field.width=0.0"}, "material.H0_field.width"},
      {{"material.H0=0.01"}, "material.H0"},
      {{"constraints.volume=\"fixed\""}, "constraints.volume"},
      {{"boundary.0.slide=false"}, "boundary[0].tension"},
      {{"continuation.parameter=\"material.H0_field.width\""}, "continuation.parameter"},
  };
  for (const auto& [set, key] : refusals) EXPECT_EQ(refused_file_key("budding_h0.toml", set), key) << set[0];
}

TEST(AxisymmetricCase, NamesTheFirstKeyThatIsNotAxisymmetric) {
  struct Refusal {
    std::string text;
    std::vector<std::string> set;
    std::string key;
  };
  const std::vector<Refusal> refusals = {
      {kDisk, {"mesh.scale=[1.0, 1.2, 1.0]"}, "mesh.scale"},
      {kDisk, {"load.0.center=[0.0, 2.0, 0.0]"}, "load[0].center"},
      {kDisk, {"load.0.direction=[1.0, 0.0, 0.0]"}, "load[0].direction"},
      {kDisk, {"load.0.radius=40.0"}, "load[0].radius"},
      {kDisk, {"load.0.type=\"patch_force\""}, "load[0].type"},
      {kDisk, {"constraints.pressure=0.01"}, "constraints.pressure"},
      {kDisk,
       {"boundary.0.condition=\"pinned\"", "continuation.parameter=\"material.kB\"",
        "continuation.values=[20.0]"},
       "continuation.parameter"},
      {kAnnulus, {"boundary.1.direction=[0.0, 1.0, 0.0]"}, "boundary[1].direction"},
      {kAnnulus, {"boundary.0.direction=[0.0, 0.1, 1.0]"}, "boundary[0].direction"},
      {kAnnulus, {"constraints.area=\"global\"", "constraints.tension=0.0"}, "constraints.area"},
      {kAnnulus, {"boundary.1.slide=true"}, "boundary[1].slide"},
      {kAnnulus, {"boundary.0.slide=true"}, "boundary[0].slide"},
      {kDisk, {"boundary.0.condition=\"pinned\"", "boundary.0.slide=true"}, "constraints.area"},
  };
  for (const auto& r : refusals) {
    std::string set;
    for (const auto& s : r.set) set += s + " ";
    EXPECT_EQ(refused_key(r.text, r.set), r.key) << set;
  }
}

}  // namespace
