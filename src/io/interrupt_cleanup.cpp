#include "io/interrupt_cleanup.h"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace df {
namespace fs = std::filesystem;
namespace {

// The process-wide registry (see the header for why it exists at all).
struct Registry {
  std::recursive_mutex mutex;  // recursive: a registration may be made inside without_interruption()
  std::map<long, fs::path> paths;
  long next_id = 0;
  std::vector<std::atomic<bool>*> stops;  // the living GracefulStops' flags, newest last
};

Registry& registry() {
  static Registry r;  // constructed on first use; never destroyed before the waiting thread is
  return r;
}

sigset_t cleanup_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

[[noreturn]] void cleanup_and_die(int sig) {
  Registry& r = registry();
  r.mutex.lock();  // kept: no output may be committed or registered any more
  for (const auto& [id, path] : r.paths) {
    // A writer may still be adding files while we remove, so try a few times.
    for (int attempt = 0; attempt < 20; ++attempt) {
      std::error_code ec;
      fs::remove_all(path, ec);
      if (!fs::exists(path, ec)) break;
    }
  }
  // End by the signal itself, so the exit status says how the program ended.
  std::signal(sig, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, sig);
  pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  std::raise(sig);
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_cleanup() {
  const sigset_t set = cleanup_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  registry();  // construct it before any signal can arrive
  std::thread([set] {
    for (;;) {
      int sig = 0;
      while (sigwait(&set, &sig) != 0) {
      }
      {
        Registry& r = registry();
        std::lock_guard<std::recursive_mutex> lock(r.mutex);
        if (!r.stops.empty() && !r.stops.back()->load()) {
          r.stops.back()->store(true);  // the first signal asks the work to stop; a second one ends it
          continue;
        }
      }
      cleanup_and_die(sig);
    }
  }).detach();
}

GracefulStop::GracefulStop(std::atomic<bool>& flag) {
  Registry& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  r.stops.push_back(&flag);
  flag_ = &flag;
}

GracefulStop::~GracefulStop() {
  Registry& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  r.stops.erase(std::find(r.stops.begin(), r.stops.end(), flag_));
}

CleanupRegistration::CleanupRegistration(fs::path path) {
  Registry& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  id_ = r.next_id++;
  r.paths.emplace(id_, std::move(path));
}

CleanupRegistration::~CleanupRegistration() {
  Registry& r = registry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  r.paths.erase(id_);
}

void CleanupRegistration::lock() { registry().mutex.lock(); }
void CleanupRegistration::unlock() { registry().mutex.unlock(); }

}  // namespace df
