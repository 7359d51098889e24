// tools/phase-diagram end to end (docs/tutorials/budding.md "The phase diagram"):
// six case (ii) runs as parallel processes on a very coarse disk (40 -> 100 nm, two H0
// steps), then the CSV that classifies every step, its symmetric reference in 1D, and the
// CSV that marks where a run lost convergence.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/csv_rows.h"

namespace {

namespace fs = std::filesystem;

using Row = std::map<std::string, std::string>;

/// The rows of a CSV file with a header line, as maps from the column name to the cell.
std::vector<Row> read_csv(const fs::path& path) {
  const std::vector<std::vector<std::string>> cells = memshell::test::csv_rows(path);
  std::vector<Row> rows;
  for (std::size_t k = 1; k < cells.size(); ++k) {
    Row r;
    for (std::size_t i = 0; i < cells[0].size() && i < cells[k].size(); ++i) r[cells[0][i]] = cells[k][i];
    rows.push_back(r);
  }
  return rows;
}

/// Runs `tools/phase-diagram run --cases ii --coarse` into `out` on the 40 -> 100 nm disk
/// with H0 0 -> 0.012 in two steps and the extra overrides; returns the exit status.
int phase_diagram(const fs::path& out, const std::string& extra) {
  fs::remove_all(out);
  const std::string cmd =
      "/usr/bin/python3 \"" + (fs::path(MEMSHELL_SOURCE_DIR) / "tools" / "phase-diagram").string() +
      "\" run --cases ii --coarse --jobs 2 --out \"" + out.string() + "\" --build \"" +
      fs::path(MEMSHELL_EXE).parent_path().string() +
      "\" --set mesh.edge_length=40.0 --set mesh.edge_length_outer=100.0"
      " --set continuation.stop=0.012 --set continuation.steps=2 " +
      extra + " > \"" + out.string() + ".log\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string log_of(const fs::path& out) {
  std::ifstream in(out.string() + ".log");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One `run` of the six runs, read twice: the classified rows and the PNG, then `reference`
// (the same six runs solved in 1D, memshell run --axisymmetric) and `plot`, which puts the
// symmetric branch's bud height beside each 3D step.
TEST(PhaseDiagramTool, SixRunsGiveClassifiedRowsThePngAndTheSymmetricReference) {
  const fs::path out = fs::temp_directory_path() / "memshell_phase_diagram_cli";
  ASSERT_EQ(phase_diagram(out, ""), 0) << log_of(out);
  ASSERT_TRUE(fs::exists(out / "phase_diagram.png"));
  EXPECT_GT(fs::file_size(out / "phase_diagram.png"), 10000u);
  const std::vector<Row> rows = read_csv(out / "phase_diagram.csv");
  ASSERT_EQ(rows.size(), 18u) << log_of(out);  // six coat radii x (flat + two steps)
  std::map<std::string, int> per_run, paper_min;
  for (const Row& r : rows) {
    SCOPED_TRACE(r.at("run") + " step " + r.at("step"));
    ++per_run[r.at("run")];
    EXPECT_EQ(r.at("reference"), "");  // no symmetric reference before `reference` has run
    paper_min[r.at("run")] += std::stoi(r.at("paper_min"));
    const int step = std::stoi(r.at("step"));
    EXPECT_DOUBLE_EQ(std::stod(r.at("H0")), 0.006 * step);
    if (step == 0) {
      EXPECT_EQ(r.at("state"), "flat");
      continue;
    }
    // The classifier: broken exactly where delta_h_med reaches the default threshold 0.3.
    const double dh = std::stod(r.at("delta_h_med"));
    EXPECT_EQ(r.at("state"), dh >= 0.3 ? "broken" : "symmetric") << dh;
    // The measured coat area of the shallow bud against the tool's reference area of the
    // tanh profile on the flat disk. This disk's 40-100 nm triangles do not resolve the
    // 20 nm tanh edge: measured 0.974-1.001 (the classification above is the tool's; at this
    // resolution delta_h_med is mesh noise, not physics).
    const double ref = std::stod(r.at("coat_area_ref")), area = std::stod(r.at("coat_area"));
    EXPECT_NEAR(area / ref, 1.0, 0.04);
    EXPECT_GT(std::stod(r.at("bud_height")), 0.0);
  }
  for (const double rc : {40.0, 60.0, 80.0, 100.0, 120.0, 140.0}) {
    std::ostringstream name;
    name << "ii_r_" << rc;
    EXPECT_EQ(per_run[name.str()], 3) << name.str();
    EXPECT_EQ(paper_min[name.str()], 1) << name.str();  // the paper's criterion: one step per run
  }

  const std::string tool =
      "/usr/bin/python3 \"" + (fs::path(MEMSHELL_SOURCE_DIR) / "tools" / "phase-diagram").string() +
      "\" ";
  const std::string sets = " --set continuation.stop=0.012 --set continuation.steps=2";
  const std::string log = " >> \"" + out.string() + ".log\" 2>&1";
  ASSERT_EQ(std::system((tool + "reference --cases ii --coarse --jobs 2 --out \"" + out.string() +
                         "\" --build \"" + fs::path(MEMSHELL_EXE).parent_path().string() + "\"" +
                         sets + log)
                            .c_str()),
            0)
      << log_of(out);
  EXPECT_TRUE(fs::exists(out / "phase_reference.png"));
  const std::vector<Row> reference = read_csv(out / "phase_reference.csv");
  EXPECT_EQ(reference.size(), 18u) << log_of(out);  // every run reaches H0 = 0.012 in 1D
  ASSERT_EQ(std::system((tool + "plot --out \"" + out.string() + "\"" + log).c_str()), 0)
      << log_of(out);
  const std::vector<Row> plotted = read_csv(out / "phase_diagram.csv");
  ASSERT_EQ(plotted.size(), 18u);
  for (const Row& r : plotted) {
    SCOPED_TRACE(r.at("run") + " step " + r.at("step"));
    EXPECT_EQ(r.at("reference"), "symmetric");
    if (r.at("step") == "0") continue;
    // The 40 -> 100 nm disk against the symmetric branch: the 3D bud is within a few per cent
    // of the 1D one (it would be 0 if the columns were the 3D run's own).
    const double d = std::stod(r.at("distance_1d"));
    EXPECT_LT(std::abs(d), 0.1) << r.at("bud_height") << " against " << r.at("bud_height_1d");
    EXPECT_NE(d, 0.0);
  }
}

TEST(PhaseDiagramTool, RunsThatFailAreMarkedLostWhereNewtonFailed) {
  // Two Newton iterations and no cut-back (max_cutbacks = 0: the step is not halved before
  // the run gives up): every run fails at its first step (memshell's exit 3, which the tool
  // accepts), and the CSV has one "lost" row per run at that step's H0 with memshell's reason.
  const fs::path out = fs::temp_directory_path() / "memshell_phase_diagram_cli_lost";
  ASSERT_EQ(phase_diagram(out, "--set solver.max_iterations=2 --set continuation.adaptive=false"
                               " --set continuation.max_cutbacks=0"),
            0)
      << log_of(out);
  const std::vector<Row> rows = read_csv(out / "phase_diagram.csv");
  int lost = 0;
  for (const Row& r : rows) {
    if (r.at("state") != "lost") continue;
    ++lost;
    SCOPED_TRACE(r.at("run"));
    EXPECT_EQ(r.at("step"), "1");
    EXPECT_DOUBLE_EQ(std::stod(r.at("parameter")), 0.006);
    EXPECT_NE(r.at("reason").find("did not converge"), std::string::npos) << r.at("reason");
  }
  EXPECT_EQ(lost, 6);
}

}  // namespace
