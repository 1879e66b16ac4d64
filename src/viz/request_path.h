#pragma once
// Which request paths the viewer even looks up. The store (resource_store.h) holds no files, so a
// path outside it is simply not found (404); paths that try to climb or escape are refused (403)
// before any lookup, so that a future file-backed resource can never be reached through them.
#include <string>

namespace df {

enum class PathVerdict { kLookUp, kForbidden };

/// `decoded_path`: the request's path after percent-decoding (cpp-httplib's Request::path).
/// Forbidden: not starting with '/', a ".." segment, a '\\', a NUL or other control character,
/// or "//" (an absolute path smuggled behind the root).
PathVerdict classify_request_path(const std::string& decoded_path);

}  // namespace df
