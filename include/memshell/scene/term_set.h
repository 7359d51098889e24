#pragma once
// The physics terms of a scene in assembly order, each bound to the elements it acts on
// (all surface elements, or a rim's boundary edges, or a load's region). The section
// factories (membrane_terms.h, stabilisation_terms.h, rim_terms.h, load_terms.h,
// local_area_terms.h) add to it; the Scene owns it and builds its Assembler from it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "memshell/assembly/problem.h"
#include "memshell/physics/term.h"

namespace memshell::scene {

class TermSet {
 public:
  /// Takes t, binds it to `elements` (all of its domain if empty) and returns it typed, so
  /// the factory keeps a handle for the numbers a continuation changes.
  template <class T>
  T* add(std::unique_ptr<T> t, std::optional<std::vector<int>> elements = {}) {
    T* raw = t.get();
    bindings_.push_back({raw, std::move(elements)});
    terms_.push_back(std::move(t));
    return raw;
  }
  const std::vector<assembly::TermBinding>& bindings() const { return bindings_; }
  /// The distinct term names in assembly order (summary.json active_terms).
  std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<physics::Term>> terms_;
  std::vector<assembly::TermBinding> bindings_;
};

}  // namespace memshell::scene
