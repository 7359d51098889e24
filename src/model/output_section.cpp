#include "memshell/model/output_section.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/model/case.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

SectionSchema output_schema() {
  SectionSchema s{.path = "output",
                  .help = "Always written: summary.json, history.csv, result.pvd + steps/*.vtp."};
  s.keys = {
      {.name = "directory",
       .kinds = kind_string,
       .help = "Output directory (default `out/<case name>`; `--out` overrides)"},
      {.name = "formats",
       .kinds = kind_string_array,
       .default_value = "[\"obj\"]",
       .help = "Formats of the final deformed mesh",
       .allowed = {"obj", "ply", "stl"}},
      {.name = "every",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Write steps/*.vtp every N converged steps (the last always)",
       .min = 1.0},
      {.name = "refine",
       .kinds = kind_integer,
       .default_value = "1",
       .help = "Subdivision levels of the written limit-surface mesh",
       .min = 0.0,
       .max = 5.0},
      {.name = "fields",
       .kinds = kind_string_array,
       .default_value = "[\"displacement\", \"H\", \"K\", \"H0\", \"normal\"]",
       .help = "Point data in the .vtp files",
       .allowed = {"displacement", "H", "K", "H0", "normal"}},
      {.name = "modes",
       .kinds = kind_boolean,
       .default_value = "false",
       .help = "Write the smallest eigenmodes of the constrained Hessian (`solver.eigenvalues` "
               "of them) as point data `mode_0`, `mode_1`, ... (displacement of the limit "
               "surface, largest component 1) in steps/*.vtp"},
  };
  return s;
}

OutputSettings parse_output(const Section& s) {
  OutputSettings o;
  if (s.has("directory")) o.directory = s.string("directory");
  o.formats = s.strings("formats");
  o.every = s.integer("every");
  o.refine = s.integer("refine");
  o.fields = s.strings("fields");
  o.modes = s.boolean("modes");
  return o;
}

}  // namespace memshell::model
