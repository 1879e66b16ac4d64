#pragma once
// The viewer's HTTP server (cpp-httplib, Debian libcpp-httplib-dev): GET serves the resources of a
// ResourceStore and nothing else (request_path.h refuses climbing paths with 403; unknown paths
// are 404). GET /api/version answers {"version": N, "changed": [paths]} for ?since=M, so that a
// live viewer can later poll for (or stream) only what changed; a client that connects late gets
// the whole current data from /data.json. The store must outlive the server.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "viz/resource_store.h"

namespace httplib {
class Server;
}

namespace df {

class ViewerServer {
 public:
  explicit ViewerServer(const ResourceStore& store);
  ~ViewerServer();  ///< stops the server
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  /// Binds `address`:`port` (0: any free port) and serves on a background thread. InputError when
  /// the port is in use or the address cannot be bound (the port is never shared: no SO_REUSEPORT).
  /// Ignores SIGPIPE for the process, so that a client going away never ends the program.
  void start(const std::string& address, int port);
  int port() const { return port_; }
  /// GET /api/version requests answered so far: a page that polls is open somewhere.
  std::uint64_t version_requests() const { return version_requests_.load(); }
  /// Blocks until stop() (from another thread or a signal handler's thread).
  void wait();
  void stop();

 private:
  const ResourceStore& store_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<std::uint64_t> version_requests_{0};
};

}  // namespace df
