#include "synth/scene_builder.h"

#include <cmath>

#include "synth/procedural_texture.h"

namespace df::synth {
using V3 = Eigen::Vector3f;
using V3d = Eigen::Vector3d;

Eigen::Matrix3d yaw_rotation(double yaw) { return Eigen::AngleAxisd(yaw, V3d::UnitZ()).toRotationMatrix(); }

V3d RoomFrame::normal(int wall) const {
  switch (wall & 3) {
    case 0: return V3d(0, 1, 0);
    case 1: return V3d(-1, 0, 0);
    case 2: return V3d(0, -1, 0);
    default: return V3d(1, 0, 0);
  }
}
V3d RoomFrame::tangent(int wall) const { return V3d::UnitZ().cross(normal(wall)); }
V3d RoomFrame::on_wall(int wall, double s, double z, double offset) const {
  // The wall's left end as seen from inside.
  static const double corner[4][2] = {{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const V3d c(corner[wall & 3][0] * length, corner[wall & 3][1] * width, 0);
  return c + s * tangent(wall) + z * V3d::UnitZ() + offset * normal(wall);
}
Eigen::Matrix3d RoomFrame::wall_rotation(int wall) const {
  Eigen::Matrix3d R;
  R << tangent(wall), V3d::UnitZ(), normal(wall);
  return R;
}
Eigen::Matrix3d RoomFrame::furniture_rotation(int wall) const {
  Eigen::Matrix3d R;
  R << -tangent(wall), normal(wall), V3d::UnitZ();
  return R;
}

SceneBuilder::SceneBuilder(Scene& scene, std::uint64_t seed, const SceneOptions& options, std::vector<std::string> images,
                           const FurnitureCatalog* furniture)
    : scene_(scene),
      rng_(seed),
      options_(options),
      images_(std::move(images)),
      furniture_(furniture && !furniture->empty() ? furniture : nullptr),
      furniture_rng_(rng_.fork("furniture")) {}

int SceneBuilder::pick_model(FurnitureKind kind, const V3d& max_size, const V3d& min_size) {
  if (!furniture_) return -1;
  if (!furniture_rng_.chance(options_.furniture_probability)) return -1;
  std::vector<int> fits;
  for (int i : furniture_->of_kind(kind)) {
    const V3d& sz = model(i).size;
    if ((sz.array() <= max_size.array()).all() && (sz.array() >= min_size.array()).all()) fits.push_back(i);
  }
  if (fits.empty()) return -1;
  return furniture_rng_.pick(fits);
}

bool SceneBuilder::place_model(int index, const V3d& base, const Eigen::Matrix3d& R) {
  auto it = loaded_.find(index);
  if (it == loaded_.end()) {
    LoadedModel lm;
    try {
      lm.mesh = furniture_->load(index);
      lm.ok = lm.mesh.shape != nullptr;
    } catch (const std::exception&) {
      lm.ok = false;  // an unreadable model: the caller falls back to procedural furniture
    }
    if (lm.ok) {
      for (const FurnitureMaterial& fm : lm.mesh.materials) {
        if (fm.texture.empty()) {
          lm.materials.push_back(flat(fm.diffuse));
          continue;
        }
        TextureSpec t;
        t.kind = TextureKind::kImage;
        t.image_path = fm.texture;
        Material m;
        m.texture = scene_.add_texture(t);
        m.tint = fm.diffuse.cwiseMax(0.05f);
        lm.materials.push_back(scene_.add_material(m));
      }
    }
    it = loaded_.emplace(index, std::move(lm)).first;
  }
  if (!it->second.ok) return false;
  MeshObject o;
  o.pose = SE3d(SO3d::from_matrix(R), base);
  o.shape = it->second.mesh.shape;
  o.materials = it->second.materials;
  const FurnitureModel& m = model(index);
  o.source = m.id + " (" + m.name + ", by " + m.creator + "; " + m.licence + ")";
  scene_.meshes.push_back(std::move(o));
  return true;
}

int SceneBuilder::clutter(double n) const { return static_cast<int>(std::lround(n * options_.clutter)); }

int SceneBuilder::texture(TextureKind kind, const V3& a, const V3& b, float texel_size, float contrast) {
  TextureSpec t;
  t.kind = kind;
  t.seed = rng_.bits();
  t.colour_a = a, t.colour_b = b;
  t.texel_size = texel_size;
  t.contrast = contrast;
  return scene_.add_texture(t);
}

int SceneBuilder::textured(TextureKind kind, const V3& a, const V3& b, float texel_size, float contrast, const V3& tint) {
  Material m;
  m.texture = texture(kind, a, b, texel_size, contrast);
  m.tint = tint;
  return scene_.add_material(m);
}

int SceneBuilder::surface(TextureKind kind, const V3& a, const V3& b, float texel_size, float contrast) {
  // Draw both numbers every time, so that finding images does not change the other choices.
  const bool use_image = rng_.chance(options_.image_texture_probability);
  const int pick = rng_.uniform_int(0, 1 << 20);
  if (!use_image || images_.empty()) return textured(kind, a, b, texel_size, contrast);
  TextureSpec t;
  t.kind = TextureKind::kImage;
  t.image_path = images_[static_cast<std::size_t>(pick) % images_.size()];
  t.seed = rng_.bits();
  t.texel_size = texel_size * 1.5f;
  Material m;
  m.texture = scene_.add_texture(t);
  // Tint the pattern half-way towards the palette colour, so rooms keep a coherent look.
  m.tint = (0.5f * V3::Ones() + 0.5f * a / std::max(a.maxCoeff(), 1e-3f)).cwiseMin(1.0f);
  return scene_.add_material(m);
}

int SceneBuilder::flat(const V3& albedo) {
  // Not entirely flat: a whisper of paint texture keeps even plain objects from being perfectly
  // uniform, as real surfaces never are. One grey texture serves them all, tinted.
  constexpr float kGrey = 0.5f;
  if (paint_texture_ < 0) paint_texture_ = texture(TextureKind::kPaint, V3::Constant(kGrey), V3::Constant(kGrey * 0.9f), 0.004f);
  Material m;
  m.texture = paint_texture_;
  m.tint = albedo / kGrey;
  return scene_.add_material(m);
}

int SceneBuilder::emissive(const V3& radiance) {
  Material m;
  m.tint = V3::Zero();
  m.emission = radiance;
  return scene_.add_material(m);
}

int SceneBuilder::one_off(TextureKind kind, const V3& a, const V3& b, int w, int h, float texture_emission) {
  TextureSpec t;
  t.kind = kind;
  t.seed = rng_.bits();
  t.colour_a = a, t.colour_b = b;
  t.width = w, t.height = h;
  Material m;
  m.texture = scene_.add_texture(t);
  m.texture_emission = texture_emission;
  return scene_.add_material(m);
}

V3 SceneBuilder::wall_colour() {
  // Off-whites, beiges, light greys and a few pastels, as painted interiors are.
  const int kind = rng_.pick_weighted({5, 3, 3, 2});
  if (kind == 0) return neutral(0.55, 0.75);
  if (kind == 1) return hsv_to_linear(float(rng_.uniform(0.07, 0.13)), float(rng_.uniform(0.1, 0.25)), float(rng_.uniform(0.8, 0.93)));
  if (kind == 2) return neutral(0.4, 0.6);
  return hsv_to_linear(float(rng_.uniform()), float(rng_.uniform(0.15, 0.35)), float(rng_.uniform(0.7, 0.9)));
}

V3 SceneBuilder::wood_colour() {
  return hsv_to_linear(float(rng_.uniform(0.05, 0.1)), float(rng_.uniform(0.3, 0.6)), float(rng_.uniform(0.35, 0.8)));
}

V3 SceneBuilder::fabric_colour() {
  if (rng_.chance(0.4)) return neutral(0.08, 0.45);
  return hsv_to_linear(float(rng_.uniform()), float(rng_.uniform(0.2, 0.6)), float(rng_.uniform(0.3, 0.75)));
}

V3 SceneBuilder::object_colour() {
  // Real interiors are mostly greys and muted colours, with a few strong ones.
  if (rng_.chance(0.45)) return neutral(0.05, 0.85);
  const float sat = rng_.chance(0.25) ? float(rng_.uniform(0.6, 0.9)) : float(rng_.uniform(0.15, 0.6));
  return hsv_to_linear(float(rng_.uniform()), sat, float(rng_.uniform(0.3, 0.9)));
}

V3 SceneBuilder::neutral(double lo, double hi) {
  const float v = float(rng_.uniform(lo, hi));
  const V3 tint(1 + float(rng_.uniform(-0.04, 0.04)), 1, 1 + float(rng_.uniform(-0.06, 0.04)));
  return v * tint;
}

SurfaceMap SceneBuilder::random_map() {
  SurfaceMap m;
  m.offset = Eigen::Vector2f(float(rng_.uniform(0, 4096)), float(rng_.uniform(0, 4096)));
  m.rotation = float(rng_.uniform_int(0, 3) * M_PI / 2 + rng_.uniform(-0.05, 0.05));
  return m;
}

Box& SceneBuilder::box(const V3d& centre, const V3d& size, double yaw, int material, bool bottom) {
  return box(centre, size, yaw_rotation(yaw), material, bottom);
}

Box& SceneBuilder::box(const V3d& centre, const V3d& size, const Eigen::Matrix3d& R, int material, bool bottom) {
  Box b;
  b.pose = SE3d(SO3d::from_matrix(R), centre);
  b.size = size;
  b.material = material;
  b.bottom = bottom;
  b.map = random_map();
  scene_.boxes.push_back(b);
  return scene_.boxes.back();
}

Quad& SceneBuilder::quad(const V3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector2d& size, int material) {
  Quad q;
  q.pose = SE3d(SO3d::from_matrix(R), centre);
  q.size = size;
  q.material = material;
  q.map = random_map();
  scene_.quads.push_back(q);
  return scene_.quads.back();
}

Cylinder& SceneBuilder::cylinder(const V3d& base, double radius, double height, int material, const Eigen::Matrix3d& R) {
  Cylinder c;
  c.pose = SE3d(SO3d::from_matrix(R), base);
  c.radius = radius, c.height = height;
  c.material = material;
  c.map = random_map();
  scene_.cylinders.push_back(c);
  return scene_.cylinders.back();
}

Sphere& SceneBuilder::sphere(const V3d& centre, double radius, int material) {
  Sphere s;
  s.centre = centre, s.radius = radius, s.material = material;
  s.map = random_map();
  scene_.spheres.push_back(s);
  return scene_.spheres.back();
}

void SceneBuilder::light(const V3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector2d& size, const V3& radiance) {
  AreaLight l;
  l.pose = SE3d(SO3d::from_matrix(R), centre);
  l.size = size;
  l.radiance = radiance;
  scene_.lights.push_back(l);
}

CameraTarget& SceneBuilder::target(const V3d& point, double radius, double distance, double weight, const std::string& name) {
  scene_.targets.push_back({point, radius, distance, weight, name});
  return scene_.targets.back();
}

bool WallSpots::find(Rng& rng, int wall, double width, bool floor, bool high, double* s, double corner_margin) const {
  const double len = room_.wall_length(wall);
  const double lo = corner_margin + width / 2, hi = len - corner_margin - width / 2;
  if (hi < lo) return false;
  constexpr int kTries = 24;
  for (int t = 0; t < kTries; ++t) {
    const double c = rng.uniform(lo, hi);
    bool ok = true;
    for (const Span& sp : spans_[wall & 3])
      if (((floor && sp.floor) || (high && sp.high)) && c - width / 2 < sp.s1 && sp.s0 < c + width / 2) ok = false;
    if (ok) {
      *s = c;
      return true;
    }
  }
  return false;
}

void WallSpots::take(int wall, double s, double width, bool floor, bool high) {
  spans_[wall & 3].push_back({s - width / 2, s + width / 2, floor, high});
}

bool SceneBuilder::is_free(const FloorRect& r) const {
  for (const FloorRect& o : occupied_)
    if (r.overlaps(o)) return false;
  return true;
}

}  // namespace df::synth
