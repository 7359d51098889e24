#pragma once
// Case files: TOML -> validated Case. Each section declares its keys (case_schema) and
// parses its own table; everything that can be checked without the mesh is checked here,
// before any work starts, and reported as InputError with file, dotted key and line.
// Checks that need the mesh (selectors that match nothing, a volume constraint on an
// open surface) are the scene's (scene/validate_case_mesh.h).

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "memshell/model/case.h"
#include "memshell/model/key_schema.h"
#include "memshell/model/overrides.h"

namespace memshell::model {

/// A case as read: the validated model plus the (overridden) TOML table it came from,
/// so a continuation step can re-parse it with the ramped key set to a new value.
struct LoadedCase {
  Case model;
  toml::table table;
  std::string file;
  std::vector<Override> overrides;
};

/// Every section's declarations, in documentation order ("" = the top level).
std::vector<SectionSchema> case_schema();

/// Parse and validate a case table.
/// @param[in] table  parsed TOML (with overrides applied)
/// @param[in] file   case file path: messages name it; mesh.file is resolved against its
///                   directory and must exist
Case parse_case(const toml::table& table, const std::string& file);

/// Read a case file, apply `--set` arguments ("key.path=value") and validate.
/// Throws InputError on a TOML syntax error (with line), a bad override or a bad case.
LoadedCase load_case(const std::string& file, const std::vector<std::string>& set_arguments = {});

/// Same from text (tests, generated cases); `file` is used for messages and mesh paths.
LoadedCase load_case_from_string(const std::string& text, const std::string& file,
                                 const std::vector<std::string>& set_arguments = {});

/// The case at continuation step `step` (0-based into model.continuation.values): with a
/// ramped parameter, the table is re-parsed with that key set to the step's value; loads
/// with a ramp take their magnitude at the step's load factor.
Case case_at_step(const LoadedCase& loaded, std::size_t step);


/// docs/case-reference.md, generated from case_schema().
std::string case_reference_markdown();

}  // namespace memshell::model
