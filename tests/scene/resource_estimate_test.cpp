// The resource estimate against what a run really uses: control points against the Loop
// surface built on the same mesh, and the predicted peak memory against the peak resident
// memory of `memshell run` (MEMSHELL_EXE) measured with getrusage, within a factor 2, on two
// small meshes; refusals name the key that makes the run too large.
#include "memshell/scene/resource_estimate.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"

namespace memshell::scene {
namespace {

namespace fs = std::filesystem;

const std::string demo = std::string(MEMSHELL_SOURCE_DIR) + "/cases/demo.toml";

/// Peak resident memory (bytes) of one `memshell run` with these arguments, from the
/// child's rusage (ru_maxrss is in KiB on Linux); -1 if it did not exit with 0.
double peak_rss_of_run(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    static std::string exe = MEMSHELL_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1;
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

TEST(ResourceEstimate, ControlPointsMatchTheLoopSurface) {
  for (const mesh::TriangleMesh& m :
       {mesh::icosphere(1.0, 3), mesh::disk(1.0, 0.1), mesh::annulus(0.5, 1.0, 0.08),
        mesh::torus(2.0, 1.0, 24, 12)}) {
    const discretisation::LoopSurface s(m);
    const ResourceEstimate e = estimate_run(mesh_size(m), 0);
    const double actual = static_cast<double>(s.control_count());
    EXPECT_NEAR(e.control_points / actual, 1.0, 0.1)
        << m.vertex_count() << " vertices: estimated " << e.control_points << ", built " << actual;
  }
}

TEST(ResourceEstimate, PredictedPeakIsWithinAFactorTwoOfTheMeasuredPeak) {
  const fs::path dir = fs::temp_directory_path() / ("memshell_estimate_" + std::to_string(::getpid()));
  for (const char* h : {"10.0", "7.0"}) {
    const std::vector<std::string> set = {"mesh.edge_length=" + std::string(h), "continuation.steps=1"};
    const LoadedCase c = load_case(demo, set);
    const ResourceEstimate e =
        estimate_run(mesh_size(build_case_mesh(c.model, Log())), c.model.mesh.refine,
                     static_cast<double>(c.model.continuation.values.size()));
    std::vector<std::string> args = {"run", demo, "--out", (dir / h).string(), "--quiet",
                                     "--threads", "1"};
    for (const auto& s : set) {
      args.push_back("--set");
      args.push_back(s);
    }
    const double measured = peak_rss_of_run(args);
    ASSERT_GT(measured, 0) << "the run failed (edge length " << h << ")";
    std::printf("edge length %s nm: %s; measured peak %s\n", h, e.describe().c_str(),
                format_bytes(measured).c_str());
    EXPECT_GT(e.peak_bytes, 0.5 * measured) << h << ": " << e.describe() << ", measured "
                                            << format_bytes(measured);
    EXPECT_LT(e.peak_bytes, 2.0 * measured) << h << ": " << e.describe() << ", measured "
                                            << format_bytes(measured);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

TEST(ResourceEstimate, RefusalsNameTheKeyThatMakesTheRunTooLarge) {
  const double budget = 200.0 * 1024 * 1024;
  struct Row {
    std::vector<std::string> set;
    std::string key;
  };
  for (const Row& r : std::vector<Row>{{{"mesh.edge_length=0.5"}, "mesh.edge_length"},
                                       {{"mesh.refine=5"}, "mesh.refine"},
                                       {{"continuation.steps=100000"}, "continuation.steps"}}) {
    const LoadedCase c = load_case(demo, r.set);
    try {
      build_case_mesh(c.model, Log(), budget);
      ADD_FAILURE() << r.key << ": not refused";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), r.key) << e.what();
      EXPECT_NE(std::string(e.what()).find("predicted peak memory"), std::string::npos) << e.what();
    }
  }
  // Within the budget nothing is refused.
  EXPECT_NO_THROW(build_case_mesh(load_case(demo).model, Log(), budget));
}

TEST(ResourceEstimate, RemeshingFacesFollowTheAreaOverTheEdgeLengthSquared) {
  const ResourceEstimate coarse = estimate_remesh(100.0, 1.0), fine = estimate_remesh(100.0, 0.1);
  EXPECT_NEAR(coarse.faces, 100.0 / (std::sqrt(3.0) / 4.0), 1e-9);
  EXPECT_NEAR(fine.faces / coarse.faces, 100.0, 1e-9);
  EXPECT_THROW(require_within_budget(estimate_remesh(1e4, 1e-6), 0, "m.obj", "--remesh"), InputError);
}

TEST(ResourceEstimate, MemorySizesParseWithBinarySuffixes) {
  EXPECT_EQ(parse_memory_size("512", "--max-memory"), 512.0);
  EXPECT_EQ(parse_memory_size("8G", "--max-memory"), 8.0 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_memory_size("1.5MiB", "--max-memory"), 1.5 * 1024 * 1024);
  EXPECT_EQ(parse_memory_size("2kb", "--max-memory"), 2048.0);
  for (const char* bad : {"", "0", "-1G", "12X", "nan", "G", "1GG"})
    EXPECT_THROW(parse_memory_size(bad, "--max-memory"), InputError) << bad;
  EXPECT_GT(physical_memory_bytes(), 0);
  EXPECT_EQ(memory_budget(1e9), 1e9);
  EXPECT_NEAR(memory_budget(0), 0.8 * physical_memory_bytes(), 1.0);
}

}  // namespace
}  // namespace memshell::scene
