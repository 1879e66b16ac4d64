#pragma once
// Real furniture models from Sweet Home 3D catalogues (.sh3f: a zip of OBJ/MTL models, their
// textures and PluginFurnitureCatalog.properties), as Debian's sweethome3d-furniture package
// installs them in /usr/share/sweethome3d/furniture (about 800 models under CC-0 and CC-BY; the
// creator of every model used is kept with it, FurnitureModel::creator, and listed in scene.yaml).
// Nothing here is required: without the package (or without minizip / tinyobjloader at build
// time) the catalogue is empty and scenes keep their procedural furniture.
//
// A model is scaled to its catalogued width × depth × height (centimetres in the catalogue) and
// put into the furniture frame of scene_builder.h: z up, base at z = 0, centred on its footprint,
// its front (Sweet Home 3D's +z) facing local +y.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "synth/scene.h"

namespace df::synth {

/// What a model is used as, from its name, tags and category.
enum class FurnitureKind { kChair, kArmchair, kSofa, kTable, kDesk, kBed, kShelf, kCabinet, kLamp, kPlant, kSmall, kOther };
const char* to_string(FurnitureKind kind);

struct FurnitureModel {
  std::string archive;            ///< the .sh3f file
  std::string model;              ///< OBJ member inside it
  std::string id, name, category, creator, licence;  ///< licence: the archive's LICENSE.TXT first line with text
  FurnitureKind kind = FurnitureKind::kOther;
  Eigen::Vector3d size{1, 1, 1};  ///< [m] width (x), depth (y), height (z)
  double elevation = 0;           ///< [m] catalogued height above the floor (wall lamps, shelves)
  double drop_on_top = -1;        ///< [m] height where things can be put on it (-1: unknown)
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< modelRotation (row-major), model axes
  std::size_t obj_bytes = 0;      ///< size of the OBJ (a proxy for its triangle count)
};

/// A loaded model: triangles in the furniture frame [m], and its materials (diffuse colour, an
/// optional texture as an archive member path "ARCHIVE!/MEMBER", usable as TextureSpec::image_path).
struct FurnitureMaterial {
  std::string name;
  Eigen::Vector3f diffuse{0.7f, 0.7f, 0.7f};  ///< linear albedo
  std::string texture;                         ///< "" or "archive!/member"
};
/// A triangle mesh in an object frame (scene.h's MeshShape), plus its materials.
struct FurnitureMesh {
  std::shared_ptr<const MeshShape> shape;
  std::vector<FurnitureMaterial> materials;  ///< indexed by MeshShape::triangle_material
};

struct FurnitureCatalogOptions {
  std::size_t max_obj_bytes = 3000000;  ///< larger models (many triangles) are left out
};

class FurnitureCatalog {
 public:
  /// Folders searched by "auto".
  static constexpr const char* kAutoFolder = "/usr/share/sweethome3d/furniture";
  /// The catalogues (*.sh3f, sorted by name) in the folder `setting` names: "" none, "auto"
  /// kAutoFolder when it exists, or a path (InputError when it is not a folder). Indoor models
  /// only (no doors, windows, vehicles, people, exteriors, staircases).
  static FurnitureCatalog open(const std::string& setting, const FurnitureCatalogOptions& options = {});

  const std::vector<FurnitureModel>& models() const { return models_; }
  bool empty() const { return models_.empty(); }
  /// Indices of the models of a kind (in catalogue order).
  std::vector<int> of_kind(FurnitureKind kind) const;
  /// Loads, orients and scales a model; InputError naming archive and member when it is unreadable.
  FurnitureMesh load(int index) const;

 private:
  std::vector<FurnitureModel> models_;
};

/// Parses PluginFurnitureCatalog.properties text (Java properties, \uXXXX escapes) into models
/// of `archive`; `licence` is stored with each.
std::vector<FurnitureModel> parse_furniture_catalog(const std::string& text, const std::string& archive,
                                                    const std::string& licence);
/// The kind of a model from its name, tags and category (keywords).
FurnitureKind classify_furniture(const std::string& name, const std::string& tags, const std::string& category,
                                 const Eigen::Vector3d& size);

/// Parses an OBJ (with its MTL files read through `read_member`, relative to the OBJ's folder)
/// into a mesh oriented by `model.rotation` and scaled to model.size in the furniture frame.
FurnitureMesh load_furniture_obj(const FurnitureModel& model, const std::string& obj_text,
                                 const std::function<std::string(const std::string&)>& read_member);

}  // namespace df::synth
