#include "http_probe.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>

namespace df::test {

int connect_loopback(int port) {
  const int sock = socket(AF_INET, SOCK_STREAM, 0);
  if (sock < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(sock, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(sock);
    return -1;
  }
  return sock;
}

HttpAnswer http_get(int port, const std::string& target) {
  HttpAnswer answer;
  const int sock = connect_loopback(port);
  if (sock < 0) return answer;
  const std::string request = "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  if (send(sock, request.data(), request.size(), 0) != static_cast<ssize_t>(request.size())) {
    close(sock);
    return answer;
  }
  std::string raw;
  char buffer[65536];
  for (ssize_t n; (n = recv(sock, buffer, sizeof buffer, 0)) > 0;) raw.append(buffer, static_cast<std::size_t>(n));
  close(sock);
  if (raw.rfind("HTTP/1.", 0) == 0 && raw.size() > 12) answer.status = std::atoi(raw.c_str() + 9);
  const std::size_t body = raw.find("\r\n\r\n");
  if (body != std::string::npos) answer.body = raw.substr(body + 4);
  return answer;
}

}  // namespace df::test
