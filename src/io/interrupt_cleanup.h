#pragma once
// Removal of unfinished outputs when the program is interrupted (SIGINT, SIGTERM, SIGHUP).
//
// An interrupted run must not leave half-written results behind (DESIGN.md section 3). Outputs
// are built under temporary names (io/atomic_folder.h), and those names are registered here; a
// program that calls install_interrupt_cleanup() removes every registered path when one of these
// signals arrives, and then ends by that same signal (so its parent sees "killed by SIGINT").
//
// Signals are process-wide, so this is the one process-wide registry of the io library; it holds
// nothing else. Without install_interrupt_cleanup() (tests, other programs) registering is
// harmless and a signal ends the process as usual; stale temporaries are then removed by the
// next AtomicFolder for the same target (they carry the dead process's id).
#include <atomic>
#include <filesystem>

namespace df {

/// Call once at the start of main(), before any other thread exists: blocks the signals in every
/// thread (threads inherit the mask) and waits for them on a thread of its own, which does the
/// cleanup with ordinary code rather than inside a signal handler.
void install_interrupt_cleanup();

/// While one lives, the first SIGINT / SIGTERM / SIGHUP only sets `flag` (the work then stops by
/// itself and finishes properly, e.g. `dfslam run` writes the outputs of the frames so far); a
/// second signal ends the program as usual, with the cleanup. Several may live: the newest gets
/// the signal, and destroying one (in any order) hands the signals back to the others, so that a
/// stage can take over from the one before without a gap.
class GracefulStop {
 public:
  explicit GracefulStop(std::atomic<bool>& flag);
  ~GracefulStop();
  GracefulStop(const GracefulStop&) = delete;
  GracefulStop& operator=(const GracefulStop&) = delete;

 private:
  std::atomic<bool>* flag_;
};

/// A path removed (recursively) if the program is interrupted while the registration lives.
class CleanupRegistration {
 public:
  explicit CleanupRegistration(std::filesystem::path path);
  ~CleanupRegistration();
  CleanupRegistration(const CleanupRegistration&) = delete;
  CleanupRegistration& operator=(const CleanupRegistration&) = delete;

  /// Runs `f` while an interruption cannot remove the registered paths (so that a rename into
  /// place is not raced by the cleanup); an interruption meanwhile waits for it.
  template <typename F>
  static void without_interruption(F&& f);

 private:
  static void lock();
  static void unlock();
  long id_;
};

template <typename F>
void CleanupRegistration::without_interruption(F&& f) {
  lock();
  try {
    f();
  } catch (...) {
    unlock();
    throw;
  }
  unlock();
}

}  // namespace df
