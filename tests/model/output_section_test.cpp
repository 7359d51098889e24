// [output] fields: only the point data a run writes are accepted; `tension` and `regions`,
// which no run writes, are refused with the key named.
#include <gtest/gtest.h>

#include <string>

#include "memshell/core/error.h"
#include "memshell/model/case_file.h"

namespace memshell::model {
namespace {

const char* kSphere = R"([mesh]
generator = "icosphere"
radius = 10.0
level = 1

[material]
kB = 20.0
)";

TEST(OutputSection, WrittenFieldsAreAccepted) {
  const LoadedCase lc = load_case_from_string(
      kSphere, "test.toml", {"output.fields=[\"displacement\", \"H\", \"K\", \"H0\", \"normal\"]"});
  EXPECT_EQ(lc.model.output.fields.size(), 5u);
}

TEST(OutputSection, FieldsThatAreNeverWrittenAreRefused) {
  for (const char* field : {"tension", "regions"}) {
    try {
      load_case_from_string(kSphere, "test.toml",
                            {std::string("output.fields=[\"H\", \"") + field + "\"]"});
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "output.fields") << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace memshell::model
