#pragma once
// The output directory of one run, staged and published so that a run never mixes its files
// with another run's and never destroys earlier results unless asked to:
//  - the run writes into a fresh staging directory beside the target,
//    <parent>/.<name>.staging-<pid>, so no stale steps/*.vtp or final.* of an earlier run
//    can end up beside the new result.pvd;
//  - <parent>/.<name>.lock is held (flock) for the whole run: a second run into the same
//    target is refused while the first is alive; the kernel drops the lock when a process
//    dies, even by SIGKILL, so it never goes stale;
//  - publish() moves the staging directory into place: by one rename (atomic) where the
//    target is absent or empty, else entry by entry. Files in the target that are not a
//    run's (a script's log, a case file) stay. Earlier results in the target (a run's
//    files: summary.json, history.csv, result.pvd, steps/, final.*, checkpoint.bin) are
//    kept beside (<name>.old-<n>) when the run succeeded, or, for a run that did not,
//    stay untouched while the new files go beside them (<name>.failed-<n>,
//    <name>.interrupted-<n>), unless the caller asks to replace them.
// A run killed before publishing leaves its staging directory (every file in it complete:
// files are written atomically); it can be resumed from (memshell run --resume).

#include <filesystem>
#include <string>
#include <vector>

namespace memshell::output {

enum class RunOutcome { succeeded, failed, interrupted };

class RunDirectory {
 public:
  /// Takes the lock and creates the staging directory (and the target's parent).
  /// @param[in] target  the directory the results are published to, e.g. out/<case name>
  /// @throws InputError (key "--out") naming the target if it is not a directory or cannot be
  ///         created, and naming the lock file if another run holds it
  explicit RunDirectory(std::filesystem::path target);
  /// Releases the lock. An unpublished staging directory stays (see the header comment).
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  /// Whether the target holds a run's files now (an earlier run's, before publish()).
  bool target_holds_results() const;
  /// Staging directories of earlier runs into the same target that were killed before they
  /// published (their lock is free now that this run holds it).
  std::vector<std::filesystem::path> abandoned() const;

  /// Moves the run's files into place and returns where they now are (header comment).
  /// Earlier results in the target: replace_earlier deletes them; otherwise a succeeded run
  /// moves them to <target>.old-<n> and a run that did not succeed goes to
  /// <target>.failed-<n> or <target>.interrupted-<n> (n = 1, 2, ...: the first free),
  /// leaving the target as it was.
  /// @throws Error naming the directories if a rename fails
  std::filesystem::path publish(RunOutcome outcome, bool replace_earlier);
  /// Removes the staging directory (a run refused before it wrote anything).
  void discard();

 private:
  std::filesystem::path target_, staging_, lock_;
  int lock_fd_ = -1;
};

}  // namespace memshell::output
