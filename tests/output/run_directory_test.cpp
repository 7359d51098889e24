// RunDirectory: staging, the lock, and where publish() puts the files for every outcome.
#include "memshell/output/run_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "memshell/core/error.h"

namespace memshell::output {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("memshell_run_directory_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes a run's summary.json and steps/ with a marker into dir.
void fake_run(const fs::path& dir, const std::string& marker) {
  fs::create_directories(dir / "steps");
  std::ofstream(dir / "summary.json") << marker;
  std::ofstream(dir / "steps" / "step_0000.vtp") << marker;
}

TEST(RunDirectory, AFreshTargetIsTheStagingDirectoryRenamed) {
  const fs::path d = fresh_dir("fresh");
  const fs::path target = d / "out" / "case";
  fs::path staging;
  {
    RunDirectory rd(target);
    staging = rd.staging();
    EXPECT_EQ(staging.parent_path(), target.parent_path());
    EXPECT_TRUE(fs::is_directory(staging));
    EXPECT_FALSE(fs::exists(target));  // nothing there until the run ends
    fake_run(staging, "new");
    EXPECT_EQ(rd.publish(RunOutcome::failed, false), target);  // nothing to protect
  }
  EXPECT_EQ(read(target / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(staging));
}

TEST(RunDirectory, ASecondRunIntoTheTargetIsRefusedWhileTheFirstHoldsTheLock) {
  const fs::path d = fresh_dir("lock");
  const fs::path target = d / "case";
  {
    RunDirectory first(target);
    try {
      RunDirectory second(target);
      ADD_FAILURE() << "the second run was not refused";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), (d / ".case.lock").string());
      EXPECT_EQ(e.key(), "--out");
    }
    first.discard();
  }
  EXPECT_NO_THROW(RunDirectory again(target));  // released with the first
}

TEST(RunDirectory, EarlierResultsAreKeptForEveryOutcomeUnlessReplaced) {
  const fs::path d = fresh_dir("outcomes");
  const fs::path target = d / "case";
  fake_run(target, "earlier");
  std::ofstream(target / "notes.txt") << "not a run's";
  for (const RunOutcome outcome : {RunOutcome::failed, RunOutcome::interrupted}) {
    RunDirectory rd(target);
    fake_run(rd.staging(), "new");
    EXPECT_TRUE(rd.target_holds_results());
    const fs::path where = rd.publish(outcome, false);
    EXPECT_EQ(where, d / (outcome == RunOutcome::failed ? "case.failed-1" : "case.interrupted-1"));
    EXPECT_EQ(read(where / "summary.json"), "new");
    EXPECT_EQ(read(target / "summary.json"), "earlier");
  }
  {
    RunDirectory rd(target);
    fake_run(rd.staging(), "succeeded");
    EXPECT_EQ(rd.publish(RunOutcome::succeeded, false), target);
  }
  EXPECT_EQ(read(target / "summary.json"), "succeeded");
  EXPECT_EQ(read(d / "case.old-1" / "summary.json"), "earlier");
  EXPECT_EQ(read(d / "case.old-1" / "steps" / "step_0000.vtp"), "earlier");
  EXPECT_EQ(read(target / "notes.txt"), "not a run's");  // stays with the target
  {
    RunDirectory rd(target);
    std::ofstream(rd.staging() / "summary.json") << "replacing";  // no steps/ this time
    EXPECT_EQ(rd.publish(RunOutcome::failed, true), target);
  }
  EXPECT_EQ(read(target / "summary.json"), "replacing");
  EXPECT_FALSE(fs::exists(target / "steps"));  // the earlier run's steps went with it
  EXPECT_FALSE(fs::exists(d / "case.old-2"));
  EXPECT_FALSE(fs::exists(d / "case.failed-2"));
}

TEST(RunDirectory, ATargetThatIsNotADirectoryOrHasNoNameIsRefused) {
  const fs::path d = fresh_dir("bad");
  std::ofstream(d / "file") << "x";
  EXPECT_THROW(RunDirectory(d / "file"), InputError);
  EXPECT_THROW(RunDirectory("."), InputError);  // nothing to stage beside
  EXPECT_THROW(RunDirectory(".."), InputError);
  EXPECT_THROW(RunDirectory("/"), InputError);
  RunDirectory slash(d / "case/");  // a trailing separator names the same directory
  EXPECT_EQ(slash.target(), d / "case");
  slash.discard();
}

}  // namespace
}  // namespace memshell::output
