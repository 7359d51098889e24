// summary.json and history.csv: parse back with nlohmann, every docs/design.md field present,
// consistent CSV columns, atomic replacement, and no NaN/inf ever written.
#include "memshell/output/run_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "memshell/core/error.h"
#include "memshell/version.h"

namespace memshell::output {
namespace {

StepRecord step(int i) {
  StepRecord s;
  s.step = i;
  s.parameter = 0.5 * i;
  s.energy = {12.566370614359172, -3.0, 0.25, 1e-12, 9.816370614360172};
  s.area = 1256.6370614359173;
  s.volume = 4188.790204786391;
  s.residual = 3e-11;
  s.newton_iterations = 4 + i;
  s.negative_eigenvalues = 0;
  if (i > 0) s.min_eigenvalue = 0.125 * i;
  if (i > 0) s.smallest_eigenvalues = {0.125 * i, 0.5};
  s.measures = {{"tip", -0.1 * i}, {"reaction_force", 2.0 * i}};
  return s;
}

RunSummary summary() {
  RunSummary s;
  s.status = "converged";
  s.case_name = "sphere_relax";
  s.case_file = "cases/sphere_relax.toml";
  s.active_terms = {"bending", "area_constraint", "volume_constraint"};
  s.mesh = MeshSummary{642, 1280, 0, 0};
  s.dofs = 1926;
  s.steps = {step(0), step(1), step(2)};
  s.critical_points = {{2, 0.75, "limit_point", 1e-4, 0, 0.5, true}};
  s.wall_time_s = 1.5;
  s.overrides = {{"solver.tolerance", "1e-9"}};
  return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

TEST(RunWriter, SummaryHasEveryField) {
  const auto j = nlohmann::json::parse(summary_json(summary()));
  for (const char* k : {"status", "reason", "case", "active_terms", "mesh", "dofs", "steps",
                        "final", "wall_time_s", "version", "overrides"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["case"], "sphere_relax");
  EXPECT_EQ(j["version"], memshell::version_string);
  EXPECT_EQ(j["mesh"]["vertices"], 642);
  EXPECT_EQ(j["mesh"]["faces"], 1280);
  EXPECT_EQ(j["mesh"]["boundary_loops"], 0);
  EXPECT_EQ(j["mesh"]["genus"], 0);
  EXPECT_EQ(j["dofs"], 1926);
  ASSERT_EQ(j["steps"].size(), 3u);
  const auto& s = j["steps"][1];
  for (const char* k : {"parameter", "energy", "area", "volume", "residual", "newton_iterations",
                        "negative_eigenvalues", "min_eigenvalue", "measures"})
    EXPECT_TRUE(s.contains(k)) << k;
  for (const char* k : {"bending", "gaussian", "tension", "constraint", "total"})
    EXPECT_TRUE(s["energy"].contains(k)) << k;
  // Numbers round-trip exactly.
  EXPECT_EQ(s["energy"]["bending"].get<double>(), 12.566370614359172);
  EXPECT_EQ(s["measures"]["tip"].get<double>(), -0.1);
  EXPECT_TRUE(j["steps"][0]["min_eigenvalue"].is_null());
  EXPECT_TRUE(j["steps"][0]["smallest_eigenvalues"].empty());
  ASSERT_EQ(j["steps"][2]["smallest_eigenvalues"].size(), 2u);
  EXPECT_EQ(j["steps"][2]["smallest_eigenvalues"][1].get<double>(), 0.5);
  ASSERT_EQ(j["critical_points"].size(), 1u);
  EXPECT_EQ(j["critical_points"][0]["type"], "limit_point");
  EXPECT_EQ(j["critical_points"][0]["step"], 2);
  EXPECT_EQ(j["final"], j["steps"][2]);
  EXPECT_EQ(j["overrides"]["solver.tolerance"], "1e-9");
}

TEST(RunWriter, FailedRunWithoutStepsOrMesh) {
  RunSummary s;
  s.reason = "solver not available in this build";
  const auto j = nlohmann::json::parse(summary_json(s));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_TRUE(j["mesh"].is_null());
  EXPECT_TRUE(j["final"].is_null());
  EXPECT_TRUE(j["steps"].empty());
  s.status = "ok";
  EXPECT_THROW(summary_json(s), Error);
}

TEST(RunWriter, NonFiniteIsNeverWritten) {
  RunSummary s = summary();
  s.steps[1].energy.total = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(summary_json(s), Error);
  EXPECT_THROW(history_csv(s.steps), Error);
  s = summary();
  s.steps[2].measures[0].second = std::numeric_limits<double>::infinity();
  EXPECT_THROW(summary_json(s), Error);
  EXPECT_THROW(history_csv(s.steps), Error);
  s = summary();
  s.wall_time_s = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(summary_json(s), Error);
}

TEST(RunWriter, HistoryColumnsAreConsistent) {
  const auto steps = summary().steps;
  std::istringstream in(history_csv(steps));
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  EXPECT_EQ(header.size(), history_columns().size() + 2);
  EXPECT_EQ(header.front(), "step");
  EXPECT_EQ(header[header.size() - 2], "tip");
  EXPECT_EQ(header.back(), "reaction_force");
  int rows = 0;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    EXPECT_EQ(cells.size(), header.size()) << line;
    EXPECT_EQ(std::stoi(cells[0]), rows);
    EXPECT_EQ(std::stod(cells[1]), 0.5 * rows);
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  // Steps with different measures cannot share one table.
  auto bad = steps;
  bad[1].measures.pop_back();
  EXPECT_THROW(history_csv(bad), Error);
  bad = steps;
  bad[2].measures[0].first = "other";
  EXPECT_THROW(history_csv(bad), Error);
  // No steps: just the header.
  EXPECT_EQ(history_csv({}).find('\n'), history_csv({}).size() - 1);
}

TEST(RunWriter, HistoryNamesEachColumnOnceAndWritesShortestRoundTripNumbers) {
  auto steps = summary().steps;
  for (auto& s : steps) {
    s.measures = {{"area", s.area}, {"volume", 1.5}, {"tip", 0.1 + 0.2}};
    s.parameter = 0.4 * s.step;
  }
  std::istringstream in(history_csv(steps));
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  std::set<std::string> unique(header.begin(), header.end());
  EXPECT_EQ(unique.size(), header.size()) << line;
  EXPECT_EQ(header[header.size() - 3], "measure_area");
  EXPECT_EQ(header[header.size() - 2], "measure_volume");
  EXPECT_EQ(header.back(), "tip");
  EXPECT_EQ(history_measure_column("tip"), "tip");
  std::getline(in, line);
  std::getline(in, line);  // step 1: parameter 0.4
  const auto cells = split(line, ',');
  EXPECT_EQ(cells[1], "0.4");
  EXPECT_EQ(cells.back(), "0.30000000000000004");  // 0.1 + 0.2 is not 0.3: kept exact
  EXPECT_EQ(std::stod(cells.back()), 0.1 + 0.2);
}

TEST(RunWriter, WritesFilesAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / "memshell_run_writer_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_summary(dir / "summary.json", summary());
  write_history(dir / "history.csv", summary().steps);
  RunSummary s2 = summary();
  s2.status = "failed";
  write_summary(dir / "summary.json", s2);  // replaces
  std::ifstream in(dir / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in)["status"], "failed");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2);  // no temp files left behind
  // A failed write leaves the old file intact.
  RunSummary bad = summary();
  bad.steps[0].area = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_summary(dir / "summary.json", bad), Error);
  std::ifstream in2(dir / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in2)["status"], "failed");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace memshell::output
