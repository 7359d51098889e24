#include "memshell/scene/term_set.h"

#include <algorithm>

namespace memshell::scene {

std::vector<std::string> TermSet::names() const {
  std::vector<std::string> names;
  for (const auto& b : bindings_) {
    const std::string n = b.term->name();
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  return names;
}

}  // namespace memshell::scene
