#include "cbfstl/io/outputs/run_directory.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <string>
#include <system_error>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"

namespace cbfstl::io {
namespace {

// `dir/` and `dir/.` name `dir`; a relative `.` names the current directory.
std::filesystem::path normalized(const std::filesystem::path& target) {
  std::filesystem::path path = std::filesystem::absolute(target).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return path;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what,
                       const std::error_code& ec) {
  throw Error(path.string() + ": " + what + ": " + ec.message());
}

// The process that made `.NAME.tmp.PID` no longer exists.
bool is_stale(const std::string& file_name, const std::string& prefix) {
  if (!file_name.starts_with(prefix) || file_name.size() == prefix.size()) return false;
  long pid = 0;
  const char* begin = file_name.data() + prefix.size();
  const char* end = file_name.data() + file_name.size();
  const auto [ptr, ec] = std::from_chars(begin, end, pid);
  if (ec != std::errc() || ptr != end || pid <= 0 || pid == static_cast<long>(getpid())) {
    return false;
  }
  return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::filesystem::path staging_path(const std::filesystem::path& target, long pid) {
  const std::filesystem::path path = normalized(target);
  // Built by appending (g++ 12 warns wrongly about `"literal" + std::string` chains).
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp.";
  name += std::to_string(pid);
  return path.parent_path() / name;
}

StagedRunDirectory::StagedRunDirectory(const std::filesystem::path& target)
    : target_(target), staging_(staging_path(target, static_cast<long>(getpid()))) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(target_, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw Error(target_.string() + ": exists and is not a directory");
  }
  const std::filesystem::path parent = staging_.parent_path();
  std::filesystem::create_directories(parent, ec);
  if (ec) fail(parent, "cannot create the directory", ec);
  // Staging directories of runs that were killed (their process is gone).
  const std::string prefix = staging_path(target_, 0).filename().string();
  const std::string stem = prefix.substr(0, prefix.size() - 1);  // without the pid `0`
  for (const auto& entry : std::filesystem::directory_iterator(parent, ec)) {
    if (is_stale(entry.path().filename().string(), stem)) {
      std::error_code ignored;
      std::filesystem::remove_all(entry.path(), ignored);
    }
  }
  std::filesystem::remove_all(staging_, ec);  // a reused pid's leftovers
  if (!std::filesystem::create_directory(staging_, ec) || ec) {
    fail(staging_, "cannot create the staging directory", ec);
  }
}

StagedRunDirectory::~StagedRunDirectory() { discard(); }

void StagedRunDirectory::discard() noexcept {
  if (!open_) return;
  open_ = false;
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

std::vector<std::filesystem::path> StagedRunDirectory::commit() {
  if (!open_) throw Error(target_.string() + ": the run was already committed or discarded");
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(staging_, ec)) {
    names.push_back(entry.path().filename().string());
  }
  if (ec) fail(staging_, "cannot list the staged run", ec);
  std::sort(names.begin(), names.end());
  std::vector<std::filesystem::path> written;
  for (const std::string& name : names) written.push_back(target_ / name);

  if (!std::filesystem::exists(target_, ec)) {
    std::filesystem::rename(staging_, target_, ec);
    if (ec) fail(target_, "cannot move the run into place", ec);
    open_ = false;
    sync_directory(staging_.parent_path());
    return written;
  }
  for (const std::string_view name : kRunFileNames) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    std::filesystem::remove(target_ / name, ec);  // absent is fine
    if (ec) fail(target_ / name, "cannot remove the earlier run's file", ec);
  }
  for (const std::string& name : names) {
    std::filesystem::rename(staging_ / name, target_ / name, ec);
    if (ec) fail(target_ / name, "cannot move the file into place", ec);
  }
  sync_directory(target_);
  discard();
  return written;
}

}  // namespace cbfstl::io
