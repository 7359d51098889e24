// `memshell run` under a careless or hostile user: SIGINT/SIGTERM while a long step is being
// solved, re-runs into a directory holding results (failing or succeeding), two runs into
// one directory at once, and corrupt checkpoints given to --resume. Through the executable
// (MEMSHELL_EXE), processes started with fork/exec so that signals can be sent to them.
#include <gtest/gtest.h>

#include "cli_fixture.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path fresh_dir(const std::string& name) { return memshell::test::fresh_dir("robust_cli_test", name); }
using memshell::test::read;

fs::path write_case(const fs::path& dir, const std::string& text,
                    const std::string& name = "case.toml") {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

/// `memshell run ARGS...` started in the background, stdout and stderr into log.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {MEMSHELL_EXE, "run"};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(MEMSHELL_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

/// The exit code of pid, or -1 if it is still running after `limit` seconds (then killed).
/// A limit is a guard against a hang, far above any expected duration: no test judges speed.
int wait_exit(pid_t pid, double limit) {
  const auto t0 = Clock::now();
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(Clock::now() - t0).count() > limit) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Runs `memshell run ARGS... --quiet` to the end (guard: 300 s).
int run(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> a = args;
  a.push_back("--quiet");
  return wait_exit(spawn(a, log), 300.0);
}

/// Lines of a CSV file after its header.
int csv_rows(const fs::path& csv) {
  std::istringstream in(read(csv));
  std::string line;
  int n = -1;
  while (std::getline(in, line))
    if (!line.empty()) ++n;
  return n;
}

/// Polls until the file exists and has at least `rows` data rows, or the process ended.
bool wait_for_rows(const fs::path& csv, int rows, pid_t pid, double limit) {
  const auto t0 = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - t0).count() < limit) {
    if (fs::exists(csv) && csv_rows(csv) >= rows) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

/// The single staging directory of a run into target (out/.<name>.staging-<pid>).
fs::path staging_of(const fs::path& target, pid_t pid) {
  return target.parent_path() /
         ("." + target.filename().string() + ".staging-" + std::to_string(pid));
}

// A clamped disk under a point force: step 0 at zero force is the flat start (two Newton
// iterations), step 1 at 20 pN, five times the tether force 2 pi sqrt(kB gamma) = 3.97 pN,
// pulls a tube out of the patch: Newton takes many shifted, damped iterations of ~1 s each
// (4128 control points, several factorisations per iteration) and the step minutes. No
// stability analysis: it would only lengthen step 0 (its eigenpairs: 2.3 s of its 5 s CPU).
const char* kSlowDisk =
    "[case]\nname = \"slow\"\ndescription = \"a fine disk whose second step takes minutes\"\n"
    "[mesh]\ngenerator = \"disk\"\nradius = 80.0\nedge_length = 5.0\n"
    "[material]\nkB = 40.0\n[material.stabilisation]\nmu = 0.05\n"
    "[constraints]\ntension = 0.01\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nvalue = 0.0\n"
    "[continuation]\nparameter = \"load.0.value\"\nvalues = [0.0, 20.0]\n"
    "[solver]\nstability = false\n"
    "[output]\nformats = [\"obj\"]\n";

// Interrupt during step 1: the summary says "interrupted", step 0 is kept complete, and the
// exit code is 128 + the signal number. The stop is read inside the step (the signal is sent
// after step 0 is on disk, while step 1 runs for minutes), so an exit at all shows it.
void expect_interrupted_in_step(int sig) {
  const fs::path dir = fresh_dir("signal_" + std::to_string(sig));
  const fs::path out = dir / "slow";
  const fs::path log = dir / "run.log";
  const pid_t pid = spawn({write_case(dir, kSlowDisk).string(), "--out", out.string()}, log);
  const fs::path staging = staging_of(out, pid);
  ASSERT_TRUE(wait_for_rows(staging / "history.csv", 1, pid, 240.0)) << read(log);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // well inside step 1's Newton solve
  const auto t0 = Clock::now();
  ::kill(pid, sig);
  const int code = wait_exit(pid, 60.0);
  const double latency = std::chrono::duration<double>(Clock::now() - t0).count();
  ::testing::Test::RecordProperty("latency_s", std::to_string(latency));
  std::printf("signal %d: exited %.2f s after the signal\n", sig, latency);
  ASSERT_EQ(code, 128 + sig) << read(log);
  const auto j = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_NE(j["reason"].get<std::string>().find("during step 1"), std::string::npos) << j["reason"];
  ASSERT_EQ(j["steps"].size(), 1u);
  EXPECT_EQ(csv_rows(out / "history.csv"), 1);
  EXPECT_TRUE(fs::exists(out / "steps/step_0000.vtp"));
  EXPECT_FALSE(fs::exists(out / "steps/step_0001.vtp"));
  EXPECT_NE(read(out / "result.pvd").find("steps/step_0000.vtp"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(staging));  // published into out/slow (nothing was there)
}

TEST(RunInterrupt, SigintDuringALongStepKeepsTheConvergedSteps) {
  expect_interrupted_in_step(SIGINT);
}

TEST(RunInterrupt, SigtermDuringALongStepKeepsTheConvergedSteps) {
  expect_interrupted_in_step(SIGTERM);
}

// A SIGTERM in the first moments of the solve: the step-0 factorisation's fill-reducing
// ordering runs METIS, which swaps in a SIGTERM handler of its own for each call. A signal
// taken by a handler could land there and be lost (the run went on for minutes), or, on a
// thread that is not METIS's, crash it. The signals are taken by a watching thread instead,
// whatever the dispositions: every one of these runs stops. Sent 0 to 150 ms after the scene
// line, across the ordering (a handler lost about one in three of them there).
TEST(RunInterrupt, ASigtermDuringTheFirstFactorisationStopsTheRun) {
  for (int ms = 0; ms <= 150; ms += 15) {
    const fs::path dir = fresh_dir("early_sigterm_" + std::to_string(ms));
    const fs::path log = dir / "run.log";
    const pid_t pid =
        spawn({write_case(dir, kSlowDisk).string(), "--out", (dir / "slow").string()}, log);
    const auto t0 = Clock::now();
    while (read(log).find("\nscene: ") == std::string::npos &&
           std::chrono::duration<double>(Clock::now() - t0).count() < 120.0)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    ::kill(pid, SIGTERM);
    EXPECT_EQ(wait_exit(pid, 60.0), 128 + SIGTERM) << ms << " ms after the scene line\n"
                                                    << read(log);
  }
}

TEST(RunInterrupt, ASecondSignalExitsAtOnceLeavingCompleteFiles) {
  const fs::path dir = fresh_dir("second_signal");
  const fs::path out = dir / "slow";
  const fs::path log = dir / "run.log";
  const pid_t pid = spawn({write_case(dir, kSlowDisk).string(), "--out", out.string()}, log);
  const fs::path staging = staging_of(out, pid);
  ASSERT_TRUE(wait_for_rows(staging / "history.csv", 1, pid, 240.0)) << read(log);
  // Two different signals, microseconds apart (two SIGINTs could merge into one pending
  // signal): the second arrives while the first stop is still unwinding from the step.
  // (Which of the two is handled first depends on the thread the kernel picks: the exit code
  // is 128 + the one handled second.)
  ::kill(pid, SIGINT);
  ::kill(pid, SIGTERM);
  const int code = wait_exit(pid, 60.0);
  ASSERT_TRUE(code == 128 + SIGINT || code == 128 + SIGTERM) << code << "\n" << read(log);
  // Exited before publishing: the staging directory holds step 0, every file complete.
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(csv_rows(staging / "history.csv"), 1);
  const auto j = nlohmann::json::parse(read(staging / "summary.json"));  // parses: complete
  EXPECT_EQ(j["steps"].size(), 1u);
  EXPECT_TRUE(fs::exists(staging / "steps/step_0000.vtp"));
  for (const auto& e : fs::recursive_directory_iterator(staging))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

// --- output directories ---

const char* kDisk =
    "[case]\nname = \"disk\"\ndescription = \"clamped disk under a point force\"\n"
    "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
    "[material]\nkB = 40.0\n[constraints]\ntension = 0.01\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nvalue = 0.0\n"
    "[continuation]\nparameter = \"load.0.value\"\nvalues = [0.5, 1.0, 1.5]\n"
    "[output]\nformats = [\"obj\"]\n";

/// Every file under dir with its contents.
std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files.emplace_back(fs::relative(e.path(), dir).string(), read(e.path()));
  std::sort(files.begin(), files.end());
  return files;
}

TEST(RunDirectories, AFailedReRunLeavesTheEarlierResultsIntact) {
  const fs::path dir = fresh_dir("failed_rerun");
  const fs::path out = dir / "disk";
  const fs::path c = write_case(dir, kDisk);
  ASSERT_EQ(run({c.string(), "--out", out.string()}, dir / "1.log"), 0) << read(dir / "1.log");
  const auto before = snapshot(out);
  ASSERT_FALSE(before.empty());
  // The same case limited to one Newton iteration, no cut-back, fails at its first step.
  ASSERT_EQ(run({c.string(), "--out", out.string(), "--set", "solver.max_iterations=1", "--set",
                 "continuation.max_cutbacks=0"},
                dir / "2.log"),
            3)
      << read(dir / "2.log");
  EXPECT_EQ(snapshot(out), before);  // byte for byte
  EXPECT_EQ(nlohmann::json::parse(read(out / "summary.json"))["status"], "converged");
  // The failed run's own files beside them, named in the message.
  const fs::path failed = dir / "disk.failed-1";
  ASSERT_TRUE(fs::is_directory(failed));
  EXPECT_EQ(nlohmann::json::parse(read(failed / "summary.json"))["status"], "failed");
  EXPECT_NE(read(dir / "2.log").find(failed.string()), std::string::npos) << read(dir / "2.log");
  // And again: the next free name.
  ASSERT_EQ(run({c.string(), "--out", out.string(), "--set", "solver.max_iterations=1", "--set",
                 "continuation.max_cutbacks=0"},
                dir / "3.log"),
            3);
  EXPECT_TRUE(fs::is_directory(dir / "disk.failed-2"));
  EXPECT_EQ(snapshot(out), before);
}

/// The .vtp files a .pvd lists.
std::set<std::string> listed(const fs::path& pvd) {
  std::set<std::string> out;
  const std::string text = read(pvd);
  for (std::size_t at = text.find("file=\""); at != std::string::npos;
       at = text.find("file=\"", at + 1)) {
    const std::size_t b = at + 6;
    out.insert(text.substr(b, text.find('"', b) - b));
  }
  return out;
}

std::set<std::string> vtp_files(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir / "steps"))
    out.insert("steps/" + e.path().filename().string());
  return out;
}

TEST(RunDirectories, AReRunNeverMixesWithStaleStepsAndKeepsTheOldResultsBeside) {
  const fs::path dir = fresh_dir("stale_steps");
  const fs::path out = dir / "disk";
  const fs::path c = write_case(dir, kDisk);
  ASSERT_EQ(run({c.string(), "--out", out.string()}, dir / "1.log"), 0) << read(dir / "1.log");
  ASSERT_EQ(vtp_files(out).size(), 3u);
  const auto first = snapshot(out);
  std::ofstream(out / "notes.txt") << "a file of the user's";
  // One step only: the old steps 1 and 2 must not stay beside the new result.pvd.
  ASSERT_EQ(run({c.string(), "--out", out.string(), "--set", "continuation.values=[0.25]"},
                dir / "2.log"),
            0)
      << read(dir / "2.log");
  EXPECT_EQ(vtp_files(out), listed(out / "result.pvd"));
  EXPECT_EQ(vtp_files(out).size(), 1u);
  EXPECT_EQ(csv_rows(out / "history.csv"), 1);
  EXPECT_EQ(snapshot(dir / "disk.old-1"), first);              // the earlier results, moved intact
  EXPECT_EQ(read(out / "notes.txt"), "a file of the user's");  // not a run's file: stays
  // --overwrite deletes them instead, also when the run fails.
  ASSERT_EQ(run({c.string(), "--out", out.string(), "--overwrite"}, dir / "3.log"), 0);
  EXPECT_EQ(vtp_files(out), listed(out / "result.pvd"));
  EXPECT_EQ(vtp_files(out).size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "disk.old-2"));
  ASSERT_EQ(run({c.string(), "--out", out.string(), "--overwrite", "--set",
                 "solver.max_iterations=1", "--set", "continuation.max_cutbacks=0"},
                dir / "4.log"),
            3);
  EXPECT_EQ(nlohmann::json::parse(read(out / "summary.json"))["status"], "failed");
  EXPECT_FALSE(fs::exists(dir / "disk.failed-1"));
  EXPECT_EQ(vtp_files(out), listed(out / "result.pvd"));
  for (const auto& e : fs::directory_iterator(dir))  // no staging directory left behind
    EXPECT_EQ(e.path().filename().string().find(".staging-"), std::string::npos) << e.path();
}

// A tensionless clamped disk: step 0 (zero force, flat) is in equilibrium, step 1 cannot
// converge in one Newton iteration.
const char* kFailingDisk =
    "[case]\nname = \"failing\"\ndescription = \"Newton limited to one iteration\"\n"
    "[mesh]\ngenerator = \"disk\"\nradius = 60.0\nedge_length = 15.0\n"
    "[material]\nkB = 40.0\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nvalue = 0.0\n"
    "[continuation]\nparameter = \"load.0.value\"\nvalues = [0.0, 2.0]\nmax_cutbacks = 2\n"
    "[solver]\nmax_iterations = 1\n";

TEST(RunDirectories, AResumeIntoItsOwnDirectoryReplacesItWithEveryStep) {
  const fs::path dir = fresh_dir("resume");
  const fs::path out = dir / "failing";
  const fs::path c = write_case(dir, kFailingDisk);
  ASSERT_EQ(run({c.string(), "--out", out.string()}, dir / "1.log"), 3) << read(dir / "1.log");
  ASSERT_EQ(csv_rows(out / "history.csv"), 1);
  ASSERT_EQ(run({c.string(), "--resume", out.string()}, dir / "2.log"), 3) << read(dir / "2.log");
  // The resumed run's directory took the place of the first one, step 0 carried over.
  EXPECT_FALSE(fs::exists(dir / "failing.failed-1"));
  EXPECT_EQ(csv_rows(out / "history.csv"), 1);
  EXPECT_TRUE(fs::exists(out / "steps/step_0000.vtp"));
  EXPECT_EQ(vtp_files(out), listed(out / "result.pvd"));
  // Resumed elsewhere: a complete directory of its own, the resumed one untouched.
  const fs::path elsewhere = dir / "elsewhere";
  ASSERT_EQ(run({c.string(), "--resume", out.string(), "--out", elsewhere.string()}, dir / "3.log"),
            3);
  EXPECT_TRUE(fs::exists(elsewhere / "steps/step_0000.vtp"));
  EXPECT_EQ(vtp_files(elsewhere), listed(elsewhere / "result.pvd"));
  EXPECT_TRUE(fs::exists(out / "steps/step_0000.vtp"));
}

TEST(RunDirectories, ASecondRunIntoTheSameDirectoryIsRefusedNamingTheLock) {
  const fs::path dir = fresh_dir("concurrent");
  const fs::path out = dir / "slow";
  const pid_t first =
      spawn({write_case(dir, kSlowDisk).string(), "--out", out.string()}, dir / "1.log");
  // The first run holds the lock once its staging directory exists.
  const auto t0 = Clock::now();
  while (!fs::exists(staging_of(out, first)) &&
         std::chrono::duration<double>(Clock::now() - t0).count() < 60.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(staging_of(out, first))) << read(dir / "1.log");
  EXPECT_EQ(
      run({write_case(dir, kDisk, "other.toml").string(), "--out", out.string()}, dir / "2.log"),
      2);
  const std::string msg = read(dir / "2.log");
  EXPECT_NE(msg.find((dir / ".slow.lock").string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("another run is writing into " + out.string()), std::string::npos) << msg;
  ::kill(first, SIGTERM);
  EXPECT_EQ(wait_exit(first, 60.0), 128 + SIGTERM) << read(dir / "1.log");
  // The lock dies with its run: the directory can be written again.
  EXPECT_EQ(
      run({write_case(dir, kDisk, "other.toml").string(), "--out", out.string(), "--overwrite"},
          dir / "3.log"),
      0)
      << read(dir / "3.log");
}

TEST(RunDirectories, AKilledRunLeavesItsCompleteStagingDirectoryAndTheNextRunNamesIt) {
  const fs::path dir = fresh_dir("killed");
  const fs::path out = dir / "slow";
  const pid_t pid =
      spawn({write_case(dir, kSlowDisk).string(), "--out", out.string()}, dir / "1.log");
  const fs::path staging = staging_of(out, pid);
  ASSERT_TRUE(wait_for_rows(staging / "history.csv", 1, pid, 240.0)) << read(dir / "1.log");
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid, 60.0), 128 + SIGKILL);
  // Nothing published, nothing half-written: step 0 complete in the staging directory.
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(nlohmann::json::parse(read(staging / "summary.json"))["steps"].size(), 1u);
  EXPECT_TRUE(fs::exists(staging / "checkpoint.bin"));
  // The next run into the same target says where the killed run's files are.
  const fs::path log = dir / "2.log";
  EXPECT_EQ(
      wait_exit(spawn({write_case(dir, kDisk, "other.toml").string(), "--out", out.string()}, log),
                300.0),
      0)
      << read(log);
  EXPECT_NE(read(log).find(staging.string() + " holds the files of an earlier run"),
            std::string::npos)
      << read(log);
  EXPECT_TRUE(fs::exists(staging / "summary.json"));  // left for the user to resume or delete
}

// --- checkpoints given to --resume ---

TEST(RunCheckpoint, ACorruptCheckpointIsExitTwoNamingTheFile) {
  const fs::path dir = fresh_dir("corrupt");
  const fs::path out = dir / "disk";
  const fs::path c = write_case(dir, kDisk);
  ASSERT_EQ(
      run({c.string(), "--out", out.string(), "--set", "continuation.values=[0.5]"}, dir / "1.log"),
      0);
  const std::string good = read(out / "checkpoint.bin");
  const fs::path file = out / "checkpoint.bin";
  auto resume_message = [&](const std::string& tag) {
    const fs::path log = dir / (tag + ".log");
    const int code = run({c.string(), "--resume", out.string(), "--out", (dir / tag).string(),
                          "--set", "continuation.values=[0.5]"},
                         log);
    EXPECT_EQ(code, 2) << tag << ": " << read(log);
    EXPECT_FALSE(fs::exists(dir / tag)) << tag << ": no output written";
    return read(log);
  };
  auto expect_names = [&](const std::string& msg, const std::string& what) {
    EXPECT_NE(msg.find("corrupt checkpoint"), std::string::npos) << msg;
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << flipped;
  expect_names(resume_message("flipped"), "checksum mismatch");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() - 100);
  expect_names(resume_message("truncated"), "size");
  fs::remove(file);
  fs::create_directory(file);
  expect_names(resume_message("directory"), "not a regular file");
  fs::remove(file);
  fs::create_symlink("/dev/zero", file);
  expect_names(resume_message("dev_zero"), "not a regular file");
  fs::remove(file);
  std::ofstream(file, std::ios::binary) << good;
  EXPECT_EQ(run({c.string(), "--resume", out.string(), "--set", "continuation.values=[0.5]"},
                dir / "good.log"),
            0)
      << read(dir / "good.log");
}

}  // namespace
