#include "synth/scene_family.h"

#include <cmath>

#include "core/error.h"
#include "synth/family_builders.h"
#include "synth/image_texture.h"
#include "synth/procedural_texture.h"

namespace df::synth {
using V3 = Eigen::Vector3f;
using V3d = Eigen::Vector3d;

const std::vector<SceneFamily>& all_scene_families() {
  static const std::vector<SceneFamily> kAll = {SceneFamily::kOffice,   SceneFamily::kLivingRoom,
                                                SceneFamily::kCorridor, SceneFamily::kTabletop,
                                                SceneFamily::kTexturedWall, SceneFamily::kLowTexture};
  return kAll;
}

std::string to_string(SceneFamily f) {
  switch (f) {
    case SceneFamily::kOffice: return "office";
    case SceneFamily::kLivingRoom: return "living_room";
    case SceneFamily::kCorridor: return "corridor";
    case SceneFamily::kTabletop: return "tabletop";
    case SceneFamily::kTexturedWall: return "textured_wall";
    case SceneFamily::kLowTexture: return "low_texture";
  }
  return "?";
}

SceneFamily scene_family_from_string(const std::string& name) {
  std::string names;
  for (SceneFamily f : all_scene_families()) {
    if (to_string(f) == name) return f;
    names += (names.empty() ? "" : ", ") + to_string(f);
  }
  throw UsageError("unknown scene family '" + name + "'; expected one of " + names);
}

double wall_yaw(const RoomFrame& room, int wall) {
  const V3d t = room.tangent(wall);
  return std::atan2(-t.y(), -t.x());
}

void add_lamp_grid(SceneBuilder& b, const RoomFrame& room, int nx, int ny, float radiance) {
  Rng& rng = b.rng();
  // Warm (3000 K) to cool (5000 K) white.
  const float warmth = float(rng.uniform(0, 1));
  const V3 colour = V3(1.08f, 1.0f, 0.82f) * warmth + V3(0.95f, 1.0f, 1.08f) * (1 - warmth);
  const bool strip = rng.chance(0.4);
  const Eigen::Vector2d size = strip ? Eigen::Vector2d(1.2, 0.25) : Eigen::Vector2d(0.6, 0.6);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      add_ceiling_lamp(b, room, room.length * (i + 0.5) / nx, room.width * (j + 0.5) / ny, size,
                       colour * (radiance * float(0.36 / (size.x() * size.y()))));
}

void set_room_bounds(Scene& s, const RoomFrame& room, double margin, double z0, double z1) {
  s.room = Eigen::AlignedBox3d(V3d::Zero(), V3d(room.length, room.width, room.height));
  s.camera_region = Eigen::AlignedBox3d(V3d(margin, margin, z0), V3d(room.length - margin, room.width - margin, z1));
}

void add_wall_art(SceneBuilder& b, const RoomFrame& room, WallSpots& spots, int count) {
  Rng& rng = b.rng();
  for (int k = 0; k < count; ++k) {
    const int wall = rng.uniform_int(0, 3);
    const double w = rng.uniform(0.4, 1.1), h = w * rng.uniform(0.6, 1.5);
    double s;
    if (!spots.find(rng, wall, w + 0.2, false, true, &s)) continue;
    const double z = std::min(room.height - h / 2 - 0.25, rng.uniform(1.35, 1.75));
    add_picture(b, room, wall, s, z, w, h, rng.chance(0.5));
    spots.take(wall, s, w + 0.2, false, true);
    b.target(room.on_wall(wall, s, z, 0), std::max(w, h) / 2, 1.4, 0.5, "picture");
  }
}

Scene build_scene(SceneFamily family, std::uint64_t seed, const SceneOptions& options) {
  Scene scene;
  scene.family = to_string(family);
  scene.seed = seed;
  FurnitureCatalogOptions fo;
  fo.max_obj_bytes = static_cast<std::size_t>(options.furniture_max_obj_kb) * 1000;
  const FurnitureCatalog furniture = FurnitureCatalog::open(options.furniture_folder, fo);
  SceneBuilder b(scene, hash64(seed, hash_string(scene.family)), options, find_image_textures(options.texture_folder),
                 &furniture);
  switch (family) {
    case SceneFamily::kOffice: build_office(b); break;
    case SceneFamily::kLivingRoom: build_living_room(b); break;
    case SceneFamily::kCorridor: build_corridor(b); break;
    case SceneFamily::kTabletop: build_tabletop(b); break;
    case SceneFamily::kTexturedWall: build_textured_wall(b); break;
    case SceneFamily::kLowTexture: build_low_texture(b); break;
  }
  if (scene.targets.empty()) throw std::logic_error("scene family " + scene.family + " made no camera target");
  return scene;
}

}  // namespace df::synth
