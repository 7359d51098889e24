#pragma once
// What every section's parser shares: the key lines recorded in the Case, the mapping of
// an allowed string to its enum value, and the rule for names that become file or column
// names.

#include <string>
#include <utility>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/key_schema.h"

namespace memshell::model {

struct Case;

/// Record the line of every key given in s (and of the table) in c.lines.
void record_lines(const Section& s, Case& c);

/// The enum value of an allowed string (the schema has already refused any other).
template <class E>
E enum_of(const std::string& v, const std::vector<std::pair<const char*, E>>& map) {
  for (const auto& [name, e] : map)
    if (v == name) return e;
  throw Error("internal error: unmapped value '" + v + "'");
}

/// Letters, digits and '_' (and '-', '.' if allow_dot_dash); not empty, "." or "..".
bool valid_name(const std::string& n, bool allow_dot_dash);

}  // namespace memshell::model
