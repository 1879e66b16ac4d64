#include "io/ply_file.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/error.h"
#include "io/text_parsing.h"

namespace df {
namespace {
enum class Format { kAscii, kLittleEndian, kBigEndian };
enum class Type { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

std::optional<Type> type_from_name(std::string_view s) {
  if (s == "char" || s == "int8") return Type::kInt8;
  if (s == "uchar" || s == "uint8") return Type::kUInt8;
  if (s == "short" || s == "int16") return Type::kInt16;
  if (s == "ushort" || s == "uint16") return Type::kUInt16;
  if (s == "int" || s == "int32") return Type::kInt32;
  if (s == "uint" || s == "uint32") return Type::kUInt32;
  if (s == "float" || s == "float32") return Type::kFloat32;
  if (s == "double" || s == "float64") return Type::kFloat64;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUInt8:
      return 1;
    case Type::kInt16:
    case Type::kUInt16:
      return 2;
    case Type::kInt32:
    case Type::kUInt32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

/// Whether an ascii value fits the declared type (binary values always do). Out-of-range
/// conversions to integers or float are undefined behaviour, so they are rejected up front.
bool fits(Type t, double v) {
  switch (t) {
    case Type::kInt8:
      return v >= INT8_MIN && v <= INT8_MAX;
    case Type::kUInt8:
      return v >= 0 && v <= UINT8_MAX;
    case Type::kInt16:
      return v >= INT16_MIN && v <= INT16_MAX;
    case Type::kUInt16:
      return v >= 0 && v <= UINT16_MAX;
    case Type::kInt32:
      return v >= INT32_MIN && v <= INT32_MAX;
    case Type::kUInt32:
      return v >= 0 && v <= UINT32_MAX;
    case Type::kFloat32:
      return !std::isfinite(v) || std::abs(v) <= std::numeric_limits<float>::max();
    case Type::kFloat64:
      return true;
  }
  return false;
}

struct Property {
  std::string name;
  Type type = Type::kFloat32;
  bool is_list = false;
  Type count_type = Type::kUInt8;
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
  std::size_t data_offset = 0;  ///< first byte after "end_header\n"
  int data_line = 0;            ///< line number of the first data line (ascii)
};

Header parse_header(std::string_view bytes, const std::string& file) {
  Header h;
  std::size_t pos = 0;
  int line = 0;
  bool have_format = false;
  while (true) {
    if (pos >= bytes.size()) throw InputError(file, line, "header", "ends before end_header");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) throw InputError(file, line + 1, "header", "ends before end_header");
    ++line;
    const std::string_view text = text::trim(bytes.substr(pos, end - pos));
    pos = end + 1;
    const auto tokens = text::split_any(text, " \t");
    if (line == 1) {
      if (text != "ply") throw InputError(file, 1, "", "not a PLY file (the first line must be 'ply')");
      continue;
    }
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") break;
    if (tokens[0] == "format") {
      if (tokens.size() != 3) throw InputError(file, line, "format", "expected 'format <type> 1.0'");
      if (tokens[1] == "ascii")
        h.format = Format::kAscii;
      else if (tokens[1] == "binary_little_endian")
        h.format = Format::kLittleEndian;
      else if (tokens[1] == "binary_big_endian")
        h.format = Format::kBigEndian;
      else
        throw InputError(file, line, "format", "unknown format " + text::quote(tokens[1]));
      have_format = true;
    } else if (tokens[0] == "element") {
      if (tokens.size() != 3) throw InputError(file, line, "element", "expected 'element <name> <count>'");
      const std::int64_t count = text::parse_int64(tokens[2], file, line, "element count");
      if (count < 0) throw InputError(file, line, "element count", "must be >= 0");
      h.elements.push_back({std::string(tokens[1]), count, {}});
    } else if (tokens[0] == "property") {
      if (h.elements.empty()) throw InputError(file, line, "property", "before any element");
      Property p;
      if (tokens.size() == 5 && tokens[1] == "list") {
        const auto ct = type_from_name(tokens[2]);
        const auto it = type_from_name(tokens[3]);
        if (!ct || !it || !is_integer(*ct)) throw InputError(file, line, "property", "bad list types");
        p = {std::string(tokens[4]), *it, true, *ct};
      } else if (tokens.size() == 3) {
        const auto t = type_from_name(tokens[1]);
        if (!t) throw InputError(file, line, "property", "unknown type " + text::quote(tokens[1]));
        p = {std::string(tokens[2]), *t, false, Type::kUInt8};
      } else {
        throw InputError(file, line, "property", "expected 'property <type> <name>' or 'property list ...'");
      }
      h.elements.back().properties.push_back(std::move(p));
    } else {
      throw InputError(file, line, "header", "unknown keyword " + text::quote(tokens[0]));
    }
  }
  if (!have_format) throw InputError(file, line, "format", "missing");
  h.data_offset = pos;
  h.data_line = line + 1;
  return h;
}

/// Reads values of the body one at a time, in whichever format.
class ValueReader {
 public:
  ValueReader(std::string_view data, Format format, const std::string& file, int first_line)
      : data_(data), format_(format), file_(file), line_(first_line) {}

  double read(Type type) {
    if (format_ == Format::kAscii) return read_ascii(type);
    const std::size_t n = size_of(type);
    if (data_.size() - pos_ < n) throw InputError(file_, "truncated: the data ends before the header's element counts");
    unsigned char b[8];
    for (std::size_t i = 0; i < n; ++i)
      b[i] = static_cast<unsigned char>(data_[pos_ + (format_ == Format::kLittleEndian ? i : n - 1 - i)]);
    pos_ += n;
    // b now holds the value in little-endian order; assemble it portably.
    std::uint64_t u = 0;
    for (std::size_t i = 0; i < n; ++i) u |= std::uint64_t(b[i]) << (8 * i);
    switch (type) {
      case Type::kInt8:
        return static_cast<std::int8_t>(u);
      case Type::kUInt8:
        return static_cast<std::uint8_t>(u);
      case Type::kInt16:
        return static_cast<std::int16_t>(u);
      case Type::kUInt16:
        return static_cast<std::uint16_t>(u);
      case Type::kInt32:
        return static_cast<std::int32_t>(u);
      case Type::kUInt32:
        return static_cast<std::uint32_t>(u);
      case Type::kFloat32: {
        const std::uint32_t u32 = static_cast<std::uint32_t>(u);
        float f;
        std::memcpy(&f, &u32, sizeof f);
        return f;
      }
      case Type::kFloat64: {
        double d;
        std::memcpy(&d, &u, sizeof d);
        return d;
      }
    }
    return 0;
  }

  bool at_end() const { return pos_ >= data_.size(); }

 private:
  double read_ascii(Type type) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) throw InputError(file_, line_, "", "truncated: fewer values than the header declares");
    std::size_t end = pos_;
    while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) ++end;
    const std::string_view token = data_.substr(pos_, end - pos_);
    pos_ = end;
    const double v = text::parse_double(token, file_, line_, "value");
    if (is_integer(type) && (v != std::floor(v) || !std::isfinite(v)))
      throw InputError(file_, line_, "value", "expected an integer, got " + text::quote(token));
    if (!fits(type, v)) throw InputError(file_, line_, "value", text::quote(token) + " is out of its type's range");
    return v;
  }

  std::string_view data_;
  Format format_;
  const std::string& file_;
  int line_;
  std::size_t pos_ = 0;
};

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_float(std::string& out, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  put_u32(out, u);  // little-endian whatever the host's byte order
}

// A list longer than this in a point cloud file is corrupt (faces have a handful of indices).
constexpr double kMaxListLength = 1 << 20;
}  // namespace

std::string encode_ply(const PointCloud& cloud) {
  const std::size_t n = cloud.size();
  if (cloud.has_colours() && cloud.colours.size() != n)
    throw std::invalid_argument("PointCloud: colours must be empty or one per point");
  if (cloud.has_normals() && cloud.normals.size() != n)
    throw std::invalid_argument("PointCloud: normals must be empty or one per point");
  if (cloud.has_confidence() && cloud.confidence.size() != n)
    throw std::invalid_argument("PointCloud: confidence must be empty or one per point");
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by dfslam; positions in metres\n";
  out += "element vertex " + std::to_string(n) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_colours()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (cloud.has_confidence()) out += "property float quality\n";
  out += "end_header\n";
  const std::size_t row =
      12 + (cloud.has_normals() ? 12 : 0) + (cloud.has_colours() ? 3 : 0) + (cloud.has_confidence() ? 4 : 0);
  out.reserve(out.size() + n * row);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) put_float(out, cloud.positions[i][k]);
    if (cloud.has_normals())
      for (int k = 0; k < 3; ++k) put_float(out, cloud.normals[i][k]);
    if (cloud.has_colours()) {
      out.push_back(static_cast<char>(cloud.colours[i].r));
      out.push_back(static_cast<char>(cloud.colours[i].g));
      out.push_back(static_cast<char>(cloud.colours[i].b));
    }
    if (cloud.has_confidence()) put_float(out, cloud.confidence[i]);
  }
  return out;
}

void write_ply(const std::string& path, const PointCloud& cloud, Overwrite overwrite) {
  write_file_atomic(path, encode_ply(cloud), overwrite);
}

PointCloud decode_ply(std::string_view bytes, const std::string& file) {
  const Header h = parse_header(bytes, file);
  ValueReader reader(bytes.substr(h.data_offset), h.format, file, h.data_line);
  PointCloud cloud;
  bool seen_vertex = false;
  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex";
    if (is_vertex && seen_vertex) throw InputError(file, "more than one vertex element");
    int xyz[3] = {-1, -1, -1}, nxyz[3] = {-1, -1, -1}, rgb[3] = {-1, -1, -1}, quality = -1;
    if (is_vertex) {
      seen_vertex = true;
      static const char* const kPos[] = {"x", "y", "z"};
      static const char* const kNormal[] = {"nx", "ny", "nz"};
      static const char* const kColour[] = {"red", "green", "blue"};
      for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
        const Property& p = e.properties[i];
        if (!p.is_list && p.name == "quality") quality = i;
        for (int k = 0; k < 3; ++k) {
          if (p.is_list) continue;
          if (p.name == kPos[k]) xyz[k] = i;
          if (p.name == kNormal[k]) nxyz[k] = i;
          if (p.name == kColour[k]) {
            if (p.type != Type::kUInt8) throw InputError(file, 0, p.name, "colour properties must be uchar");
            rgb[k] = i;
          }
        }
      }
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) throw InputError(file, 0, "vertex", "needs properties x, y and z");
    }
    const bool normals = is_vertex && nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0;
    const bool colours = is_vertex && rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0;
    if (e.properties.empty()) continue;  // an element without properties has no data to read
    std::vector<double> values(e.properties.size());
    // Counts come from the file: grow with the data rather than reserving what the header claims.
    for (std::int64_t item = 0; item < e.count; ++item) {
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        if (!p.is_list) {
          values[i] = reader.read(p.type);
          continue;
        }
        const double len = reader.read(p.count_type);
        if (len < 0 || len > kMaxListLength) throw InputError(file, 0, p.name, "implausible list length");
        for (int k = 0; k < static_cast<int>(len); ++k) reader.read(p.type);
      }
      if (!is_vertex) continue;
      auto vec = [&](const int(&idx)[3]) {
        Eigen::Vector3f out;
        for (int k = 0; k < 3; ++k) {
          const double v = values[idx[k]];
          if (!fits(Type::kFloat32, v)) throw InputError(file, 0, "vertex", "a value is beyond float range");
          out[k] = static_cast<float>(v);
        }
        return out;
      };
      cloud.positions.push_back(vec(xyz));
      if (normals) cloud.normals.push_back(vec(nxyz));
      if (colours)
        cloud.colours.push_back({static_cast<std::uint8_t>(values[rgb[0]]), static_cast<std::uint8_t>(values[rgb[1]]),
                                 static_cast<std::uint8_t>(values[rgb[2]])});
      if (quality >= 0) {
        if (!fits(Type::kFloat32, values[quality])) throw InputError(file, 0, "quality", "a value is beyond float range");
        cloud.confidence.push_back(static_cast<float>(values[quality]));
      }
    }
  }
  if (!seen_vertex) throw InputError(file, 0, "vertex", "the file has no vertex element");
  return cloud;
}

PointCloud read_ply(const std::string& path) { return decode_ply(read_file(path), path); }

}  // namespace df
