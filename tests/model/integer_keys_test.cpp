// Integer keys: a value the setting's int cannot hold, from the file or from --set, is an
// InputError naming the key and its allowed range; it is never narrowed into a different
// number. Array indices of dotted paths that do not fit are refused the same way.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case_file.h"
#include "memshell/model/overrides.h"

namespace memshell::model {
namespace {

const char* kDisk = R"([mesh]
generator = "disk"
radius = 50.0
edge_length = 10.0

[material]
kB = 40.0

[[boundary]]
loop = "outer"
condition = "clamped"

[[load]]
type = "point_force"
point = [0.0, 0.0, 0.0]
value = 1.0

[continuation]
steps = 2
)";

const char* kTorus = R"([mesh]
generator = "torus"
R = 20.0
r = 5.0
n_major = 24
n_minor = 12

[material]
kB = 40.0
)";

/// The InputError of loading text with set; fails the test if it loads.
InputError error_of(const std::string& text, const std::vector<std::string>& set = {}) {
  try {
    load_case_from_string(text, "test.toml", set);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("none");
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_range_error(const InputError& e, const std::string& key, const std::string& range) {
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(std::string(e.what()).find(range), std::string::npos) << e.what();
}

TEST(IntegerKeys, StepsBeyondIntFromSet) {
  expect_range_error(error_of(kDisk, {"continuation.steps=2147483648"}), "continuation.steps",
                     "[1, 1000000]");
}

TEST(IntegerKeys, LargestTomlIntegerInTheFile) {
  expect_range_error(error_of(replace(kDisk, "steps = 2", "steps = 9223372036854775807")),
                     "continuation.steps", "[1, 1000000]");
}

TEST(IntegerKeys, StepsWithinIntButBeyondTheSchedule) {
  // 2^31 - 1 fits an int, but steps + 1 parameter values of that many would not fit memory.
  expect_range_error(error_of(kDisk, {"continuation.steps=2147483647"}), "continuation.steps",
                     "[1, 1000000]");
}

TEST(IntegerKeys, MaxIterationsBeyondInt) {
  expect_range_error(error_of(kDisk, {"solver.max_iterations=4294967296"}),
                     "solver.max_iterations", "[1, 2147483647]");
}

TEST(IntegerKeys, TorusSegmentsAreNotWrapped) {
  // 2^32 + 3 would narrow to 3, a valid but different torus.
  expect_range_error(error_of(replace(kTorus, "n_major = 24", "n_major = 4294967299")),
                     "mesh.n_major", "[3, 2147483647]");
  expect_range_error(error_of(replace(kTorus, "n_minor = 12", "n_minor = -4294967296")),
                     "mesh.n_minor", "[3, 2147483647]");
}

TEST(IntegerKeys, EveryIntegerKeyOfTheSchemaRefusesTwoToThe31) {
  // Each declared integer key, set to 2^31 on a case where it applies or not: whichever
  // check comes first, the error is an InputError (never a crash or a wrapped value).
  for (const auto& section : case_schema()) {
    if (section.array || section.path.empty()) continue;
    for (const auto& k : section.keys) {
      if (!(k.kinds & kind_integer) || (k.kinds & kind_string)) continue;
      const std::string key = section.path + "." + k.name;
      EXPECT_THROW(load_case_from_string(kDisk, "test.toml", {key + "=2147483648"}), InputError)
          << key;
    }
  }
}

TEST(IntegerKeys, ValuesThatFitStillParse) {
  const LoadedCase lc = load_case_from_string(kDisk, "test.toml", {"solver.max_iterations=2147483647"});
  EXPECT_EQ(lc.model.solver.max_iterations, 2147483647);
  EXPECT_EQ(load_case_from_string(kTorus, "test.toml").model.mesh.n_major, 24);
}

TEST(IntegerKeys, ArrayIndexBeyondSizeT) {
  const InputError e = error_of(kDisk, {"load.99999999999999999999.value=1"});
  EXPECT_EQ(e.key(), "load.99999999999999999999.value") << e.what();
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  EXPECT_FALSE(array_index("99999999999999999999"));
  EXPECT_EQ(array_index("12"), std::optional<std::size_t>(12));
  EXPECT_FALSE(array_index("1x"));
}

TEST(IntegerKeys, ContinuationParameterWithAHugeIndex) {
  // The parameter names no key: refused by the schema, not by a failed number conversion.
  const InputError e = error_of(
      replace(kDisk, "steps = 2", "parameter = \"load.99999999999999999999.value\"\nstart = 0\nstop = 1"));
  EXPECT_EQ(e.key(), "continuation.parameter") << e.what();
}

}  // namespace
}  // namespace memshell::model
