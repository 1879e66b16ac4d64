#include "io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"

namespace df {
namespace fs = std::filesystem;

void check_output_file(const fs::path& path, Overwrite overwrite) {
  const std::string name = path.string();
  if (name.empty()) throw InputError("output file name is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(name, "is a folder; expected the name of a file to write");
  if (overwrite == Overwrite::kNo && fs::exists(path, ec))
    throw InputError(name, "exists already; not overwriting it (choose another name, or pass --force)");
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw InputError(name, "folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(name, "folder '" + dir.string() + "' is not writable: " + std::strerror(errno));
}

void write_file_atomic(const fs::path& path, std::string_view bytes, Overwrite overwrite) {
  const std::string name = path.string();
  std::error_code ec;
  check_output_file(path, overwrite);
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");

  // Unique per process and call, so that concurrent writers never share a temporary.
  static std::atomic<unsigned> counter{0};
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter.fetch_add(1)));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const int err = errno;
      throw InputError(name, "cannot create a file in folder '" + dir.string() + "': " + std::strerror(err));
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw InputError(name, "writing failed (disk full?)");
    }
  }
  if (overwrite == Overwrite::kNo) {
    // link() fails if the target appeared meanwhile, so even a race cannot replace a file.
    if (::link(tmp.c_str(), path.c_str()) != 0) {
      const int err = errno;
      fs::remove(tmp, ec);
      throw InputError(name, err == EEXIST ? "exists already; not overwriting it" : std::strerror(err));
    }
    fs::remove(tmp, ec);
    return;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();  // before remove() reuses ec
    fs::remove(tmp, ec);
    throw InputError(name, "cannot rename the temporary file into place: " + why);
  }
}

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace df
