#include "memshell/model/section_helpers.h"

#include <cctype>

#include "memshell/model/case.h"

namespace memshell::model {

void record_lines(const Section& s, Case& c) {
  for (const auto& k : s.given_keys()) c.lines[s.key_path(k)] = s.line(k);
  if (s.present()) c.lines[s.where()] = s.table_line();
}

bool valid_name(const std::string& n, bool allow_dot_dash) {
  if (n.empty()) return false;
  for (char c : n) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
                    (allow_dot_dash && (c == '-' || c == '.'));
    if (!ok) return false;
  }
  return n != "." && n != "..";
}

}  // namespace memshell::model
