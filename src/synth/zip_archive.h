#pragma once
// Read-only access to the members of a zip archive (Sweet Home 3D's .sh3f furniture catalogues),
// through Debian's minizip. The archive is opened for each call, so a ZipArchive holds no open
// file and can be shared read-only between threads.
#include <cstddef>
#include <string>
#include <vector>

namespace df::synth {

struct ZipMember {
  std::string name;           ///< path inside the archive, '/'-separated, no leading '/'
  std::size_t size = 0;       ///< uncompressed bytes
};

class ZipArchive {
 public:
  /// Lists the archive's members; InputError naming the file when it is not a readable zip.
  explicit ZipArchive(std::string path);
  const std::string& path() const { return path_; }
  const std::vector<ZipMember>& members() const { return members_; }
  /// The member's index in members(), or -1.
  int find(const std::string& name) const;
  /// The member's bytes; InputError naming archive and member when it is missing or corrupt.
  std::string read(const std::string& name) const;

 private:
  std::string path_;
  std::vector<ZipMember> members_;
};

/// Whether this build can read zip archives and OBJ meshes (minizip and tinyobjloader were found).
bool furniture_support_built();

}  // namespace df::synth
