#include "viz/request_path.h"

namespace df {

PathVerdict classify_request_path(const std::string& p) {
  if (p.empty() || p[0] != '/') return PathVerdict::kForbidden;
  if (p.find("//") != std::string::npos || p.find('\\') != std::string::npos) return PathVerdict::kForbidden;
  for (unsigned char c : p)
    if (c < 0x20 || c == 0x7f) return PathVerdict::kForbidden;
  // A ".." segment: "/..", "/../x", "/a/.." (also "%2e%2e", which arrives here decoded).
  for (std::size_t at = p.find(".."); at != std::string::npos; at = p.find("..", at + 1)) {
    const bool starts_segment = p[at - 1] == '/';  // at >= 1: p[0] is '/'
    const bool ends_segment = at + 2 == p.size() || p[at + 2] == '/';
    if (starts_segment && ends_segment) return PathVerdict::kForbidden;
  }
  return PathVerdict::kLookUp;
}

}  // namespace df
