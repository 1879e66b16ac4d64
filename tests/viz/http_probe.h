#pragma once
// A bare HTTP/1.1 client on POSIX sockets for the server tests: it sends the request target
// exactly as given (no normalising of "..", "%2e%2e" or "//"), which library clients would not.
#include <string>

namespace df::test {

struct HttpAnswer {
  int status = 0;  ///< 0 when no answer came
  std::string body;
};

HttpAnswer http_get(int port, const std::string& target);
/// A TCP socket connected to 127.0.0.1:port, or −1; the caller closes it.
int connect_loopback(int port);

}  // namespace df::test
