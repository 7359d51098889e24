// docs/case-reference.md is generated from the key declarations; this test fails when
// the checked-in file is stale. Regenerate with
//   MEMSHELL_UPDATE_DOCS=1 build/<dir>/tests/test_model --gtest_filter=CaseReference.*
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "memshell/model/case_file.h"

namespace memshell::model {
namespace {

TEST(CaseReference, DocMatchesSchema) {
  const std::string path = std::string(MEMSHELL_SOURCE_DIR) + "/docs/case-reference.md";
  const std::string expected = case_reference_markdown();
  if (std::getenv("MEMSHELL_UPDATE_DOCS")) {
    std::ofstream(path, std::ios::binary) << expected;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " is missing; run with MEMSHELL_UPDATE_DOCS=1";
  std::ostringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == expected)
      << path << " is out of date with the case-file schema; regenerate it with "
      << "MEMSHELL_UPDATE_DOCS=1 test_model --gtest_filter=CaseReference.*";
}

TEST(CaseReference, EveryKeyHasHelpAndEveryDefaultParses) {
  for (const auto& s : case_schema()) {
    for (const auto& k : s.keys) {
      EXPECT_FALSE(k.help.empty()) << s.path << "." << k.name;
      EXPECT_FALSE(k.required && !k.default_value.empty()) << s.path << "." << k.name;
    }
    // Constructing a Section parses every default value.
    EXPECT_NO_THROW(Section(nullptr, s, "x.toml", s.path)) << s.path;
  }
}

TEST(CaseReference, MentionsKbIsTwiceKappa) {
  EXPECT_NE(case_reference_markdown().find("kB = 2κ"), std::string::npos);
}

}  // namespace
}  // namespace memshell::model
