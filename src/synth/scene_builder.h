#pragma once
// The toolkit that family builders (scene_family.h) compose scenes with: materials from palettes
// of plausible indoor colours, primitives placed by centre, size and yaw, and a floor plan that
// keeps furniture from overlapping. All randomness comes from the builder's Rng, so a scene is a
// function of its seed.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "synth/furniture_catalog.h"
#include "synth/rng.h"
#include "synth/scene.h"
#include "synth/synth_options.h"

namespace df::synth {

/// An axis-aligned rectangle on the floor [m].
struct FloorRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const FloorRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  FloorRect grown(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
  Eigen::Vector2d centre() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
};

/// A rectangular room's walls, numbered 0..3: y = 0, x = length, y = width, x = 0. Positions on a
/// wall are (s, z): s along the wall, left to right as seen from inside, z height.
struct RoomFrame {
  double length = 5, width = 4, height = 2.7;  ///< [m] along x, along y, floor to ceiling

  double wall_length(int wall) const { return wall % 2 == 0 ? length : width; }
  /// Inward unit normal of a wall.
  Eigen::Vector3d normal(int wall) const;
  /// Unit direction of growing s (left to right, seen from inside).
  Eigen::Vector3d tangent(int wall) const;
  /// World point at (s, z) on a wall, `offset` in front of it.
  Eigen::Vector3d on_wall(int wall, double s, double z, double offset = 0) const;
  /// Rotation of a quad on the wall: x = tangent, y = up, z = normal (facing the room).
  Eigen::Matrix3d wall_rotation(int wall) const;
  /// Rotation of furniture standing against the wall: local y (its front) faces the room.
  Eigen::Matrix3d furniture_rotation(int wall) const;
};

class SceneBuilder {
 public:
  /// `furniture` (may be null or empty: procedural furniture only) must outlive the builder.
  SceneBuilder(Scene& scene, std::uint64_t seed, const SceneOptions& options, std::vector<std::string> image_files,
               const FurnitureCatalog* furniture = nullptr);

  Scene& scene() { return scene_; }
  Rng& rng() { return rng_; }
  const SceneOptions& options() const { return options_; }
  /// Number of clutter items: round(n × options.clutter).
  int clutter(double n) const;

  // ---- Materials --------------------------------------------------------------------------
  int texture(TextureKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float texel_size, float contrast = 1);
  int textured(TextureKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float texel_size,
               float contrast = 1, const Eigen::Vector3f& tint = Eigen::Vector3f::Ones());
  /// As textured(), but an image texture instead with probability image_texture_probability
  /// (when any were found), tinted towards `a`.
  int surface(TextureKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float texel_size, float contrast = 1);
  int flat(const Eigen::Vector3f& albedo);
  int emissive(const Eigen::Vector3f& radiance);
  /// A one-off texture (poster, paper, screen, books) of w × h texels (0: the default size).
  int one_off(TextureKind kind, const Eigen::Vector3f& a, const Eigen::Vector3f& b, int w = 0, int h = 0,
              float texture_emission = 0);

  // Palettes (linear albedo).
  Eigen::Vector3f wall_colour();
  Eigen::Vector3f wood_colour();
  Eigen::Vector3f fabric_colour();
  Eigen::Vector3f object_colour();  ///< anything goes: saturated or not
  Eigen::Vector3f neutral(double lo, double hi);  ///< a grey with a slight tint

  /// Random texture placement (offset in texels, rotation by a multiple of 90° plus a little).
  SurfaceMap random_map();

  // ---- Geometry -----------------------------------------------------------------------------
  /// A box by its centre and size, turned by `yaw` about z [rad].
  Box& box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double yaw, int material, bool bottom = true);
  /// A box with a full rotation.
  Box& box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const Eigen::Matrix3d& R, int material,
           bool bottom = true);
  Quad& quad(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector2d& size, int material);
  Cylinder& cylinder(const Eigen::Vector3d& base, double radius, double height, int material,
                     const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity());
  Sphere& sphere(const Eigen::Vector3d& centre, double radius, int material);
  void light(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector2d& size,
             const Eigen::Vector3f& radiance);
  CameraTarget& target(const Eigen::Vector3d& point, double radius, double distance, double weight, const std::string& name);

  // ---- Real furniture (furniture_catalog.h) --------------------------------------------------
  /// A catalogue model of `kind` whose catalogued size lies within [min_size, max_size] (width,
  /// depth, height [m]), with probability options().furniture_probability; -1 when there is no
  /// catalogue, none fits or the draw says procedural. Draws come from a stream of their own, and
  /// none at all without a catalogue, so scenes without one are exactly the procedural ones.
  int pick_model(FurnitureKind kind, const Eigen::Vector3d& max_size,
                 const Eigen::Vector3d& min_size = Eigen::Vector3d::Zero());
  const FurnitureModel& model(int index) const { return furniture_->models()[static_cast<std::size_t>(index)]; }
  /// Puts model `index` with its footprint centred at base.xy, its bottom at base.z, its front
  /// (local +y) turned by R. False (nothing placed) when the model cannot be loaded.
  bool place_model(int index, const Eigen::Vector3d& base, const Eigen::Matrix3d& R);

  // ---- Floor plan ---------------------------------------------------------------------------
  bool is_free(const FloorRect& r) const;
  void occupy(const FloorRect& r) { occupied_.push_back(r); }

 private:
  Scene& scene_;
  Rng rng_;
  const SceneOptions& options_;
  std::vector<std::string> images_;
  std::vector<FloorRect> occupied_;
  const FurnitureCatalog* furniture_ = nullptr;
  Rng furniture_rng_;
  /// Meshes loaded for this scene (a model used twice is loaded once) and their scene materials.
  struct LoadedModel {
    FurnitureMesh mesh;
    std::vector<int> materials;
    bool ok = false;
  };
  std::map<int, LoadedModel> loaded_;
  int paint_texture_ = -1;  ///< the one nearly uniform texture all flat() materials share
};

/// Which stretches of each wall are taken, at floor level (furniture, doors) and at eye level
/// (windows, pictures, tall furniture), so that nothing is put in front of something else.
class WallSpots {
 public:
  explicit WallSpots(const RoomFrame& room) : room_(room) {}
  /// A random free position s for something `width` wide on `wall`, in the layers asked for,
  /// at least `corner_margin` from the corners; false when there is none (after a few tries).
  bool find(Rng& rng, int wall, double width, bool floor, bool high, double* s, double corner_margin = 0.25) const;
  void take(int wall, double s, double width, bool floor, bool high);

 private:
  struct Span {
    double s0, s1;
    bool floor, high;
  };
  const RoomFrame& room_;
  std::vector<Span> spans_[4];
};

/// Rotation about z by `yaw` [rad].
Eigen::Matrix3d yaw_rotation(double yaw);

}  // namespace df::synth
