#include "io/atomic_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "io/interrupt_cleanup.h"

namespace df {
namespace fs = std::filesystem;
namespace {

bool is_empty_folder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

/// "DIR" for "DIR/" too: the trailing slash users type would otherwise make the name empty.
fs::path normalised(fs::path p) {
  if (!p.empty() && !p.has_filename()) p = p.parent_path();
  return p;
}

/// Removes temporaries of `target` left by processes that no longer run.
void remove_stale_partials(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = partial_folder_prefix(target);
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

int rename2(const fs::path& from, const fs::path& to, unsigned flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags);
}

}  // namespace

std::string partial_folder_prefix(const fs::path& target) {
  return normalised(target).filename().string() + ".partial-";
}

AtomicFolder::AtomicFolder(fs::path target, Overwrite overwrite, MayReplace may_replace)
    : target_(normalised(std::move(target))), overwrite_(overwrite), may_replace_(std::move(may_replace)) {
  if (target_.empty()) throw InputError("output folder name is empty");
  check_target();
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir))
    throw InputError(target_.string(), "cannot create its parent folder '" + dir.string() + "': " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(target_.string(), "its parent folder '" + dir.string() + "' is not writable: " + std::strerror(errno));
  remove_stale_partials(target_);

  std::string templ = (dir / (partial_folder_prefix(target_) + std::to_string(::getpid()) + "-XXXXXX")).string();
  // Registered before it exists, so that no interruption can fall between creating and registering.
  CleanupRegistration::without_interruption([&] {
    if (!::mkdtemp(templ.data()))
      throw InputError(target_.string(), "cannot create a temporary folder beside it: " + std::string(std::strerror(errno)));
    partial_ = templ;
    registration_ = std::make_unique<CleanupRegistration>(partial_);
  });
}

AtomicFolder::~AtomicFolder() {
  if (committed_ || partial_.empty()) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

void AtomicFolder::check_target() const {
  const std::string name = target_.string();
  std::error_code ec;
  if (!fs::exists(target_, ec)) return;
  if (!fs::is_directory(target_, ec)) throw InputError(name, "exists and is not a folder");
  if (is_empty_folder(target_)) return;
  if (overwrite_ == Overwrite::kNo)
    throw InputError(name, "exists and is not empty; choose a new folder or pass --force to replace it");
  if (may_replace_ && !may_replace_(target_))
    throw InputError(name, "exists and holds something dfslam did not make; refusing to replace it, even with --force");
}

void AtomicFolder::commit() {
  if (committed_) return;
  const std::string name = target_.string();
  check_target();  // again: the target may have changed during the work
  std::string failure;
  CleanupRegistration::without_interruption([&] {
    std::error_code ec;
    if (!fs::exists(target_, ec)) {
      if (rename2(partial_, target_, RENAME_NOREPLACE) == 0) return;
      if (errno == EEXIST && overwrite_ == Overwrite::kNo && !is_empty_folder(target_)) {
        failure = "it appeared during the run";
        return;
      }
      if (errno != EINVAL && errno != ENOSYS && errno != EEXIST) {
        failure = std::strerror(errno);
        return;
      }
      if (errno != EEXIST && ::rename(partial_.c_str(), target_.c_str()) == 0) return;
      if (!fs::exists(target_, ec)) {
        failure = std::strerror(errno);
        return;
      }
    }
    // Replace what is there (an empty folder, or an allowed --force): swap, then remove the old,
    // which is now at the temporary name and still registered for cleanup.
    if (rename2(partial_, target_, RENAME_EXCHANGE) == 0) {
      fs::remove_all(partial_, ec);
      return;
    }
    // No atomic exchange on this filesystem: move the old aside first.
    const fs::path old = partial_.string() + ".old";
    if (::rename(target_.c_str(), old.c_str()) != 0 || ::rename(partial_.c_str(), target_.c_str()) != 0) {
      failure = std::strerror(errno);
      ::rename(old.c_str(), target_.c_str());
      return;
    }
    fs::remove_all(old, ec);
  });
  if (!failure.empty()) {
    std::error_code ec;
    fs::remove_all(partial_, ec);
    throw InputError(name, "cannot move the finished output into place: " + failure);
  }
  committed_ = true;
  registration_.reset();
}

}  // namespace df
