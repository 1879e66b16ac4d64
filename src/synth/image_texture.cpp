#include "synth/image_texture.h"
#include "synth/zip_archive.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_file.h"

namespace df::synth {
namespace fs = std::filesystem;
namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::uint32_t be32(std::string_view b, std::size_t at) {
  return (std::uint32_t(static_cast<unsigned char>(b[at])) << 24) | (std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 16) |
         (std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(b[at + 3]));
}

float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

int power_of_two_near(int n, int max_side) {
  int p = 16;
  while (p * 2 <= max_side && p * 2 <= n * 1.5) p *= 2;  // nearest in the log sense
  return p;
}
}  // namespace

std::vector<std::string> find_image_textures(const std::string& setting) {
  if (setting.empty()) return {};
  std::string folder;
  if (setting == "auto") {
    for (const char* f : kAutoTextureFolders)
      if (fs::is_directory(f)) {
        folder = f;
        break;
      }
    if (folder.empty()) return {};
  } else {
    folder = setting;
    if (!fs::is_directory(folder)) throw InputError(folder, "synth.scene.texture_folder: not a folder");
  }
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = lower(e.path().extension().string());
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pat") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<unsigned char> decode_gimp_pattern(std::string_view bytes, const std::string& file, int* width, int* height) {
  if (bytes.size() < 24 || bytes.substr(20, 4) != "GPAT") throw InputError(file, "not a GIMP pattern (no GPAT magic)");
  const std::uint32_t header = be32(bytes, 0), version = be32(bytes, 4);
  const std::uint32_t w = be32(bytes, 8), h = be32(bytes, 12), depth = be32(bytes, 16);
  if (version != 1 || header < 24 || w == 0 || h == 0 || w > 16384 || h > 16384 || depth < 1 || depth > 4)
    throw InputError(file, "unsupported GIMP pattern header");
  const std::size_t need = std::size_t(header) + std::size_t(w) * h * depth;
  if (bytes.size() < need) throw InputError(file, "truncated GIMP pattern");
  std::vector<unsigned char> rgb(std::size_t(w) * h * 3);
  const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data()) + header;
  for (std::size_t i = 0; i < std::size_t(w) * h; ++i, p += depth) {
    const bool gray = depth <= 2;
    rgb[3 * i] = p[0];
    rgb[3 * i + 1] = gray ? p[0] : p[1];
    rgb[3 * i + 2] = gray ? p[0] : p[2];
  }
  *width = static_cast<int>(w), *height = static_cast<int>(h);
  return rgb;
}

LinearImage load_image_texture(const std::string& path, int max_side) {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  // "ARCHIVE!/MEMBER": an image inside a zip archive (furniture catalogues, furniture_catalog.h).
  const std::size_t bang = path.find("!/");
  if (lower(fs::path(path).extension().string()) == ".pat") {
    rgb = decode_gimp_pattern(bang == std::string::npos ? read_file(path)
                                                        : ZipArchive(path.substr(0, bang)).read(path.substr(bang + 2)),
                              path, &w, &h);
  } else {
    const ImageRgb8 img = bang == std::string::npos
                              ? read_colour_image(path)
                              : decode_colour_image(ZipArchive(path.substr(0, bang)).read(path.substr(bang + 2)), path);
    w = img.width(), h = img.height();
    rgb.resize(std::size_t(w) * h * 3);
    for (std::size_t i = 0; i < img.size(); ++i) {
      rgb[3 * i] = img.data()[i].r, rgb[3 * i + 1] = img.data()[i].g, rgb[3 * i + 2] = img.data()[i].b;
    }
  }
  float lut[256];
  for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(i / 255.0f);
  const int tw = power_of_two_near(w, max_side), th = power_of_two_near(h, max_side);
  // Box filter over each target texel's footprint in the source (periodic), with at least one
  // sample per source texel when shrinking; bilinear-free, which is fine for tiling patterns.
  const int kx = std::max(1, (w + tw - 1) / tw), ky = std::max(1, (h + th - 1) / th);
  LinearImage out(tw, th);
  for (int y = 0; y < th; ++y)
    for (int x = 0; x < tw; ++x) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int j = 0; j < ky; ++j)
        for (int i = 0; i < kx; ++i) {
          const double sx = (x + (i + 0.5) / kx) * w / tw, sy = (y + (j + 0.5) / ky) * h / th;
          const int px = std::min(w - 1, static_cast<int>(sx)), py = std::min(h - 1, static_cast<int>(sy));
          const unsigned char* p = &rgb[(std::size_t(py) * w + px) * 3];
          sum += Eigen::Vector3f(lut[p[0]], lut[p[1]], lut[p[2]]);
        }
      out.at(x, y) = sum / float(kx * ky);
    }
  return out;
}

}  // namespace df::synth
