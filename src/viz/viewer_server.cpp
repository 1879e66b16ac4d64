#include "viz/viewer_server.h"

#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "viz/request_path.h"

namespace df {

ViewerServer::ViewerServer(const ResourceStore& store) : store_(store), server_(std::make_unique<httplib::Server>()) {
  // cpp-httplib sets SO_REUSEPORT by default, which lets a second server bind a port in use and
  // silently share it; SO_REUSEADDR alone still refuses a port someone listens on.
  server_->set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  server_->set_default_headers({{"X-Content-Type-Options", "nosniff"}, {"Cache-Control", "no-store"}});
  server_->Get(R"(.*)", [this](const httplib::Request& request, httplib::Response& response) {
    if (classify_request_path(request.path) == PathVerdict::kForbidden) {
      response.status = 403;
      response.set_content("forbidden\n", "text/plain");
      return;
    }
    if (request.path == "/api/version") {
      std::uint64_t since = 0;
      if (request.has_param("since")) since = std::strtoull(request.get_param_value("since").c_str(), nullptr, 10);
      const nlohmann::json answer = {{"version", store_.version()}, {"changed", store_.changed_since(since)}};
      response.set_content(answer.dump(), "application/json");
      ++version_requests_;
      return;
    }
    const std::optional<Resource> resource = store_.get(request.path == "/" ? "/index.html" : request.path);
    if (!resource) {
      response.status = 404;
      response.set_content("not found\n", "text/plain");
      return;
    }
    response.set_content(resource->body, resource->content_type.c_str());
  });
}

ViewerServer::~ViewerServer() { stop(); }

void ViewerServer::start(const std::string& address, int port) {
  if (port < 0 || port > 65535) throw UsageError("--port " + std::to_string(port) + ": not a port number");
  // Debian's cpp-httplib is built with CPPHTTPLIB_SEND_FLAGS 0 (no MSG_NOSIGNAL): a write to a
  // connection the peer has already reset can raise SIGPIPE, whose default ends the whole program,
  // a running SLAM job included. Ignored, the write fails with EPIPE and only that connection ends.
  // (Process-wide; the viewer's tests with vanishing clients pass with or without it, since
  // cpp-httplib stops writing at the first failed send, so this is a guard, not a fix of a seen crash.)
  std::signal(SIGPIPE, SIG_IGN);
  if (port == 0) {
    port_ = server_->bind_to_any_port(address.c_str());
    if (port_ < 0) throw InputError("cannot bind a port on " + address);
  } else {
    if (!server_->bind_to_port(address.c_str(), port))
      throw InputError("cannot listen on " + address + ":" + std::to_string(port) +
                       ": the port is in use (or the address is not this machine's); choose another with --port");
    port_ = port;
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  // stop() only stops a running server: wait for the thread to get there.
  while (!server_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void ViewerServer::wait() {
  if (thread_.joinable()) thread_.join();
}

void ViewerServer::stop() {
  server_->stop();
  wait();
}

}  // namespace df
