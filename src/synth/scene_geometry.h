#pragma once
// A scene turned into triangles for ray casting, plus the analytic surfaces ("patches") they
// approximate: each triangle belongs to one patch (a box face, a quad, a cylinder side or cap, a
// sphere), and shading works on the patch, not the triangle. Every patch has surface coordinates
// (u, v) in metres, in which textures are laid out and lighting is baked, so that both stay fixed
// to the surface in every view. Planar patches are exact; cylinders and spheres are tessellated
// with at most kChordTolerance between facets and the true surface.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "synth/scene.h"

namespace df::synth {

/// [m] Largest distance between a curved surface and its triangles.
constexpr double kChordTolerance = 0.001;

enum class PatchShape : std::uint8_t { kPlane, kCylinder, kSphere };

struct Patch {
  PatchShape shape = PatchShape::kPlane;
  /// Plane: the corner where (u, v) = (0, 0); cylinder: base centre; sphere: centre.
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  /// Plane: columns u axis, v axis, normal; cylinder and sphere: the local x, y, z (z the axis).
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  float radius = 0;                                  ///< [m] cylinder, sphere
  Eigen::Vector2f extent = Eigen::Vector2f::Zero();  ///< [m] the (u, v) domain is [0, extent]
  int material = 0;
  /// Texture texel coordinates = tex_matrix · (u, v) + tex_offset.
  Eigen::Matrix2f tex_matrix = Eigen::Matrix2f::Identity();
  Eigen::Vector2f tex_offset = Eigen::Vector2f::Zero();
  float texels_per_metre = 1;  ///< the mapping's scale, for the mip level
  /// Baked lighting: a lightmap_width × lightmap_height grid of texels spanning [0, extent]
  /// corner to corner, starting at lightmap_offset in the scene's lightmap (set by the baker).
  int lightmap_offset = 0, lightmap_width = 0, lightmap_height = 0;
  /// Patches of one group meet smoothly (the triangles of one mesh): the renderer anti-aliases
  /// only where the group changes. Set by tessellate_scene (each analytic patch its own).
  std::uint32_t group = 0;
  /// A mesh triangle (the others are analytic surfaces): when smaller than a lightmap texel its
  /// lighting is one texel, baked at centre_uv (its centroid), instead of a 2 × 2 grid.
  bool mesh_triangle = false;
  Eigen::Vector2f centre_uv = Eigen::Vector2f::Zero();
};

struct SceneGeometry {
  std::vector<Eigen::Vector3f> vertices;                 ///< [m] world
  std::vector<std::array<std::uint32_t, 3>> triangles;   ///< indices into vertices
  std::vector<std::uint32_t> triangle_patch;             ///< per triangle, index into patches
  std::vector<Patch> patches;
};

/// Tessellates every object of the scene. `texture_sizes[i]` is texture i's (width, height) in
/// texels, used to lay out its texture on the surfaces (fitted textures span the face exactly).
SceneGeometry tessellate_scene(const Scene& scene, const std::vector<Eigen::Vector2i>& texture_sizes);

/// Surface coordinates (u, v) [m] and the unit outward normal of a point on (or within
/// kChordTolerance of) a patch.
void surface_coordinates(const Patch& patch, const Eigen::Vector3f& p, Eigen::Vector2f* uv, Eigen::Vector3f* normal);
/// The point of the analytic surface at (u, v), and its unit outward normal.
Eigen::Vector3f surface_point(const Patch& patch, const Eigen::Vector2f& uv, Eigen::Vector3f* normal);

}  // namespace df::synth
