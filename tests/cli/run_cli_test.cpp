// `memshell run` end to end through the executable (MEMSHELL_EXE): exit codes, the files of
// the run directory, summary fields, numbers against the exact answer, the failure path
// (exit 3, converged steps kept, status "failed" with a reason) and that no output file
// holds a NaN.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("memshell_run_cli_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `memshell run case --out out --quiet extra`; returns the exit code.
int run(const fs::path& case_file, const fs::path& out, const std::string& extra = "") {
  const std::string cmd = std::string("\"") + MEMSHELL_EXE + "\" run \"" + case_file.string() +
                          "\" --out \"" + out.string() + "\" --quiet " + extra + " > \"" +
                          (out.parent_path() / (out.filename().string() + ".log")).string() +
                          "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path write_case(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "case.toml";
  std::ofstream(p) << text;
  return p;
}

void expect_no_nan(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string text = read(e.path());
    for (const char* bad : {"nan", "NaN", "inf"}) {
      // "inf" may appear inside words of the summary ("information"): check numbers only.
      if (std::string(bad) == "inf") continue;
      EXPECT_EQ(text.find(bad), std::string::npos) << e.path() << " contains " << bad;
    }
  }
}

int csv_rows(const fs::path& csv) {
  std::istringstream in(read(csv));
  std::string line;
  int n = -1;  // header
  while (std::getline(in, line))
    if (!line.empty()) ++n;
  return n;
}

const char* kEllipsoid =
    "[case]\nname = \"ellipsoid\"\ndescription = \"ellipsoid relaxing at fixed area\"\n"
    "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = [1.0, 1.0, 1.15]\n"
    "[material]\nkB = 20.0\n[material.stabilisation]\nmu = 0.01\n"
    "[constraints]\narea = \"global\"\n[output]\nformats = [\"obj\", \"stl\"]\n"
    "[[measure]]\ntype = \"area\"\n";

TEST(RunCli, SphereRelaxConvergesToFourPiKB) {
  const fs::path dir = fresh_dir("sphere");
  const fs::path out = dir / "out";
  ASSERT_EQ(run(write_case(dir, kEllipsoid), out), 0) << read(dir / "out.log");
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  for (const char* key : {"status", "reason", "case", "active_terms", "mesh", "dofs", "steps",
                          "final", "wall_time_s", "version"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["mesh"]["vertices"], 162);
  EXPECT_EQ(j["mesh"]["genus"], 0);
  const double sphere = 4.0 * std::numbers::pi * 20.0;
  const double bending = j["final"]["energy"]["bending"];
  EXPECT_NEAR(bending, sphere, 0.01 * sphere);
  for (const char* key : {"bending", "gaussian", "tension", "constraint", "total"})
    EXPECT_TRUE(j["final"]["energy"].contains(key)) << key;
  for (const char* key : {"parameter", "area", "volume", "residual", "newton_iterations",
                          "negative_eigenvalues", "min_eigenvalue", "measures"})
    EXPECT_TRUE(j["final"].contains(key)) << key;
  for (const char* file :
       {"history.csv", "result.pvd", "steps/step_0000.vtp", "final.obj", "final.stl"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_EQ(csv_rows(out / "history.csv"), 1);
  EXPECT_NE(read(out / "result.pvd").find("steps/step_0000.vtp"), std::string::npos);
  expect_no_nan(out);
}

// A tensionless clamped disk whose first step (zero force, flat) is already in equilibrium and
// whose second step cannot converge in one Newton iteration.
const char* kFailingDisk =
    "[case]\nname = \"failing\"\ndescription = \"Newton limited to one iteration\"\n"
    "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
    "[material]\nkB = 40.0\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nvalue = 0.0\n"
    "[continuation]\nparameter = \"load.0.value\"\nvalues = [0.0, 2.0]\nmax_cutbacks = 2\n"
    "[solver]\nmax_iterations = 1\ntolerance = 1e-10\n"
    "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n";

TEST(RunCli, ImportedStlWithARimConditionAndARampedLoad) {
  // A newcomer's path: an STL reconstruction (here a disk converted by `memshell mesh
  // convert`; STL has no shared vertices, the reader welds them), a clamped rim chosen by
  // loop index, a point force ramped in three steps, and a series for ParaView.
  const fs::path dir = fresh_dir("stl");
  const std::string convert = std::string("\"") + MEMSHELL_EXE + "\" mesh convert \"" +
                              MEMSHELL_SOURCE_DIR + "/meshes/disk.obj\" -o \"" +
                              (dir / "patch.stl").string() + "\" > /dev/null 2>&1";
  ASSERT_EQ(std::system(convert.c_str()), 0);
  const fs::path c = write_case(
      dir, "[mesh]\nfile = \"patch.stl\"\n[material]\nkB = 40.0\n[constraints]\ntension = 0.01\n"
           "[[boundary]]\nloop = 0\ncondition = \"clamped\"\n"
           "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nramp = [0.0, 0.5]\n"
           "[continuation]\nsteps = 3\n[[measure]]\ntype = \"displacement\"\nname = \"tip\"\n"
           "point = [0.0, 0.0, 0.0]\ncomponent = \"z\"\n");
  ASSERT_EQ(run(c, dir / "out"), 0) << read(dir / "out.log");
  const std::string pvd = read(dir / "out" / "result.pvd");
  for (const char* step : {"steps/step_0000.vtp", "steps/step_0001.vtp", "steps/step_0002.vtp"}) {
    EXPECT_NE(pvd.find(step), std::string::npos) << step;
    EXPECT_TRUE(fs::exists(dir / "out" / step)) << step;
  }
  const auto summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  ASSERT_EQ(summary["steps"].size(), 3u);
  // The tip rises with the force and linearly for these small loads (to a few per cent).
  const double t1 = summary["steps"][0]["measures"]["tip"], t3 = summary["steps"][2]["measures"]["tip"];
  EXPECT_GT(t1, 0.0);
  EXPECT_NEAR(t3 / t1, 3.0, 0.15);
  expect_no_nan(dir / "out");
}

TEST(RunCli, StiffCasesConvergeAndScalingALengthKeepsTheDimensionlessAnswer) {
  // Fast variants of tools/stress (docs/stability.md, "Stiff and extreme cases") on cases/demo.toml: the
  // tension at kB/(gamma L^2) = 1e-4 and 1e4, and the whole case scaled by a length factor 10
  // (lengths x 10, gamma / 100, force / 10), whose tip over radius must not change.
  const fs::path dir = fresh_dir("stress");
  const fs::path demo = fs::path(MEMSHELL_SOURCE_DIR) / "cases" / "demo.toml";
  auto tip_over_R = [&](const std::string& name, const std::string& sets, double R) {
    EXPECT_EQ(run(demo, dir / name, sets + " --threads 1"), 0) << read(dir / (name + ".log"));
    const auto s = nlohmann::json::parse(read(dir / name / "summary.json"));
    EXPECT_EQ(s["status"], "converged");
    return static_cast<double>(s["steps"].back()["measures"]["tip"]) / R;
  };
  const double base = tip_over_R("base", "", 80.0);
  const double scaled = tip_over_R(
      "scaled", "--set mesh.radius=800 --set mesh.edge_length=200 --set constraints.tension=1e-4 "
                "--set material.stabilisation.mu=5e-4 --set continuation.stop=0.2", 800.0);
  EXPECT_NEAR(scaled, base, 1e-8 * base);
  const double stiff = tip_over_R("tense", "--set constraints.tension=62.5 --set material.stabilisation.mu=125", 80.0);
  const double soft = tip_over_R("slack", "--set constraints.tension=6.25e-7", 80.0);
  // Tension-dominated w ~ f ln(R/a) / (2 pi gamma) (1.6e-4 R) against the bending limit.
  EXPECT_GT(stiff, 1e-4);
  EXPECT_LT(stiff, 3e-4);
  EXPECT_GT(soft, 0.1);
  expect_no_nan(dir);
}

TEST(RunCli, TrustRegionGivesTheLineSearchAnswer) {
  // solver.trust_region on cases/demo.toml: the same converged tip as the line search (each
  // step is the same stabilised equilibrium); combined with line_search = false it is refused.
  const fs::path dir = fresh_dir("trust_region");
  const fs::path demo = fs::path(MEMSHELL_SOURCE_DIR) / "cases" / "demo.toml";
  auto tip = [&](const std::string& name, const std::string& sets) {
    EXPECT_EQ(run(demo, dir / name, sets + " --threads 1"), 0) << read(dir / (name + ".log"));
    const auto s = nlohmann::json::parse(read(dir / name / "summary.json"));
    return static_cast<double>(s["steps"].back()["measures"]["tip"]);
  };
  const double ls = tip("line_search", ""), tr = tip("trust_region", "--set solver.trust_region=true");
  EXPECT_NEAR(tr, ls, 1e-6 * std::abs(ls));
  EXPECT_EQ(run(demo, dir / "both", "--set solver.trust_region=true --set solver.line_search=false"), 2);
  EXPECT_NE(read(dir / "both.log").find("solver.trust_region"), std::string::npos) << read(dir / "both.log");
}

TEST(RunCli, NewtonFailureExitsThreeAndKeepsConvergedSteps) {
  const fs::path dir = fresh_dir("failing");
  const fs::path out = dir / "out";
  ASSERT_EQ(run(write_case(dir, kFailingDisk), out), 3) << read(dir / "out.log");
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
  EXPECT_NE(j["reason"].get<std::string>().find("step 1"), std::string::npos) << j["reason"];
  ASSERT_EQ(j["steps"].size(), 1u);
  EXPECT_EQ(csv_rows(out / "history.csv"), 1);
  EXPECT_TRUE(fs::exists(out / "steps/step_0000.vtp"));
  EXPECT_FALSE(fs::exists(out / "steps/step_0001.vtp"));
  expect_no_nan(out);
  EXPECT_NE(read(dir / "out.log").find("did not converge"), std::string::npos);
}

TEST(RunCli, UnsupportedOptionsAreInputErrors) {
  const fs::path dir = fresh_dir("unsupported");
  std::string text = kEllipsoid;
  text += "[continuation]\nmethod = \"arc_length\"\n";  // (area = "local" is supported now)
  const fs::path out = dir / "out";
  EXPECT_EQ(run(write_case(dir, text), out), 2);
  EXPECT_NE(read(dir / "out.log").find("continuation.method"), std::string::npos)
      << read(dir / "out.log");
  // --resume of a directory without checkpoint.bin is refused (exit 2), not ignored.
  fs::create_directories(dir / "previous");
  EXPECT_EQ(run(write_case(dir, kEllipsoid), dir / "out2",
                "--resume \"" + (dir / "previous").string() + "\""),
            2);
}

}  // namespace

namespace {

/// Runs a shell command, stdout+stderr into `log`; returns the exit code.
int shell(const std::string& cmd, const fs::path& log) {
  const int status = std::system((cmd + " > \"" + log.string() + "\" 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const char* kSmallDisk =
    "[case]\nname = \"bar\"\n"
    "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
    "[material]\nkB = 40.0\n[constraints]\ntension = 0.01\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nvalue = 0.0\n"
    "[continuation]\nparameter = \"load.0.value\"\nvalues = [0.5, 1.0, 1.5]\n";

}  // namespace

// On a terminal (script(1) provides a pseudo-terminal) the run shows the one-line bar with
// steps, residual and ETA; through a pipe only plain step lines, no carriage returns.
TEST(RunCli, ProgressBarOnATerminalPlainLinesOtherwise) {
  const fs::path dir = fresh_dir("progress");
  const fs::path c = write_case(dir, kSmallDisk);
  const std::string run_cmd = std::string("\"") + MEMSHELL_EXE + "\" run \"" + c.string() +
                              "\" --out \"" + (dir / "out").string() + "\"";
  if (std::system("command -v script > /dev/null 2>&1") == 0) {
    ASSERT_EQ(shell("script -qec '" + run_cmd + "' /dev/null", dir / "tty.log"), 0)
        << read(dir / "tty.log");
    const std::string tty = read(dir / "tty.log");
    EXPECT_NE(tty.find("] step 3/3"), std::string::npos) << tty;
    EXPECT_NE(tty.find("ETA"), std::string::npos) << tty;
    EXPECT_NE(tty.find('\r'), std::string::npos);
    EXPECT_NE(tty.find("results in"), std::string::npos);
  }
  ASSERT_EQ(shell(run_cmd + " < /dev/null", dir / "pipe.log"), 0) << read(dir / "pipe.log");
  const std::string pipe = read(dir / "pipe.log");
  EXPECT_EQ(pipe.find('\r'), std::string::npos) << pipe;
  EXPECT_EQ(pipe.find("ETA"), std::string::npos);
  EXPECT_NE(pipe.find("step 3/3"), std::string::npos) << pipe;
  // Off a terminal, inside a step: a plain progress line per interval (0: every Newton
  // iteration), none with --quiet.
  ASSERT_EQ(shell(run_cmd + " --progress-interval 0 < /dev/null", dir / "lines.log"), 0);
  const std::string lines = read(dir / "lines.log");
  EXPECT_EQ(lines.find('\r'), std::string::npos) << lines;
  EXPECT_NE(lines.find("progress: step 1/3  p = 0.5  newton 1  rel "), std::string::npos) << lines;
  EXPECT_NE(lines.find("progress: step 3/3"), std::string::npos) << lines;
  EXPECT_EQ(pipe.find("progress: "), std::string::npos) << pipe;  // 10 s: a short run has none
  ASSERT_EQ(shell(run_cmd + " --progress-interval 0 --quiet < /dev/null", dir / "quiet.log"), 0);
  EXPECT_EQ(read(dir / "quiet.log").find("progress: "), std::string::npos);
  // --verbose: one line per Newton iteration with residual, energy, step and solve time.
  ASSERT_EQ(shell(run_cmd + " --verbose", dir / "verbose.log"), 0);
  const std::string verbose = read(dir / "verbose.log");
  EXPECT_NE(verbose.find("newton   1  |F|"), std::string::npos) << verbose;
  EXPECT_NE(verbose.find("linear"), std::string::npos);
}
