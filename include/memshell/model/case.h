#pragma once
// The case model: plain, validated structs filled from a case file by parse_case()
// (case_file.h). Every field carries the unit of the case file (nm, pN, pN nm, pN/nm,
// pN/nm^2). Each section's struct, schema and parser live in <section>_section.h; keys and
// defaults are documented in docs/case-reference.md, generated from the same declarations
// that parse them.

#include <map>
#include <string>
#include <vector>

#include "memshell/model/boundary_section.h"
#include "memshell/model/constraints_section.h"
#include "memshell/model/continuation_section.h"
#include "memshell/model/load_section.h"
#include "memshell/model/material_section.h"
#include "memshell/model/measure_section.h"
#include "memshell/model/mesh_section.h"
#include "memshell/model/output_section.h"
#include "memshell/model/solver_section.h"

namespace memshell::model {

struct Case {
  std::string name;
  std::string description;
  std::string file;  ///< case file path as given
  MeshSpec mesh;
  Material material;
  Constraints constraints;
  std::vector<BoundaryCondition> boundaries;
  std::vector<Load> loads;
  Continuation continuation;
  SolverSettings solver;
  OutputSettings output;
  std::vector<Measure> measures;
  /// Line of every key given in the file, by dotted path ("constraints.volume"), for
  /// errors found later (e.g. once the mesh is known).
  std::map<std::string, int> lines;
  int line(const std::string& dotted_key) const {
    auto it = lines.find(dotted_key);
    return it == lines.end() ? 0 : it->second;
  }
};

}  // namespace memshell::model
