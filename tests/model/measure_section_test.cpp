// [[measure]] entries read as their type declares (measures/measure_registry.h): the type's
// own parameters with their defaults, another type's key and an unread component refused,
// the selector each type needs required, names unique.
#include "memshell/model/measure_section.h"

#include <gtest/gtest.h>

#include <string>

#include "memshell/core/error.h"
#include "memshell/model/case_file.h"

namespace memshell::model {
namespace {

const std::string kCase = R"([mesh]
generator = "disk"
radius = 20.0
edge_length = 5.0

[material]
kB = 20.0
)";

Case with_measure(const std::string& entry) {
  return load_case_from_string(kCase + "\n[[measure]]\n" + entry, "m.toml").model;
}

std::string refusal(const std::string& entry) {
  try {
    with_measure(entry);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(MeasureSection, ATypeReadsItsOwnParametersWithTheirDefaults) {
  const Case c = with_measure("type = \"tube_radius\"\nabove_base = 3.0\n");
  ASSERT_EQ(c.measures.size(), 1u);
  const Measure& m = c.measures[0];
  EXPECT_EQ(m.type, "tube_radius");
  EXPECT_EQ(m.name, "tube_radius");
  EXPECT_EQ(m.values.size(), 2u);
  EXPECT_EQ(m.value("above_base"), 3.0);
  EXPECT_EQ(m.value("below_tip"), 0.0);
  EXPECT_THROW(m.value("fraction"), Error);
  const Case r = with_measure("type = \"rim_asymmetry\"\nloop = \"outer\"\nmode = 3\n");
  EXPECT_EQ(r.measures[0].value("mode"), 3.0);
  EXPECT_EQ(r.measures[0].value("offset"), 1.0);
  const Case d = with_measure("type = \"displacement\"\npoint = [0, 0, 0]\ncomponent = \"x\"\n");
  EXPECT_EQ(d.measures[0].component, Measure::Component::x);
  EXPECT_TRUE(d.measures[0].values.empty());
}

TEST(MeasureSection, AnotherTypesKeyIsRefusedNamingTheKey) {
  const std::string e = refusal("type = \"max_H\"\nfraction = 0.2\n");
  EXPECT_NE(e.find("measure[0].fraction"), std::string::npos) << e;
  EXPECT_NE(e.find("does not apply to a max_H measure"), std::string::npos) << e;
  EXPECT_NE(refusal("type = \"area\"\ncomponent = \"x\"\n").find("measure[0].component"),
            std::string::npos);
  // A parameter's range is its declaration's.
  EXPECT_NE(refusal("type = \"footprint_radius\"\nloop = \"outer\"\nfraction = 1.5\n")
                .find("measure[0].fraction"),
            std::string::npos);
}

TEST(MeasureSection, EachTypeGetsTheSelectorItNeeds) {
  EXPECT_NE(refusal("type = \"displacement\"\n").find("measure[0]"), std::string::npos);
  EXPECT_NE(refusal("type = \"displacement\"\nloop = \"outer\"\n").find("taken at one vertex"),
            std::string::npos);
  EXPECT_NE(refusal("type = \"footprint_radius\"\n").find("needs the rim as loop"),
            std::string::npos);
  EXPECT_NE(refusal("type = \"neck_offset\"\nloop = 0\n").find("takes its axis"),
            std::string::npos);
  EXPECT_NE(refusal("type = \"reaction_force\"\n").find("measure[0]"), std::string::npos);
  EXPECT_EQ(refusal("type = \"reaction_force\"\nloop = \"outer\"\n"), "accepted");
  EXPECT_EQ(refusal("type = \"max_H\"\nloop = \"outer\"\n"), "accepted");  // not read
}

TEST(MeasureSection, TypesAreTheRegisteredOnesAndNamesAreUnique) {
  EXPECT_NE(refusal("type = \"max_h\"\n").find("max_H"), std::string::npos);
  EXPECT_NE(refusal("type = \"area\"\n\n[[measure]]\ntype = \"area\"\n").find("already exists"),
            std::string::npos);
}

}  // namespace
}  // namespace memshell::model
