// Case-file validation: every class of mistake gives an InputError naming file, dotted
// key and line; good cases parse into the expected model.
#include "memshell/model/case_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "memshell/core/error.h"

namespace memshell::model {
namespace {

const char* kGood = R"([case]
name = "patch"
description = "a disk"

[mesh]
generator = "disk"
radius = 50.0
edge_length = 5.0

[material]
kB = 40.0
kG = -20.0

[constraints]
area = "local"
tension = 0.01

[[boundary]]
loop = "outer"
condition = "clamped"

[[load]]
type = "point_force"
point = [0.0, 0.0, 0.0]
ramp = [0.0, 10.0]
direction = [0.0, 0.0, 2.0]

[continuation]
steps = 4

[[measure]]
type = "displacement"
name = "tip"
point = [0, 0, 0]
)";

struct Where {
  std::string key;
  int line;
};

/// Parse text and return the InputError's key and line; fails the test if it parses.
Where error_of(const std::string& text, const std::string& must_contain = "",
               const std::vector<std::string>& set = {}) {
  try {
    load_case_from_string(text, "test.toml", set);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.toml") << e.what();
    if (!must_contain.empty()) {
      EXPECT_NE(std::string(e.what()).find(must_contain), std::string::npos) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find("test.toml"), std::string::npos) << e.what();
    return {e.key(), e.line()};
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {"", -1};
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return text.replace(p, from.size(), to);
}

TEST(CaseFile, GoodCaseParses) {
  const LoadedCase lc = load_case_from_string(kGood, "dir/test.toml");
  const Case& c = lc.model;
  EXPECT_EQ(c.name, "patch");
  EXPECT_EQ(c.description, "a disk");
  EXPECT_EQ(c.mesh.generator, MeshSpec::Generator::disk);
  EXPECT_EQ(c.mesh.radius, 50.0);
  EXPECT_EQ(c.mesh.edge_length, 5.0);
  EXPECT_EQ(c.mesh.fit, MeshSpec::Fit::normal);
  EXPECT_EQ(c.material.kB, 40.0);
  EXPECT_EQ(c.material.kG, -20.0);
  EXPECT_EQ(c.material.H0, 0.0);
  EXPECT_EQ(c.constraints.area, Constraints::Area::local);
  EXPECT_EQ(c.constraints.tension, 0.01);
  ASSERT_EQ(c.boundaries.size(), 1u);
  EXPECT_EQ(c.boundaries[0].where.kind, RegionSelector::Kind::loop_name);
  EXPECT_EQ(c.boundaries[0].where.name, "outer");
  EXPECT_EQ(c.boundaries[0].where.line, 19);
  ASSERT_EQ(c.loads.size(), 1u);
  EXPECT_EQ(c.loads[0].type, Load::Type::point_force);
  EXPECT_EQ(c.loads[0].direction, Eigen::Vector3d(0, 0, 1));
  ASSERT_TRUE(c.loads[0].ramp);
  EXPECT_EQ(c.continuation.values, (std::vector<double>{0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(c.solver.tolerance, 1e-10);
  EXPECT_EQ(c.solver.max_iterations, 50);
  EXPECT_TRUE(c.solver.line_search);
  EXPECT_EQ(c.output.formats, std::vector<std::string>{"obj"});
  ASSERT_EQ(c.measures.size(), 1u);
  EXPECT_EQ(c.measures[0].name, "tip");
  EXPECT_EQ(c.line("material.kB"), 11);
  EXPECT_EQ(c.line("constraints.tension"), 16);
  EXPECT_EQ(case_at_step(lc, 1).loads[0].value, 5.0);
  EXPECT_EQ(case_at_step(lc, 3).loads[0].value, 10.0);
}

TEST(CaseFile, DefaultNameIsFileStem) {
  const Case c =
      load_case_from_string(replace(kGood, "name = \"patch\"\n", ""), "a/my_case.toml").model;
  EXPECT_EQ(c.name, "my_case");
}

TEST(CaseFile, UnknownKeyNamesLineAndSuggestion) {
  const Where w = error_of(replace(kGood, "kG = -20.0", "kg = -20.0"), "did you mean 'kG'");
  EXPECT_EQ(w.key, "material.kg");
  EXPECT_EQ(w.line, 12);
  const Where w2 = error_of(replace(kGood, "[continuation]\nsteps = 4", "[continuation]\nstep = 4"),
                            "did you mean 'steps'");
  EXPECT_EQ(w2.key, "continuation.step");
  EXPECT_EQ(w2.line, 29);
}

TEST(CaseFile, UnknownSectionNamesLine) {
  const Where w =
      error_of(std::string(kGood) + "\n[solvr]\ntolerance = 1e-8\n", "did you mean 'solver'");
  EXPECT_EQ(w.key, "solvr");
  EXPECT_EQ(w.line, 36);
}

TEST(CaseFile, UnknownKeyInArrayEntry) {
  const Where w = error_of(replace(kGood, "condition = \"clamped\"", "conditon = \"clamped\""),
                           "did you mean 'condition'");
  EXPECT_EQ(w.key, "boundary[0].conditon");
  EXPECT_EQ(w.line, 20);
}

TEST(CaseFile, WrongType) {
  const Where w = error_of(replace(kGood, "kB = 40.0", "kB = \"forty\""), "expected number");
  EXPECT_EQ(w.key, "material.kB");
  EXPECT_EQ(w.line, 11);
  const Where w2 =
      error_of(replace(kGood, "point = [0.0, 0.0, 0.0]", "point = [0.0, 0.0]"), "[x, y, z]");
  EXPECT_EQ(w2.key, "load[0].point");
  EXPECT_EQ(w2.line, 24);
  const Where w3 = error_of(std::string(kGood) + "[solver]\nmax_iterations = 2.5\n", "integer");
  EXPECT_EQ(w3.key, "solver.max_iterations");
  EXPECT_EQ(w3.line, 36);
}

TEST(CaseFile, MissingMesh) {
  const std::string no_mesh = "[material]\nkB = 1.0\n";
  EXPECT_EQ(error_of(no_mesh, "missing required key 'mesh'").key, "mesh");
  const Where w = error_of("[mesh]\nfit = \"control\"\n[material]\nkB = 1.0\n", "no mesh");
  EXPECT_EQ(w.key, "mesh");
  EXPECT_EQ(w.line, 1);
  const Where w2 = error_of("[mesh]\nfile = \"nope.stl\"\n[material]\nkB = 1.0\n", "not found");
  EXPECT_EQ(w2.key, "mesh.file");
  EXPECT_EQ(w2.line, 2);
}

TEST(CaseFile, AMeshFileThatIsADirectoryIsNamedAsOne) {
  // A directory is not "not found": the message says what the path is.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("memshell_case_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir / "scan.obj");
  const std::string case_file = (dir / "case.toml").string();
  try {
    load_case_from_string("[mesh]\nfile = \"scan.obj\"\n[material]\nkB = 1.0\n", case_file, {});
    ADD_FAILURE() << "a directory as mesh.file was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.key(), "mesh.file");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(what.find("case.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("scan.obj' is a directory"), std::string::npos) << what;
    EXPECT_EQ(what.find("not found"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

TEST(CaseFile, GeneratorParameters) {
  const Where w = error_of(replace(kGood, "radius = 50.0", "inner = 50.0"),
                           "does not apply to generator 'disk'");
  EXPECT_EQ(w.key, "mesh.inner");
  EXPECT_EQ(w.line, 7);
  const Where w2 =
      error_of(replace(kGood, "edge_length = 5.0\n", ""), "missing required key 'edge_length'");
  EXPECT_EQ(w2.key, "mesh.edge_length");
  EXPECT_EQ(w2.line, 5);
  EXPECT_EQ(error_of(replace(kGood, "\"disk\"", "\"disc\""), "did you mean \"disk\"").key,
            "mesh.generator");
}

TEST(CaseFile, OutOfRange) {
  const Where w = error_of(replace(kGood, "kB = 40.0", "kB = -1.0"), "must be >= 0");
  EXPECT_EQ(w.key, "material.kB");
  EXPECT_EQ(w.line, 11);
  const Where w2 = error_of(replace(kGood, "tension = 0.01", "tension = -0.01"), "must be >= 0");
  EXPECT_EQ(w2.key, "constraints.tension");
  EXPECT_EQ(w2.line, 16);
  const Where w3 = error_of(replace(kGood, "steps = 4", "steps = 0"), "must be >= 1");
  EXPECT_EQ(w3.key, "continuation.steps");
  EXPECT_EQ(w3.line, 29);
  EXPECT_EQ(error_of(replace(kGood, "kB = 40.0", "kB = nan"), "finite").key, "material.kB");
}

TEST(CaseFile, MissingRequiredKeyInEntry) {
  const Where w =
      error_of(replace(kGood, "condition = \"clamped\"\n", ""), "missing required key 'condition'");
  EXPECT_EQ(w.key, "boundary[0].condition");
  EXPECT_EQ(w.line, 18);
  const Where w2 = error_of(replace(kGood, "kB = 40.0\n", ""), "missing required key 'kB'");
  EXPECT_EQ(w2.key, "material.kB");
  EXPECT_EQ(w2.line, 10);
}

TEST(CaseFile, ContradictoryKeys) {
  EXPECT_EQ(error_of(replace(kGood, "area = \"local\"", "area = \"global\""), "contradict").key,
            "constraints.tension");
  EXPECT_EQ(error_of(replace(kGood, "tension = 0.01", "volume = \"fixed\"\npressure = 1e-3"),
                     "contradict")
                .key,
            "constraints.pressure");
  EXPECT_EQ(error_of(replace(kGood, "ramp = [0.0, 10.0]", "ramp = [0.0, 10.0]\nvalue = 3.0"),
                     "exactly one")
                .key,
            "load[0].ramp");
  EXPECT_EQ(
      error_of(replace(kGood, "point = [0.0, 0.0, 0.0]", "center = [0.0, 0.0, 0.0]\nradius = 3.0"),
               "point_force acts at one vertex")
          .key,
      "load[0].center");
  EXPECT_EQ(error_of(replace(kGood, "loop = \"outer\"", "loop = \"outer\"\npoint = [1, 0, 0]"),
                     "only one region")
                .key,
            "boundary[0].point");
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"clamped\"\nangle_deg = 10.0"),
                     "only to condition = \"slope\"")
                .key,
            "boundary[0].angle_deg");
  EXPECT_EQ(error_of(std::string(kGood) + "[[boundary]]\nloop = \"outer\"\ncondition = \"free\"\n",
                     "already has a condition")
                .line,
            36);
  EXPECT_EQ(error_of(replace(kGood, "kG = -20.0",
                             "H0 = 0.1\n[material.H0_field]\ntype = \"disk_tanh\"\n"
                             "radius = 5.0\nwidth = 1.0\nvalue_inside = 0.1"),
                     "not both")
                .key,
            "material.H0");
}

TEST(CaseFile, RimEnforcement) {
  // Default: penalty alone; "augmented" with its tolerance; strict checks of both keys.
  const auto plain = load_case_from_string(kGood, "test.toml", {}).model;
  EXPECT_FALSE(plain.boundaries[0].augmented);
  const auto al = load_case_from_string(
                      replace(kGood, "condition = \"clamped\"",
                              "condition = \"clamped\"\nenforcement = \"augmented\"\n"
                              "penalty = 10.0\ntolerance = 1e-5"),
                      "test.toml", {})
                      .model;
  EXPECT_TRUE(al.boundaries[0].augmented);
  EXPECT_EQ(al.boundaries[0].tolerance, 1e-5);
  EXPECT_EQ(load_case_from_string(kGood, "test.toml",
                                  {"boundary.0.enforcement=\"augmented\""})
                .model.boundaries[0]
                .tolerance,
            1e-4);
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"clamped\"\ntolerance = 1e-5"),
                     "enforcement = \"augmented\"")
                .key,
            "boundary[0].tolerance");
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"clamped\"\nenforcement = \"lagrange\""))
                .key,
            "boundary[0].enforcement");
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"free\"\nenforcement = \"augmented\""),
                     "free edge")
                .key,
            "boundary[0].enforcement");
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"clamped\"\nenforcement = \"augmented\"\n"
                             "tolerance = 0.0"))
                .key,
            "boundary[0].tolerance");
  // position_penalty: the position's stiffness alone; positive; not on a free edge.
  EXPECT_FALSE(plain.boundaries[0].position_penalty.has_value());
  EXPECT_EQ(load_case_from_string(kGood, "test.toml", {"boundary.0.position_penalty=1000.0"})
                .model.boundaries[0]
                .position_penalty.value_or(0.0),
            1000.0);
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"clamped\"\nposition_penalty = -1.0"))
                .key,
            "boundary[0].position_penalty");
  EXPECT_EQ(error_of(replace(kGood, "condition = \"clamped\"",
                             "condition = \"free\"\nposition_penalty = 10.0"),
                     "free edge")
                .key,
            "boundary[0].position_penalty");
}

TEST(CaseFile, StabilisationKeys) {
  // No [material.stabilisation]: no entry (the scene's defaults). mu is optional in it, the
  // projection defaults to none, and a wrong projection names its key.
  EXPECT_FALSE(load_case_from_string(kGood, "test.toml", {}).model.material.stabilisation);
  const auto p = load_case_from_string(kGood, "test.toml",
                                       {"material.stabilisation.projection=\"tangential\""})
                     .model.material.stabilisation;
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(p->mu.has_value());
  EXPECT_EQ(p->projection, Stabilisation::Projection::tangential);
  EXPECT_EQ(p->reference, Stabilisation::Reference::previous_step);
  const auto m = load_case_from_string(kGood, "test.toml", {"material.stabilisation.mu=0.3"})
                     .model.material.stabilisation;
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->mu, 0.3);
  EXPECT_EQ(m->projection, Stabilisation::Projection::none);
  EXPECT_EQ(error_of(kGood, "", {"material.stabilisation.projection=\"normal\""}).key,
            "material.stabilisation.projection");
}

TEST(CaseFile, ContinuationParameter) {
  const std::string base = replace(kGood, "[continuation]\nsteps = 4",
                                   "[continuation]\nparameter = \"constraints.tension\"\n"
                                   "start = 0.01\nstop = 0.05\nsteps = 4");
  const LoadedCase lc = load_case_from_string(base, "test.toml");
  ASSERT_EQ(lc.model.continuation.values.size(), 5u);
  EXPECT_DOUBLE_EQ(lc.model.continuation.values[2], 0.03);
  EXPECT_DOUBLE_EQ(case_at_step(lc, 4).constraints.tension, 0.05);
  EXPECT_DOUBLE_EQ(case_at_step(lc, 0).loads[0].value, 0.0);  // ramp at load factor 0
  EXPECT_EQ(error_of(replace(base, "constraints.tension", "constraints.tensoin"), "not a key").key,
            "continuation.parameter");
  EXPECT_EQ(error_of(replace(base, "constraints.tension", "mesh.generator"), "not a number").key,
            "continuation.parameter");
  EXPECT_EQ(error_of(replace(base, "constraints.tension", "load.0.value"), "not a key").key,
            "continuation.parameter");  // the load has a ramp, not a value
  EXPECT_EQ(error_of(replace(base, "start = 0.01", "values = [1.0]\nstart = 0.01"), "not both").key,
            "continuation.start");
  EXPECT_EQ(
      error_of(replace(base, "parameter = \"constraints.tension\"\n", ""), "needs 'parameter'").key,
      "continuation.start");
}

TEST(CaseFile, SyntaxErrorHasLine) {
  const Where w = error_of("[mesh]\ngenerator = \"disk\n", "TOML syntax error");
  EXPECT_EQ(w.line, 2);
}

}  // namespace
}  // namespace memshell::model
