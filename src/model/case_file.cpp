#include "memshell/model/case_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "memshell/core/error.h"
#include "memshell/model/case_section.h"
#include "memshell/model/section_helpers.h"

namespace memshell::model {

namespace {

SectionSchema top_schema() {
  SectionSchema s{.path = "", .help = "Sections of a case file"};
  s.keys = {
      {.name = "case", .kinds = kind_table, .help = "Name and description"},
      {.name = "mesh", .kinds = kind_table, .required = true, .help = "The membrane surface"},
      {.name = "material", .kinds = kind_table, .required = true, .help = "Bending moduli, H0"},
      {.name = "constraints", .kinds = kind_table, .help = "Area, volume, tension, pressure"},
      {.name = "boundary", .kinds = kind_table_array, .help = "Conditions on boundary loops"},
      {.name = "load", .kinds = kind_table_array, .help = "Forces, pressures, displacements"},
      {.name = "continuation", .kinds = kind_table, .help = "The ramped parameter"},
      {.name = "solver", .kinds = kind_table, .help = "Newton settings"},
      {.name = "output", .kinds = kind_table, .help = "What is written"},
      {.name = "measure", .kinds = kind_table_array, .help = "Quantities reported per step"},
  };
  return s;
}

}  // namespace

std::vector<SectionSchema> case_schema() {
  return {top_schema(),      case_section_schema(),  mesh_schema(),        material_schema(),
          h0_field_schema(), stabilisation_schema(), constraints_schema(), boundary_schema(),
          load_schema(),     continuation_schema(),  arc_length_schema(),  solver_schema(),
          output_schema(),   measure_schema()};
}

Case parse_case(const toml::table& table, const std::string& file) {
  Case c;
  c.file = file;
  const SectionSchema top_s = top_schema(), case_s = case_section_schema(), mesh_s = mesh_schema(),
                      mat_s = material_schema(), con_s = constraints_schema(),
                      bnd_s = boundary_schema(), load_s = load_schema(),
                      cont_s = continuation_schema(), sol_s = solver_schema(),
                      out_s = output_schema(), meas_s = measure_schema();
  const Section top(&table, top_s, file, "");
  parse_case_section(top.table("case", case_s), file, c);
  top.require("mesh");
  const Section mesh = top.table("mesh", mesh_s);
  record_lines(mesh, c);
  c.mesh = parse_mesh(mesh, file);
  top.require("material");
  const Section mat = top.table("material", mat_s);
  record_lines(mat, c);
  c.material = parse_material(mat, c);
  const Section con = top.table("constraints", con_s);
  record_lines(con, c);
  c.constraints = parse_constraints(con);
  c.boundaries = parse_boundaries(top.table_array("boundary", bnd_s), c);
  c.loads = parse_loads(top.table_array("load", load_s), c);
  const Section cont = top.table("continuation", cont_s);
  record_lines(cont, c);
  if (cont.present()) {
    c.continuation = parse_continuation(cont, table, c);
  } else {
    c.continuation.values = {1.0};
  }
  const Section sol = top.table("solver", sol_s);
  record_lines(sol, c);
  c.solver = parse_solver(sol);
  // The switch leaves along the crossing mode, which only the eigen analysis computes.
  if (c.continuation.branch_switch && !(c.solver.stability && c.solver.eigenvalues >= 1))
    throw InputError("continuation.branch_switch needs the eigen analysis that finds the "
                     "bifurcation and its mode (solver.stability = true, solver.eigenvalues "
                     ">= 1)",
                     file, "continuation.branch_switch", c.line("continuation.branch_switch"));
  const Section out = top.table("output", out_s);
  record_lines(out, c);
  c.output = parse_output(out);
  c.measures = parse_measures(top.table_array("measure", meas_s), c);
  return c;
}

LoadedCase load_case_from_string(const std::string& text, const std::string& file,
                                 const std::vector<std::string>& set_arguments) {
  LoadedCase lc;
  lc.file = file;
  try {
    lc.table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError("TOML syntax error: " + std::string(e.description()), file, "",
                     static_cast<int>(e.source().begin.line));
  }
  for (const auto& arg : set_arguments) {
    Override o = parse_override(arg);
    apply_override(lc.table, o);
    lc.overrides.push_back(std::move(o));
  }
  lc.model = parse_case(lc.table, file);
  return lc;
}

LoadedCase load_case(const std::string& file, const std::vector<std::string>& set_arguments) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open case file", file);
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_case_from_string(ss.str(), file, set_arguments);
}

Case case_at_step(const LoadedCase& loaded, std::size_t step) {
  const auto& k = loaded.model.continuation;
  MEMSHELL_ASSERT(step < k.values.size(), "step " << step << " out of range");
  Case c;
  double t = 1.0;
  if (k.parameter.empty()) {
    c = loaded.model;
    t = k.values.at(step);
  } else {
    toml::table table = loaded.table;
    set_key_path(table, k.parameter, toml::value<double>(k.values.at(step)), loaded.file);
    c = parse_case(table, loaded.file);
    c.continuation = k;  // the schedule itself does not change along the way
    t = k.values.size() == 1 ? 1.0 : static_cast<double>(step) / (k.values.size() - 1);
  }
  for (auto& l : c.loads) l.value = load_magnitude(l, t);
  return c;
}

std::string case_reference_markdown() {
  std::ostringstream os;
  os << "# Case file reference\n\n"
        "<!-- Generated from the key declarations in src/model/*_section.cpp,\n"
        "     src/model/region_selector.cpp and src/measures/*_measure.cpp by\n"
        "     memshell::model::case_reference_markdown().\n"
        "     Do not edit by hand: run `MEMSHELL_UPDATE_DOCS=1 build/<dir>/tests/test_model\n"
        "     --gtest_filter=CaseReference.*` after changing a key. -->\n\n"
        "A case file is TOML. `memshell run case.toml` reads it, checks every key before any "
        "work starts and reports a mistake with file, line and dotted key (exit code 2): "
        "unknown keys (with the nearest valid key), wrong types, missing required keys, values "
        "out of range, regions that select nothing and contradictory settings.\n\n"
        "Units: lengths nm, forces pN, energies pN nm, tension pN/nm, pressure pN/nm². "
        "H = (c1 + c2)/2 (a sphere of radius R has H = 1/R), w = kB (H − H0)² + kG K with "
        "**kB = 2κ**.\n\n"
        "Any key can be overridden from the command line: `--set solver.tolerance=1e-9`, "
        "`--set mesh.fit=control`, `--set load.0.value=5` (TOML value syntax; a bare word is "
        "a string; array entries by index). Overrides are validated like the file and "
        "recorded in summary.json `overrides`.\n\n"
        "Top-level sections: `[case]`, `[mesh]` (required), `[material]` (required), "
        "`[constraints]`, `[[boundary]]`, `[[load]]`, `[continuation]`, `[solver]`, "
        "`[output]`, `[[measure]]`.\n\n"
        "### Region selectors\n\n"
        "`[[boundary]]`, `[[load]]` and `[[measure]]` entries name their region with exactly "
        "one of: `loop` (boundary loop index or name), `nearest_point` (the loop nearest a "
        "point), `point` (the vertex nearest a point), `center` + `radius` (ball), `axis` + "
        "`radius` [+ `axis_point`] (cylinder), `box_min` + `box_max`, `group` (OBJ "
        "group/material), `plane_normal` [+ `plane_point`] (half space), `all = true`. They "
        "work on imported meshes as on generated ones; a region that selects nothing is an "
        "error.\n\n";
  os << schema_markdown(case_schema());
  return os.str();
}

}  // namespace memshell::model
