// Staged, locked and published run directories (run_directory.h).
#include "memshell/output/run_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "memshell/core/error.h"

namespace memshell::output {

namespace {

namespace fs = std::filesystem;

/// <target>.<suffix>-<n> for the first n >= 1 that does not exist.
fs::path free_sibling(const fs::path& target, const std::string& suffix) {
  std::error_code ec;
  for (int n = 1;; ++n) {
    fs::path p = target;
    p += "." + suffix + "-" + std::to_string(n);
    if (!fs::exists(fs::symlink_status(p, ec))) return p;
  }
}

bool holds_anything(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir, ec) && !fs::is_empty(dir, ec);
}

/// Whether a directory entry is one a run writes (summary.json, history.csv, result.pvd,
/// steps/, final.*, checkpoint.bin) rather than someone else's file.
bool is_run_entry(const std::string& name) {
  return name == "summary.json" || name == "history.csv" || name == "result.pvd" ||
         name == "steps" || name == "checkpoint.bin" || name.rfind("final.", 0) == 0;
}

void rename_or_throw(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw Error("cannot move " + from.string() + " to " + to.string() + ": " + ec.message() +
                " (the run's files stay in " + from.string() + ")");
}

}  // namespace

RunDirectory::RunDirectory(fs::path target) {
  // "out/demo/" names out/demo; "." and ".." name no directory of their own to stage beside.
  target = target.lexically_normal();
  if (!target.has_filename() && target.has_parent_path()) target = target.parent_path();
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError(
        "the output directory must have a name of its own (got '" + target.string() + "')", "",
        "--out");
  target_ = target;
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  const fs::file_status st = fs::status(target_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError("exists and is not a directory", target_.string(), "--out");
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(
        "cannot create output directory: " + (ec ? ec.message() : std::string("not a directory")),
        target_.string(), "--out");

  lock_ = parent / ("." + name + ".lock");
  lock_fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw InputError("cannot create the lock file: " + std::string(std::strerror(errno)),
                     lock_.string(), "--out");
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(lock_fd_, pid, sizeof pid - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("another run is writing into " + target_.string() +
                         (n > 0 ? " (process " + std::string(pid, static_cast<std::size_t>(n)) + ")"
                                : std::string()) +
                         "; wait for it, or choose another --out",
                     lock_.string(), "--out");
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(lock_fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t w = ::pwrite(lock_fd_, me.data(), me.size(), 0);
  }

  staging_ = parent / ("." + name + ".staging-" + me);
  fs::remove_all(staging_, ec);  // (a killed run of the same pid: nothing else can own it)
  fs::create_directory(staging_, ec);
  if (ec) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw InputError("cannot create the staging directory: " + ec.message(), staging_.string(),
                     "--out");
  }
}

RunDirectory::~RunDirectory() {
  // The lock file goes while its flock is still held, so that a run refused for its input
  // (exit 2) leaves nothing behind. A run that opened the old file in the instant before the
  // unlink locks an unlinked file; the window is that instant, against runs started together.
  if (lock_fd_ >= 0) {
    std::error_code ec;
    fs::remove(lock_, ec);
    ::close(lock_fd_);  // releases the flock
  }
}

bool RunDirectory::target_holds_results() const {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(target_, ec))
    if (is_run_entry(e.path().filename().string())) return true;
  return false;
}

std::vector<fs::path> RunDirectory::abandoned() const {
  std::vector<fs::path> out;
  // (appended, not "." + name + ...: GCC 12 warns falsely on that concatenation, -Wrestrict)
  std::string prefix = ".";
  prefix += target_.filename().string();
  prefix += ".staging-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(staging_.parent_path(), ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) == 0 && e.path() != staging_) out.push_back(e.path());
  }
  return out;
}

fs::path RunDirectory::publish(RunOutcome outcome, bool replace_earlier) {
  std::error_code ec;
  if (!holds_anything(target_)) {
    fs::remove(target_, ec);  // an empty directory (or nothing)
    rename_or_throw(staging_, target_);
    return target_;
  }
  // The target holds files: the earlier run's (those a run writes) and maybe others, e.g. a
  // script's log or case file, which stay where they are.
  std::vector<std::string> earlier;
  for (const auto& e : fs::directory_iterator(target_, ec))
    if (is_run_entry(e.path().filename().string())) earlier.push_back(e.path().filename().string());
  if (!earlier.empty() && !replace_earlier && outcome != RunOutcome::succeeded) {
    const fs::path beside =
        free_sibling(target_, outcome == RunOutcome::failed ? "failed" : "interrupted");
    rename_or_throw(staging_, beside);
    return beside;
  }
  if (!earlier.empty()) {
    // Replaced: into a directory deleted after; kept: into <target>.old-<n>.
    const fs::path aside =
        replace_earlier ? fs::path(staging_.string() + ".earlier") : free_sibling(target_, "old");
    fs::create_directory(aside, ec);
    if (ec) throw Error("cannot create " + aside.string() + ": " + ec.message());
    for (const auto& name : earlier) rename_or_throw(target_ / name, aside / name);
    if (replace_earlier) fs::remove_all(aside, ec);
  }
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(staging_, ec)) entries.push_back(e.path());
  for (const auto& from : entries) {
    fs::remove_all(target_ / from.filename(), ec);  // (a file of that name not a run's)
    rename_or_throw(from, target_ / from.filename());
  }
  fs::remove(staging_, ec);
  return target_;
}

void RunDirectory::discard() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

}  // namespace memshell::output
