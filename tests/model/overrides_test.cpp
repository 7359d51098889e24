// --set overrides: TOML value syntax, dotted paths (with array indices), unknown paths
// rejected by the schema like keys in the file, and recorded for summary.json.
#include "memshell/model/overrides.h"

#include <gtest/gtest.h>

#include "memshell/core/error.h"
#include "memshell/model/case_file.h"

namespace memshell::model {
namespace {

const char* kCase = R"([mesh]
generator = "icosphere"
radius = 10.0
level = 2

[material]
kB = 20.0

[constraints]
area = "global"
volume = "fixed"

[[measure]]
type = "area"
)";

TEST(Overrides, SplitPaths) {
  EXPECT_EQ(split_key_path("a.b.c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(split_key_path("load[1].value"), (std::vector<std::string>{"load", "1", "value"}));
  EXPECT_EQ(split_key_path("load.1.value"), (std::vector<std::string>{"load", "1", "value"}));
}

TEST(Overrides, ValuesOfEveryKind) {
  const LoadedCase lc = load_case_from_string(
      kCase, "t.toml",
      {"solver.tolerance=1e-9", "mesh.fit=control", "mesh.scale=[1.2, 1.0, 1.0]",
       "solver.line_search=false", "mesh.level=3", "case.name=\"renamed\"",
       "output.formats=[\"ply\", \"stl\"]", "measure[0].name=A"});
  const Case& c = lc.model;
  EXPECT_EQ(c.solver.tolerance, 1e-9);
  EXPECT_EQ(c.mesh.fit, MeshSpec::Fit::control);
  EXPECT_EQ(c.mesh.scale, Eigen::Vector3d(1.2, 1.0, 1.0));
  EXPECT_FALSE(c.solver.line_search);
  EXPECT_EQ(c.mesh.level, 3);
  EXPECT_EQ(c.name, "renamed");
  EXPECT_EQ(c.output.formats, (std::vector<std::string>{"ply", "stl"}));
  EXPECT_EQ(c.measures[0].name, "A");
  ASSERT_EQ(lc.overrides.size(), 8u);
  EXPECT_EQ(lc.overrides[0].key, "solver.tolerance");
  EXPECT_EQ(lc.overrides[0].value, "1e-9");
}

TEST(Overrides, CreatesSectionsAndEntries) {
  const Case c = load_case_from_string(kCase, "t.toml",
                                       {"constraints.pressure=0.0", "measure.1.type=\"volume\""})
                     .model;
  ASSERT_EQ(c.measures.size(), 2u);
  EXPECT_EQ(c.measures[1].type, "volume");
}

TEST(Overrides, UnknownPathRejectedBySchema) {
  try {
    load_case_from_string(kCase, "t.toml", {"solver.tolerence=1e-9"});
    FAIL() << "accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "solver.tolerence");
    EXPECT_NE(std::string(e.what()).find("did you mean 'tolerance'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--set"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 0);  // not a line of the file
  }
  try {
    load_case_from_string(kCase, "t.toml", {"material.kB=-3"});
    FAIL() << "accepted kB < 0";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "material.kB");
    EXPECT_EQ(e.line(), 7);  // where the file sets the key that --set replaced
    EXPECT_NE(std::string(e.what()).find("--set"), std::string::npos) << e.what();
  }
}

TEST(Overrides, MalformedOverrides) {
  EXPECT_THROW(parse_override("solver.tolerance"), InputError);
  EXPECT_THROW(parse_override("=3"), InputError);
  EXPECT_THROW(parse_override("solver..tolerance=3"), InputError);
  EXPECT_THROW(load_case_from_string(kCase, "t.toml", {"solver.tolerance=1e-9 x"}), InputError);
  EXPECT_THROW(load_case_from_string(kCase, "t.toml", {"material.kB.x=1"}), InputError);
  EXPECT_THROW(load_case_from_string(kCase, "t.toml", {"measure.5.type=\"area\""}), InputError);
  EXPECT_THROW(load_case_from_string(kCase, "t.toml", {"measure.x=1"}), InputError);
}

}  // namespace
}  // namespace memshell::model
