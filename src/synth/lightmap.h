#pragma once
// Baked Lambertian lighting. Diffuse shading does not depend on the viewpoint, so the light that
// reaches every surface point (area lights with soft shadows, plus an ambient term darkened by
// ambient occlusion) is computed once per scene on a grid of texels per patch, and rendering only
// looks it up. This makes frames cheap, and it makes shading exactly consistent across views, as
// brightness constancy (photometric tracking, the network's warping) assumes.
//
// Stored per texel: the factor that turns albedo into outgoing radiance,
//   E = ambient · AO + Σ_lights L_e · (1/π) ∫ cosθ cosθ' / r² · V dA,
// so a surface of albedo ρ appears with radiance ρ · E.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "synth/ray_caster.h"
#include "synth/scene.h"
#include "synth/scene_geometry.h"
#include "synth/synth_options.h"

namespace df::synth {

/// Lays out every patch's lightmap grid (texels at most options.lightmap_texel apart, at least
/// 2 × 2, spanning the patch corner to corner) and bakes it. Texels whose point lies under other
/// geometry (covered: behind a poster, under a box) take the mean of their uncovered neighbours,
/// so that no dark halo bleeds out from under objects. Returns all texels, patch after patch.
std::vector<Eigen::Vector3f> bake_lighting(const Scene& scene, SceneGeometry& geometry, const RayCaster& caster,
                                           const LightingOptions& options, int threads);

/// The baked factor at (u, v) on a patch (bilinear between its texels).
inline Eigen::Vector3f lightmap_lookup(const std::vector<Eigen::Vector3f>& texels, const Patch& p,
                                       const Eigen::Vector2f& uv) {
  if (p.lightmap_width == 1) return texels[static_cast<std::size_t>(p.lightmap_offset)];  // a small mesh triangle
  const float fx = std::clamp(uv.x() / std::max(p.extent.x(), 1e-6f), 0.0f, 1.0f) * float(p.lightmap_width - 1);
  const float fy = std::clamp(uv.y() / std::max(p.extent.y(), 1e-6f), 0.0f, 1.0f) * float(p.lightmap_height - 1);
  const int x0 = std::min(static_cast<int>(fx), p.lightmap_width - 2);
  const int y0 = std::min(static_cast<int>(fy), p.lightmap_height - 2);
  const float ax = fx - float(x0), ay = fy - float(y0);
  const Eigen::Vector3f* r0 = texels.data() + p.lightmap_offset + static_cast<std::size_t>(y0) * p.lightmap_width + x0;
  const Eigen::Vector3f* r1 = r0 + p.lightmap_width;
  return (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) + ay * ((1 - ax) * r1[0] + ax * r1[1]);
}

}  // namespace df::synth
