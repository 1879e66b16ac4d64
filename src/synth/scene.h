#pragma once
// The description of a procedural scene: what is where and what it is made of, before anything is
// tessellated or rendered. Scene builders (scene_family.h) fill it from a seed; the renderer
// (scene_renderer.h) turns it into triangles, textures and baked lighting.
//
// World frame: metres, z up (gravity along −z), the floor at z = 0. Colours are linear RGB
// (albedo in [0, 1]; radiance unbounded).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/se3.h"

namespace df::synth {

/// Kinds of surface texture. Procedural ones are generated in surface coordinates (so they stay
/// fixed to the surface in every view) and are periodic unless stated otherwise.
enum class TextureKind {
  kPlaster,   ///< painted wall: soft multi-octave mottling and fine speckle
  kPaint,     ///< nearly uniform paint (low-texture surfaces)
  kConcrete,  ///< grey noise with pores
  kWood,      ///< wood grain: distorted rings and streaks along the grain
  kParquet,   ///< wooden planks with seams
  kTiles,     ///< square tiles with grout lines and per-tile variation
  kFabric,    ///< woven threads, optionally a plaid
  kCarpet,    ///< dense high-frequency fleck
  kMarble,    ///< veined stone
  kBooks,     ///< one-off: a row of book spines (the front of a row of books on a shelf)
  kLeaves,    ///< foliage (plants)
  kPoster,    ///< one-off (not periodic): blocks, shapes, strokes and text-like marks, sharp edges
  kPaper,     ///< one-off: a printed page, lines of text-like marks
  kScreen,    ///< one-off: a monitor showing windows and text
  kImage,     ///< an image file (image_path), resampled to a power of two, periodic
};

const char* to_string(TextureKind kind);

struct TextureSpec {
  TextureKind kind = TextureKind::kPlaster;
  std::uint64_t seed = 0;
  Eigen::Vector3f colour_a{0.6f, 0.6f, 0.6f};  ///< main albedo (linear RGB)
  Eigen::Vector3f colour_b{0.4f, 0.4f, 0.4f};  ///< second albedo (grain, grout, ink, ...)
  float contrast = 1.0f;      ///< scales the pattern's amplitude around its mean
  float texel_size = 0.003f;  ///< [m] size of one texel on the surface (periodic textures)
  std::string image_path;     ///< kImage only
  /// A kind's variant: tiles 0 plain, 1 checkerboard; -1: drawn from the seed.
  int variant = -1;
  /// Texels of a one-off texture at the default poster_texture_size of 512, scaled with it
  /// (0: poster_texture_size); powers of two, so a one-off texture can match its surface's
  /// aspect ratio.
  int width = 0, height = 0;
  bool one_off() const {
    return kind == TextureKind::kPoster || kind == TextureKind::kPaper || kind == TextureKind::kScreen ||
           kind == TextureKind::kBooks;
  }
};

struct Material {
  int texture = -1;                  ///< index into Scene::textures; -1: flat colour
  Eigen::Vector3f tint{1, 1, 1};     ///< multiplies the texture's albedo (the albedo without texture)
  Eigen::Vector3f emission{0, 0, 0}; ///< emitted radiance (lamps), added unlit
  /// The texture's albedo times this is emitted too, unlit (screens, windows showing a view).
  float texture_emission = 0;
};

/// How a texture lies on a surface: periodic textures are placed at a random offset and rotation
/// (so that two surfaces with one texture differ); `fit` stretches a one-off texture exactly once
/// over a face (posters, screens, paper), upright.
struct SurfaceMap {
  Eigen::Vector2f offset{0, 0};  ///< [texels]
  float rotation = 0;            ///< [rad]
  bool fit = false;
};

/// Faces of a box, in the order of Box::face_material.
enum BoxFace { kPosX = 0, kNegX, kPosY, kNegY, kPosZ, kNegZ };

/// An oriented box; `pose` maps box coordinates (centre at the origin) to the world.
struct Box {
  SE3d pose;
  Eigen::Vector3d size{1, 1, 1};  ///< [m] full extents along the box's x, y, z
  int material = 0;
  std::array<int, 6> face_material{-1, -1, -1, -1, -1, -1};  ///< per face, -1: `material`
  bool bottom = true;  ///< false leaves out the −z face (boxes standing on something)
  SurfaceMap map;
};

/// A rectangle in the plane z = 0 of `pose`, facing +z (its normal), x and y its sides; walls
/// keep y up so that fitted textures stand upright.
struct Quad {
  SE3d pose;
  Eigen::Vector2d size{1, 1};  ///< [m]
  int material = 0;
  SurfaceMap map;
};

/// A cylinder standing on its base: `pose` maps the base centre to the world, the axis is +z.
struct Cylinder {
  SE3d pose;
  double radius = 0.1, height = 0.2;  ///< [m]
  int material = 0;
  int cap_material = -1;  ///< -1: `material`
  bool top_cap = true, bottom_cap = true;
  SurfaceMap map;
};

struct Sphere {
  Eigen::Vector3d centre{0, 0, 0};
  double radius = 0.1;  ///< [m]
  int material = 0;
  SurfaceMap map;
};

/// A triangle mesh in its own frame [m] (loaded furniture, furniture_catalog.h); shared by the
/// objects that use it. Vertices are per triangle corner (3 per triangle, not shared), so that
/// texture coordinates can differ between the faces meeting at a point.
struct MeshShape {
  std::vector<Eigen::Vector3f> vertices;        ///< 3 per triangle
  std::vector<Eigen::Vector2f> uvs;             ///< per vertex (OBJ vt, v up), or empty
  std::vector<std::uint16_t> triangle_material; ///< per triangle, into MeshObject::materials
  std::size_t triangles() const { return vertices.size() / 3; }
};

/// A mesh placed in the world. Each triangle is a planar patch of its own (scene_geometry.h):
/// textures follow the mesh's texture coordinates, lighting is baked per triangle.
struct MeshObject {
  SE3d pose;                                 ///< mesh frame to world
  std::shared_ptr<const MeshShape> shape;
  std::vector<int> materials;                ///< scene material of each of the mesh's materials
  std::string source;                        ///< where it came from (model id and creator)
};

/// A rectangular emitter in the plane z = 0 of `pose`, emitting towards +z (Lambertian, uniform
/// radiance). It lights the scene; a visible lamp surface is a separate emissive Quad.
struct AreaLight {
  SE3d pose;
  Eigen::Vector2d size{0.5, 0.5};  ///< [m]
  Eigen::Vector3f radiance{1, 1, 1};
};

/// Something worth looking at, for trajectories: a table, a shelf, a poster wall.
struct CameraTarget {
  Eigen::Vector3d point{0, 0, 0};  ///< [m] its centre
  double radius = 0.5;             ///< [m] roughly how big it is
  double distance = 1.5;           ///< [m] a good viewing distance
  double weight = 1;               ///< relative chance of being chosen
  std::string name;
};

struct Scene {
  std::string family;        ///< the builder that made it (scene_family.h)
  std::uint64_t seed = 0;
  std::vector<TextureSpec> textures;
  std::vector<Material> materials;
  std::vector<Box> boxes;
  std::vector<Quad> quads;
  std::vector<Cylinder> cylinders;
  std::vector<Sphere> spheres;
  std::vector<MeshObject> meshes;
  std::vector<AreaLight> lights;
  Eigen::Vector3f ambient{0.3f, 0.3f, 0.3f};  ///< ambient radiance
  Eigen::AlignedBox3d room;           ///< interior bounds
  Eigen::AlignedBox3d camera_region;  ///< camera centres stay inside
  std::vector<CameraTarget> targets;  ///< at least one
  /// The primary target (index into targets) that close-range motions (xyz, rpy, desk) centre on.
  int focus = 0;
  bool close_up = false;  ///< close-range family: trajectories use close_clearance

  int add_texture(const TextureSpec& t) {
    textures.push_back(t);
    return static_cast<int>(textures.size()) - 1;
  }
  int add_material(const Material& m) {
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }
  std::size_t object_count() const {
    return boxes.size() + quads.size() + cylinders.size() + spheres.size() + meshes.size();
  }
};

}  // namespace df::synth
