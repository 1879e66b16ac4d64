#include "synth/zip_archive.h"

#include <algorithm>

#include "core/error.h"

#ifdef DFSLAM_HAVE_FURNITURE
#include <minizip/unzip.h>
#endif

namespace df::synth {

#ifdef DFSLAM_HAVE_FURNITURE
namespace {
struct Unz {
  unzFile f = nullptr;
  explicit Unz(const std::string& path) : f(unzOpen64(path.c_str())) {}
  ~Unz() {
    if (f) unzClose(f);
  }
  Unz(const Unz&) = delete;
  Unz& operator=(const Unz&) = delete;
};
}  // namespace

bool furniture_support_built() { return true; }

ZipArchive::ZipArchive(std::string path) : path_(std::move(path)) {
  Unz z(path_);
  if (!z.f) throw InputError(path_, "not a readable zip archive");
  for (int r = unzGoToFirstFile(z.f); r == UNZ_OK; r = unzGoToNextFile(z.f)) {
    unz_file_info64 info;
    char name[1024];
    if (unzGetCurrentFileInfo64(z.f, &info, name, sizeof name, nullptr, 0, nullptr, 0) != UNZ_OK)
      throw InputError(path_, "corrupt zip directory");
    members_.push_back({name, static_cast<std::size_t>(info.uncompressed_size)});
  }
}

std::string ZipArchive::read(const std::string& name) const {
  Unz z(path_);
  if (!z.f) throw InputError(path_, "not a readable zip archive");
  if (unzLocateFile(z.f, name.c_str(), 1) != UNZ_OK) throw InputError(path_ + "!/" + name, "no such member");
  unz_file_info64 info;
  if (unzGetCurrentFileInfo64(z.f, &info, nullptr, 0, nullptr, 0, nullptr, 0) != UNZ_OK ||
      unzOpenCurrentFile(z.f) != UNZ_OK)
    throw InputError(path_ + "!/" + name, "cannot open the member");
  std::string out(static_cast<std::size_t>(info.uncompressed_size), '\0');
  std::size_t got = 0;
  while (got < out.size()) {
    const int n = unzReadCurrentFile(z.f, out.data() + got, static_cast<unsigned>(std::min<std::size_t>(out.size() - got, 1 << 30)));
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  const int crc = unzCloseCurrentFile(z.f);
  if (got != out.size() || crc != UNZ_OK) throw InputError(path_ + "!/" + name, "truncated or corrupt member");
  return out;
}
#else
bool furniture_support_built() { return false; }
ZipArchive::ZipArchive(std::string path) : path_(std::move(path)) {
  throw InputError(path_, "this build has no zip support (minizip was not found)");
}
std::string ZipArchive::read(const std::string& name) const { throw InputError(path_ + "!/" + name, "no zip support"); }
#endif

int ZipArchive::find(const std::string& name) const {
  for (std::size_t i = 0; i < members_.size(); ++i)
    if (members_[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace df::synth
