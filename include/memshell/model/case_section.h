#pragma once
// [case]: the case name and description; its schema and its parser.

#include <string>

#include "memshell/model/key_schema.h"

namespace memshell::model {

struct Case;

SectionSchema case_section_schema();
/// Name (default: the stem of `file`) and description into c; records the keys' lines.
void parse_case_section(const Section& s, const std::string& file, Case& c);

}  // namespace memshell::model
