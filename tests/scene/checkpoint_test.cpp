// Checkpoint file format and `--resume`: round trip, corrupt and truncated files (every
// flipped byte, NaN state, a directory or /dev/zero in place of the file), a changed case
// refused, and an interrupted run resumed to the uninterrupted result.
#include "memshell/scene/checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "memshell/core/error.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

namespace fs = std::filesystem;

Checkpoint sample() {
  Checkpoint c;
  c.case_text = "[case]\nname = \"x\"\n";
  c.next_step = 2;
  c.state.x = Eigen::MatrixX3d::Random(5, 3);
  c.state.X = Eigen::MatrixX3d::Random(5, 3);
  c.state.multipliers = Eigen::VectorXd::Random(2);
  for (int k = 0; k < 2; ++k) {
    output::StepRecord r;
    r.step = k;
    r.parameter = 0.5 * (k + 1);
    r.energy = {1.0 + k, 2.0, 3.0, 4.0, 10.0 + k};
    r.area = 123.25;
    if (k == 1) r.volume = 7.5;
    r.residual = 1e-11;
    r.newton_iterations = 4 + k;
    if (k == 0) r.negative_eigenvalues = 0;
    if (k == 1) r.min_eigenvalue = -0.25;
    if (k == 1) r.smallest_eigenvalues = {-0.25, 0.5, 0.75};
    r.measures = {{"tip", 0.125 * k}, {"rim", -1.0}};
    c.records.push_back(r);
  }
  c.critical_points.push_back({1, 0.75, "bifurcation", -1e-3, 0, 2e-9, true});
  c.local_area_multipliers = {0.1, -0.2, 0.3};
  c.rim_multipliers = {1.5, -2.25, 0.0, 4.0};
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("memshell_checkpoint_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Checkpoint, RoundTripIsExact) {
  const Checkpoint c = sample();
  const fs::path f = fresh_dir("roundtrip") / kCheckpointFile;
  write_checkpoint(f, c);
  const Checkpoint r = read_checkpoint(f);
  EXPECT_EQ(r.case_text, c.case_text);
  EXPECT_EQ(r.next_step, c.next_step);
  EXPECT_EQ(r.state.x, c.state.x);
  EXPECT_EQ(r.state.X, c.state.X);
  EXPECT_EQ(r.state.multipliers, c.state.multipliers);
  EXPECT_EQ(r.local_area_multipliers, c.local_area_multipliers);
  EXPECT_EQ(r.rim_multipliers, c.rim_multipliers);
  ASSERT_EQ(r.records.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto &a = r.records[k], &b = c.records[k];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.parameter, b.parameter);
    EXPECT_EQ(a.energy.total, b.energy.total);
    EXPECT_EQ(a.energy.bending, b.energy.bending);
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(a.volume, b.volume);
    EXPECT_EQ(a.residual, b.residual);
    EXPECT_EQ(a.newton_iterations, b.newton_iterations);
    EXPECT_EQ(a.negative_eigenvalues, b.negative_eigenvalues);
    EXPECT_EQ(a.min_eigenvalue, b.min_eigenvalue);
    EXPECT_EQ(a.smallest_eigenvalues, b.smallest_eigenvalues);
    EXPECT_EQ(a.measures, b.measures);
  }
  ASSERT_EQ(r.critical_points.size(), 1u);
  EXPECT_EQ(r.critical_points[0].parameter, 0.75);
  EXPECT_EQ(r.critical_points[0].type, "bifurcation");
  EXPECT_EQ(r.critical_points[0].cosine, 2e-9);
  EXPECT_TRUE(r.critical_points[0].located);
  EXPECT_EQ(checkpoint_bytes(r), checkpoint_bytes(c));
}

TEST(Checkpoint, TruncatedOrCorruptFileIsAnInputErrorNamingTheFile) {
  const std::string bytes = checkpoint_bytes(sample());
  // Every truncation is refused (never a crash or a partial state).
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      parse_checkpoint(bytes.substr(0, n), "dir/checkpoint.bin");
      ADD_FAILURE() << "truncated to " << n << " bytes was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "dir/checkpoint.bin");
    }
  }
  std::string bad_magic = bytes;
  bad_magic[0] = 'X';
  EXPECT_THROW(parse_checkpoint(bad_magic, "f"), InputError);
  std::string bad_version = bytes;
  bad_version[8] = 9;
  EXPECT_THROW(parse_checkpoint(bad_version, "f"), InputError);
  // A huge size field (the case text length) must not allocate or read past the end.
  std::string bad_size = bytes;
  for (int k = 12; k < 20; ++k) bad_size[k] = '\xff';
  EXPECT_THROW(parse_checkpoint(bad_size, "f"), InputError);
  EXPECT_THROW(parse_checkpoint(bytes + "x", "f"), InputError);
  EXPECT_THROW(read_checkpoint(fresh_dir("missing") / kCheckpointFile), InputError);
}

/// The message of the InputError that reading `file` throws ("" if none is thrown).
std::string read_error(const fs::path& file) {
  try {
    read_checkpoint(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    return e.what();
  }
  return "";
}

TEST(Checkpoint, EveryFlippedByteIsACorruptCheckpoint) {
  const std::string bytes = checkpoint_bytes(sample());
  // CRC-32 detects every error burst of up to 32 bits: each byte changed, anywhere (header,
  // body or the checksum itself), is refused.
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string bad = bytes;
    bad[k] = static_cast<char>(bad[k] ^ 0x5a);
    try {
      parse_checkpoint(bad, "dir/checkpoint.bin");
      ADD_FAILURE() << "byte " << k << " changed was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("corrupt checkpoint"), std::string::npos) << e.what();
      EXPECT_EQ(e.file(), "dir/checkpoint.bin");
    }
  }
  // The same through the file: a flipped byte in the state.
  const fs::path f = fresh_dir("flipped") / kCheckpointFile;
  std::string bad = bytes;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 1);
  std::ofstream(f, std::ios::binary) << bad;
  EXPECT_NE(read_error(f).find("checksum mismatch"), std::string::npos) << read_error(f);
}

TEST(Checkpoint, TruncatedFileIsRefusedBeforeItsBodyIsRead) {
  const std::string bytes = checkpoint_bytes(sample());
  const fs::path f = fresh_dir("truncated") / kCheckpointFile;
  for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{19}, std::size_t{20},
                        bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes.substr(0, n);
    const std::string msg = read_error(f);
    EXPECT_NE(msg.find("corrupt checkpoint"), std::string::npos) << n << ": " << msg;
  }
  // A header announcing more than the file holds (a torn copy).
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes.substr(0, 20);
  EXPECT_NE(read_error(f).find("the header announces more"), std::string::npos) << read_error(f);
}

TEST(Checkpoint, NonFiniteStateIsACorruptCheckpoint) {
  // Written with a valid checksum: the state itself is refused.
  for (int which = 0; which < 4; ++which) {
    Checkpoint c = sample();
    const double bad = which % 2 == 0 ? std::nan("") : std::numeric_limits<double>::infinity();
    if (which == 0) c.state.x(3, 1) = bad;
    if (which == 1) c.state.X(0, 2) = bad;
    if (which == 2) c.state.multipliers[1] = bad;
    if (which == 3) c.local_area_multipliers[2] = bad;
    try {
      parse_checkpoint(checkpoint_bytes(c), "f");
      ADD_FAILURE() << "non-finite value " << which << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("corrupt checkpoint: non-finite value"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Checkpoint, OldFormatVersionsAreRefused) {
  std::string bytes = checkpoint_bytes(sample());
  for (char v : {1, 2, 3, 4}) {
    bytes[8] = v;
    try {
      parse_checkpoint(bytes, "f");
      ADD_FAILURE() << "version " << int(v) << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("version " + std::to_string(v) + " is not supported"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Checkpoint, ADirectoryOrADeviceInPlaceOfTheFileIsRefusedWithoutReading) {
  const fs::path d = fresh_dir("not_a_file");
  fs::create_directories(d / kCheckpointFile);
  EXPECT_NE(read_error(d / kCheckpointFile).find("corrupt checkpoint: not a regular file"),
            std::string::npos);
  // A link to /dev/zero: endless bytes that would parse as sizes of 0; refused by its type
  // before anything is read (a read would never end or would allocate without bound).
  const fs::path e = fresh_dir("dev_zero");
  fs::create_symlink("/dev/zero", e / kCheckpointFile);
  EXPECT_NE(read_error(e / kCheckpointFile).find("corrupt checkpoint: not a regular file"),
            std::string::npos);
}

// The clamped disk of run_case_test.cpp (R = 60 nm, h = 15 nm) under a ramped point force.
std::string disk_case(const std::string& kB = "40.0") {
  return "[case]\nname = \"disk\"\ndescription = \"clamped disk under a point force\"\n"
         "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
         "[material]\nkB = " +
         kB +
         "\n[constraints]\ntension = 0.01\n"
         "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\ndirection = [0.0, 0.0, 1.0]\n"
         "ramp = [0.0, 1.0]\n"
         "[continuation]\nsteps = 3\n"
         "[output]\nformats = []\n"
         "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n"
         "component = \"z\"\n";
}

void expect_same_steps(const std::vector<output::StepRecord>& a,
                       const std::vector<output::StepRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  auto rel = [](double x, double y) { return std::abs(x - y) / std::max(1e-300, std::abs(y)); };
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].step, b[k].step);
    EXPECT_EQ(a[k].parameter, b[k].parameter);
    EXPECT_LE(rel(a[k].energy.total, b[k].energy.total), 1e-10) << "step " << k;
    EXPECT_LE(rel(a[k].energy.bending, b[k].energy.bending), 1e-10) << "step " << k;
    EXPECT_LE(rel(a[k].area, b[k].area), 1e-10) << "step " << k;
    ASSERT_EQ(a[k].measures.size(), b[k].measures.size());
    for (std::size_t m = 0; m < a[k].measures.size(); ++m)
      EXPECT_LE(rel(a[k].measures[m].second, b[k].measures[m].second), 1e-10)
          << a[k].measures[m].first << " step " << k;
  }
}

TEST(Resume, InterruptedRunResumesToTheUninterruptedResult) {
  const LoadedCase lc = load_case_from_string(disk_case(), "disk.toml");
  RunSettings full;
  full.out_dir = fresh_dir("full");
  const RunResult ref = run_case(lc, full, Log());
  ASSERT_TRUE(ref.converged);
  ASSERT_EQ(ref.summary.steps.size(), 3u);

  // Interrupted after two of three steps (max_steps stands in for a signal or a crash).
  RunSettings part;
  part.out_dir = fresh_dir("part");
  part.max_steps = 2;
  const RunResult stopped = run_case(lc, part, Log());
  EXPECT_FALSE(stopped.converged);
  EXPECT_EQ(stopped.summary.status, "failed");
  ASSERT_EQ(stopped.summary.steps.size(), 2u);
  EXPECT_EQ(read_checkpoint(part.out_dir / kCheckpointFile).next_step, 2u);

  RunSettings again;
  again.out_dir = part.out_dir;
  again.resume = part.out_dir;
  const RunResult resumed = run_case(lc, again, Log());
  ASSERT_TRUE(resumed.converged);
  EXPECT_EQ(resumed.summary.status, "converged");
  expect_same_steps(resumed.summary.steps, ref.summary.steps);
  const Checkpoint a = read_checkpoint(part.out_dir / kCheckpointFile);
  const Checkpoint b = read_checkpoint(full.out_dir / kCheckpointFile);
  EXPECT_EQ(a.next_step, 3u);
  EXPECT_LE((a.state.x - b.state.x).norm(), 1e-10 * b.state.x.norm());
  for (const char* f : {"summary.json", "history.csv", "result.pvd", "steps/step_0002.vtp"})
    EXPECT_TRUE(fs::exists(part.out_dir / f)) << f;
  {
    std::ifstream h(part.out_dir / "history.csv");
    int lines = 0;
    for (std::string l; std::getline(h, l);) ++lines;
    EXPECT_EQ(lines, 4) << "header + 3 steps, appended";
  }

  // Resuming a finished run rewrites the outputs and succeeds without solving.
  const RunResult finished = run_case(lc, again, Log());
  ASSERT_TRUE(finished.converged);
  expect_same_steps(finished.summary.steps, ref.summary.steps);
}

TEST(Resume, ADifferentCaseIsRefusedNamingTheKey) {
  RunSettings part;
  part.out_dir = fresh_dir("changed");
  part.max_steps = 1;
  EXPECT_FALSE(run_case(load_case_from_string(disk_case(), "disk.toml"), part, Log()).converged);
  RunSettings again;
  again.out_dir = part.out_dir;
  again.resume = part.out_dir;
  try {
    run_case(load_case_from_string(disk_case("41.0"), "disk.toml"), again, Log());
    ADD_FAILURE() << "a changed case was resumed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "material.kB") << e.what();
    EXPECT_NE(std::string(e.what()).find("case changed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace memshell::scene
