#include "memshell/model/case_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

namespace {

namespace fs = std::filesystem;

}  // namespace

SectionSchema case_section_schema() {
  SectionSchema s{.path = "case",
                  .help =
                      "What the case is; the name names the default output "
                      "directory `out/<name>`."};
  s.keys = {
      {.name = "name",
       .kinds = kind_string,
       .help = "Case name (letters, digits, `_`, `-`, `.`); default: the file name without "
               "extension"},
      {.name = "description",
       .kinds = kind_string,
       .default_value = "\"\"",
       .help = "Free text, copied to summary.json"},
  };
  return s;
}

void parse_case_section(const Section& s, const std::string& file, Case& c) {
  record_lines(s, c);
  c.name = s.has("name") ? s.string("name") : fs::path(file).stem().string();
  if (!valid_name(c.name, true))
    s.fail("name", "case name '" + c.name +
                       "' may contain only letters, digits, '_', '-' and '.' (it names the "
                       "output directory)");
  c.description = s.string("description");
}

}  // namespace memshell::model
