#include "synth/furniture_catalog.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/error.h"
#include "synth/zip_archive.h"

#ifdef DFSLAM_HAVE_FURNITURE
#include <tiny_obj_loader.h>
#endif

namespace df::synth {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool has_word(const std::string& text, const char* word) { return text.find(word) != std::string::npos; }

/// Java properties value: \uXXXX (Latin-1 range kept as UTF-8), \t, \n, \\ and line continuations.
std::string unescape(const std::string& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != '\\' || i + 1 == v.size()) {
      out += v[i];
      continue;
    }
    const char c = v[++i];
    if (c == 'u' && i + 4 < v.size()) {
      unsigned code = 0;
      try {
        code = static_cast<unsigned>(std::stoul(v.substr(i + 1, 4), nullptr, 16));
      } catch (...) {
        continue;
      }
      i += 4;
      if (code < 0x80) {
        out += static_cast<char>(code);
      } else if (code < 0x800) {
        out += static_cast<char>(0xC0 | (code >> 6)), out += static_cast<char>(0x80 | (code & 0x3F));
      } else {
        out += static_cast<char>(0xE0 | (code >> 12)), out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
      }
    } else if (c == 't') {
      out += '\t';
    } else if (c == 'n') {
      out += '\n';
    } else {
      out += c;
    }
  }
  return out;
}

double number(const std::map<std::string, std::string>& m, const std::string& key, double fallback) {
  const auto it = m.find(key);
  if (it == m.end()) return fallback;
  try {
    return std::stod(it->second);
  } catch (...) {
    return fallback;
  }
}

std::string text(const std::map<std::string, std::string>& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? std::string() : it->second;
}

float srgb_to_linear(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::string folder_of(const std::string& member) {
  const auto k = member.rfind('/');
  return k == std::string::npos ? std::string() : member.substr(0, k + 1);
}

/// "a/b/../c" → "a/c"; drops "./" and a leading '/'.
std::string normalise(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '/')) {
    if (p.empty() || p == ".") continue;
    if (p == "..") {
      if (!parts.empty()) parts.pop_back();
      continue;
    }
    parts.push_back(p);
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

}  // namespace

const char* to_string(FurnitureKind kind) {
  switch (kind) {
    case FurnitureKind::kChair: return "chair";
    case FurnitureKind::kArmchair: return "armchair";
    case FurnitureKind::kSofa: return "sofa";
    case FurnitureKind::kTable: return "table";
    case FurnitureKind::kDesk: return "desk";
    case FurnitureKind::kBed: return "bed";
    case FurnitureKind::kShelf: return "shelf";
    case FurnitureKind::kCabinet: return "cabinet";
    case FurnitureKind::kLamp: return "lamp";
    case FurnitureKind::kPlant: return "plant";
    case FurnitureKind::kSmall: return "small";
    case FurnitureKind::kOther: return "other";
  }
  return "other";
}

FurnitureKind classify_furniture(const std::string& name_in, const std::string& tags_in, const std::string& category_in,
                                 const Eigen::Vector3d& size) {
  const std::string name = lower(name_in), all = name + " " + lower(tags_in), category = lower(category_in);
  if (category == "lights" || has_word(name, "lamp")) return FurnitureKind::kLamp;  // "desk lamp" is no desk
  if (has_word(name, "wheelchair") || has_word(name, " fan") || has_word(name, "tennis")) return FurnitureKind::kOther;
  if (has_word(name, "armchair") || has_word(name, "fauteuil")) return FurnitureKind::kArmchair;
  if (has_word(name, "sofa") || has_word(name, "couch") || has_word(name, "settee")) return FurnitureKind::kSofa;
  if (has_word(name, "bedside") || has_word(name, "nightstand") || has_word(name, "night table"))
    return FurnitureKind::kCabinet;
  if (has_word(name, "bed") && !has_word(name, "bedroom")) return size.x() > 0.8 ? FurnitureKind::kBed : FurnitureKind::kOther;
  if (has_word(name, "chair") || has_word(name, "stool")) return FurnitureKind::kChair;
  if (has_word(name, "desk")) return FurnitureKind::kDesk;
  if (has_word(name, "table") && size.z() > 0.3) return FurnitureKind::kTable;
  if (has_word(name, "shel") || has_word(name, "bookcase") || has_word(name, "book case") || has_word(name, "etagere"))
    return FurnitureKind::kShelf;
  if (has_word(name, "cabinet") || has_word(name, "dresser") || has_word(name, "chest") || has_word(name, "wardrobe") ||
      has_word(name, "sideboard") || has_word(name, "cupboard") || has_word(name, "drawer") || has_word(name, "buffet"))
    return FurnitureKind::kCabinet;
  if (has_word(all, "plant") || has_word(name, "flower") || has_word(name, "cactus") || has_word(name, "palm"))
    return FurnitureKind::kPlant;
  if (size.maxCoeff() <= 0.45) return FurnitureKind::kSmall;
  return FurnitureKind::kOther;
}

std::vector<FurnitureModel> parse_furniture_catalog(const std::string& content, const std::string& archive,
                                                    const std::string& licence) {
  // key#index → value, grouped by index.
  std::map<int, std::map<std::string, std::string>> items;
  std::stringstream ss(content);
  std::string line, pending;
  while (std::getline(ss, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!pending.empty()) {
      std::size_t k = line.find_first_not_of(" \t");
      line = pending + (k == std::string::npos ? "" : line.substr(k));
      pending.clear();
    }
    if (!line.empty() && line.back() == '\\' && (line.size() < 2 || line[line.size() - 2] != '\\')) {
      pending = line.substr(0, line.size() - 1);
      continue;
    }
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#' || line[first] == '!') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(first, eq - first);
    const std::size_t hash = key.rfind('#');
    if (hash == std::string::npos) continue;
    int index = 0;
    try {
      index = std::stoi(key.substr(hash + 1));
    } catch (...) {
      continue;
    }
    items[index][key.substr(0, hash)] = unescape(line.substr(eq + 1));
  }
  std::vector<FurnitureModel> out;
  for (const auto& [index, m] : items) {
    FurnitureModel f;
    f.archive = archive;
    f.model = normalise(text(m, "model"));
    if (f.model.empty() || lower(fs::path(f.model).extension().string()) != ".obj") continue;
    f.id = text(m, "id");
    f.name = text(m, "name");
    f.category = text(m, "category");
    f.creator = text(m, "creator");
    f.licence = licence;
    f.size = Eigen::Vector3d(number(m, "width", 0), number(m, "depth", 0), number(m, "height", 0)) / 100.0;
    if (f.size.minCoeff() <= 0) continue;
    f.elevation = number(m, "elevation", 0) / 100.0;
    f.drop_on_top = number(m, "dropOnTopElevation", -100) / 100.0;
    const std::string cat = lower(f.category);
    if (lower(text(m, "doorOrWindow")) == "true" || cat == "exterior" || cat == "vehicles" || cat == "characters" ||
        cat == "staircases" || cat == "doors and windows")
      continue;
    const std::string rot = text(m, "modelRotation");
    if (!rot.empty()) {
      std::stringstream rs(rot);
      for (double& r : f.rotation) rs >> r;
      if (!rs) f.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    }
    f.kind = classify_furniture(f.name, text(m, "tags"), f.category, f.size);
    out.push_back(std::move(f));
  }
  return out;
}

FurnitureCatalog FurnitureCatalog::open(const std::string& setting, const FurnitureCatalogOptions& options) {
  FurnitureCatalog c;
  if (setting.empty() || !furniture_support_built()) return c;
  std::string folder = setting;
  if (setting == "auto") {
    folder = kAutoFolder;
    if (!fs::is_directory(folder)) return c;
  } else if (!fs::is_directory(folder)) {
    throw InputError(folder, "synth.scene.furniture_folder: not a folder");
  }
  std::vector<std::string> archives;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file() && lower(e.path().extension().string()) == ".sh3f") archives.push_back(e.path().string());
  std::sort(archives.begin(), archives.end());
  for (const std::string& a : archives) {
    const ZipArchive zip(a);
    if (zip.find("PluginFurnitureCatalog.properties") < 0) continue;
    // The licence: the LICENSE.TXT line naming a Creative Commons licence (else one saying "license").
    std::string licence, fallback;
    if (zip.find("LICENSE.TXT") >= 0) {
      std::stringstream ls(zip.read("LICENSE.TXT"));
      std::string l;
      while (std::getline(ls, l) && licence.empty()) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        if (lower(l).find("creative commons") != std::string::npos) licence = l;
        else if (fallback.empty() && lower(l).find("licen") != std::string::npos && l.size() > 12) fallback = l;
      }
    }
    if (licence.empty()) licence = fallback.empty() ? "see LICENSE.TXT in " + fs::path(a).filename().string() : fallback;
    for (FurnitureModel& m : parse_furniture_catalog(zip.read("PluginFurnitureCatalog.properties"), a, licence)) {
      const int k = zip.find(m.model);
      if (k < 0) continue;
      m.obj_bytes = zip.members()[static_cast<std::size_t>(k)].size;
      if (m.obj_bytes > options.max_obj_bytes) continue;
      c.models_.push_back(std::move(m));
    }
  }
  return c;
}

std::vector<int> FurnitureCatalog::of_kind(FurnitureKind kind) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < models_.size(); ++i)
    if (models_[i].kind == kind) out.push_back(static_cast<int>(i));
  return out;
}

FurnitureMesh FurnitureCatalog::load(int index) const {
  const FurnitureModel& m = models_.at(static_cast<std::size_t>(index));
  const ZipArchive zip(m.archive);
  FurnitureMesh mesh = load_furniture_obj(m, zip.read(m.model), [&](const std::string& member) { return zip.read(member); });
  // A texture the archive lacks (a few models name files that are not there): the diffuse colour.
  for (FurnitureMaterial& fm : mesh.materials)
    if (!fm.texture.empty() && zip.find(fm.texture.substr(fm.texture.find("!/") + 2)) < 0) fm.texture.clear();
  return mesh;
}

#ifdef DFSLAM_HAVE_FURNITURE
namespace {
class ZipMaterialReader : public tinyobj::MaterialReader {
 public:
  ZipMaterialReader(std::string folder, const std::function<std::string(const std::string&)>& read)
      : folder_(std::move(folder)), read_(read) {}
  bool operator()(const std::string& mat_id, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* mat_map, std::string* warn, std::string* err) override {
    std::string bytes;
    try {
      bytes = read_(normalise(folder_ + mat_id));
    } catch (const std::exception&) {
      if (warn) *warn += "material file " + mat_id + " not found\n";
      return false;
    }
    std::istringstream in(bytes);
    tinyobj::LoadMtl(mat_map, materials, &in, warn, err);
    return true;
  }

 private:
  std::string folder_;
  const std::function<std::string(const std::string&)>& read_;
};
}  // namespace
#endif

FurnitureMesh load_furniture_obj(const FurnitureModel& model, const std::string& obj_text,
                                 const std::function<std::string(const std::string&)>& read_member) {
  FurnitureMesh out;
#ifdef DFSLAM_HAVE_FURNITURE
  const std::string where = model.archive + "!/" + model.model;
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in(obj_text);
  ZipMaterialReader reader(folder_of(model.model), read_member);
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader, true))
    throw InputError(where, "unreadable OBJ: " + err.substr(0, 200));
  // Sweet Home 3D's model frame: y up, front towards +z; modelRotation turns the file's axes into it.
  Eigen::Matrix3d rot;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot(r, c) = model.rotation[static_cast<std::size_t>(3 * r + c)];
  // Into the furniture frame (z up, front +y, right-handed): x' = −x... keeps the front at +y.
  Eigen::Matrix3d to_local;
  to_local << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  const Eigen::Matrix3d A = to_local * rot;
  auto sh = std::make_shared<MeshShape>();
  const bool any_uv = !attrib.texcoords.empty();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
  for (const tinyobj::shape_t& s : shapes) {
    const auto& idx = s.mesh.indices;
    for (std::size_t f = 0; f + 2 < idx.size(); f += 3) {
      const int mat = s.mesh.material_ids.empty() ? -1 : s.mesh.material_ids[f / 3];
      for (int i = 0; i < 3; ++i) {
        const tinyobj::index_t ix = idx[f + static_cast<std::size_t>(i)];
        const Eigen::Vector3d p(attrib.vertices[3 * static_cast<std::size_t>(ix.vertex_index)],
                                attrib.vertices[3 * static_cast<std::size_t>(ix.vertex_index) + 1],
                                attrib.vertices[3 * static_cast<std::size_t>(ix.vertex_index) + 2]);
        const Eigen::Vector3d q = A * p;
        lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
        sh->vertices.push_back(q.cast<float>());
        if (any_uv) {
          Eigen::Vector2f uv(0, 0);
          if (ix.texcoord_index >= 0)
            uv = Eigen::Vector2f(attrib.texcoords[2 * static_cast<std::size_t>(ix.texcoord_index)],
                                 attrib.texcoords[2 * static_cast<std::size_t>(ix.texcoord_index) + 1]);
          sh->uvs.push_back(uv);
        }
      }
      sh->triangle_material.push_back(static_cast<std::uint16_t>(mat < 0 ? materials.size() : std::size_t(mat)));
    }
  }
  if (sh->vertices.empty()) throw InputError(where, "OBJ without triangles");
  // Scale each axis to the catalogued size, footprint centred, base at z = 0.
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(1e-6));
  const Eigen::Vector3d scale = model.size.cwiseQuotient(extent);
  const Eigen::Vector3d centre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), lo.z());
  for (Eigen::Vector3f& v : sh->vertices) v = ((v.cast<double>() - centre).cwiseProduct(scale)).cast<float>();
  for (const tinyobj::material_t& m : materials) {
    FurnitureMaterial fm;
    fm.name = m.name;
    fm.diffuse = Eigen::Vector3f(srgb_to_linear(m.diffuse[0]), srgb_to_linear(m.diffuse[1]), srgb_to_linear(m.diffuse[2]));
    if (!m.diffuse_texname.empty()) {
      const std::string member = normalise(folder_of(model.model) + m.diffuse_texname);
      fm.texture = model.archive + "!/" + member;
    }
    out.materials.push_back(fm);
  }
  out.materials.push_back(FurnitureMaterial{"default", Eigen::Vector3f(0.5f, 0.5f, 0.5f), ""});  // faces without one
  out.shape = sh;
#else
  (void)model, (void)obj_text, (void)read_member;
#endif
  return out;
}

}  // namespace df::synth
