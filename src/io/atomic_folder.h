#pragma once
// An output folder written all-or-nothing: the files go into a temporary sibling folder, which is
// renamed into place only when the work is complete. An interrupted or failed run therefore never
// leaves a half-written folder under the name the user asked for, and never destroys what was
// there before (DESIGN.md section 3).
//
//   AtomicFolder out(args.out, args.force ? Overwrite::kYes : Overwrite::kNo);  // checks at once
//   write_everything_into(out.path());        // DIR.partial-<pid>-XXXXXX, beside DIR
//   out.commit();                             // DIR now holds exactly the new output
//
// - Construction checks the target before any work starts and throws InputError naming it: it
//   exists and is not a folder; it is a non-empty folder and `overwrite` is kNo (an empty folder
//   is fine); `overwrite` is kYes but `may_replace` says the existing folder is not ours; its
//   parent cannot be created or written. Missing parents are created.
// - path() is the temporary folder (created, empty). Write everything there.
// - commit() puts it into place. With kYes an existing target is replaced at this moment (an
//   atomic exchange where the filesystem supports it), not before, so a failed run keeps the old.
// - The destructor removes the temporary folder unless commit() succeeded, so an exception
//   leaves nothing behind; with install_interrupt_cleanup() (io/interrupt_cleanup.h) called in
//   main, so does SIGINT / SIGTERM / SIGHUP. Temporaries of processes that died otherwise
//   (SIGKILL, power loss) carry the dead process's id and are removed by the next AtomicFolder
//   for the same target.
// Not thread-safe for one object; distinct objects are independent.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "io/atomic_file.h"

namespace df {

class CleanupRegistration;

class AtomicFolder {
 public:
  /// Says whether an existing, non-empty target folder may be replaced (e.g. "it holds a
  /// sequence made by dfslam synth"); consulted only with Overwrite::kYes. Empty: any folder.
  using MayReplace = std::function<bool(const std::filesystem::path&)>;

  AtomicFolder(std::filesystem::path target, Overwrite overwrite, MayReplace may_replace = {});
  ~AtomicFolder();
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  /// The temporary folder to write into.
  const std::filesystem::path& path() const { return partial_; }
  std::string str() const { return partial_.string(); }
  /// The folder the output will have once committed.
  const std::filesystem::path& target() const { return target_; }

  /// Renames the temporary folder into place (replacing the target when allowed); throws
  /// InputError naming the target when that fails, in which case the temporary is removed too.
  void commit();
  bool committed() const { return committed_; }

 private:
  void check_target() const;

  std::filesystem::path target_, partial_;
  Overwrite overwrite_;
  MayReplace may_replace_;
  std::unique_ptr<CleanupRegistration> registration_;
  bool committed_ = false;
};

/// The prefix of temporary folders for `target` ("NAME.partial-"), e.g. for tests and listings.
std::string partial_folder_prefix(const std::filesystem::path& target);

}  // namespace df
