#pragma once
// [output]: what a run writes; the schema and the parser.

#include <string>
#include <vector>

#include "memshell/model/key_schema.h"

namespace memshell::model {

/// [output]
struct OutputSettings {
  std::string directory;             ///< "" = out/<case name>
  std::vector<std::string> formats;  ///< final mesh: obj, ply, stl
  int every = 1;   ///< write steps/*.vtp every N converged steps (the last one always)
  int refine = 1;  ///< subdivision levels of the written limit-surface mesh
  std::vector<std::string> fields;
  bool modes = false;  ///< the smallest eigenmodes as point data mode_0, mode_1, ... in steps/*.vtp
};

SectionSchema output_schema();
OutputSettings parse_output(const Section& s);

}  // namespace memshell::model
