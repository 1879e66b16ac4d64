#include "synth/scene_renderer.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "synth/image_texture.h"
#include "synth/lightmap.h"
#include "synth/parallel.h"
#include "synth/procedural_texture.h"

namespace df::synth {
namespace {
using V3 = Eigen::Vector3f;

// Sub-pixel positions of the extra edge samples: the first three with the centre spread evenly
// over the pixel, then a rotated grid and more; a fixed pattern, so every render of a pose gives
// the same image.
constexpr float kEdgeOffsets[16][2] = {
    {0.35f, -0.2f},     {-0.35f, -0.2f},   {0.0f, 0.4f},      {-0.375f, 0.125f},
    {-0.375f, -0.375f}, {0.125f, -0.125f}, {0.375f, 0.375f},  {-0.125f, 0.125f},
    {0.25f, -0.25f},    {-0.25f, 0.25f},   {0.0f, -0.45f},    {0.45f, 0.0f},
    {0.0f, 0.45f},      {-0.45f, 0.0f},    {-0.25f, -0.25f},  {0.25f, 0.25f}};

constexpr std::uint32_t kNoPatch = 0xFFFFFFFFu;
constexpr int kReferencePosterSide = 512, kMinOneOffSide = 16;
constexpr int kPacket = 16;

/// log2 accurate to ~0.01 (enough for a mip level), from the float's exponent and a quadratic
/// in its mantissa; x > 0.
inline float fast_log2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const float e = static_cast<float>(static_cast<int>((bits >> 23) & 0xFF) - 127);
  bits = (bits & 0x007FFFFFu) | 0x3F800000u;  // mantissa in [1, 2)
  float m;
  std::memcpy(&m, &bits, sizeof m);
  return e + (-0.33985f * m + 2.01955f) * m - 1.6797f;  // exact at m = 1, 1.5, 2
}
constexpr int kRowsPerChunk = 4;
}  // namespace

std::vector<Texture> make_scene_textures(const Scene& scene, const SceneOptions& options, int threads) {
  std::vector<Texture> out(scene.textures.size());
  parallel_for(out.size(), threads, 1, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const TextureSpec& t = scene.textures[i];
      if (t.kind == TextureKind::kImage) {
        out[i] = Texture(load_image_texture(t.image_path, options.texture_size), true);
      } else if (t.one_off()) {
        // Sizes are given for the default 512; they scale with the option (powers of two stay so).
        auto side = [&](int n) {
          return n > 0 ? std::max(kMinOneOffSide, n * options.poster_texture_size / kReferencePosterSide)
                       : options.poster_texture_size;
        };
        const int w = side(t.width), h = side(t.height);
        out[i] = Texture(generate_procedural_texture(t, w, h, static_cast<float>(options.texture_contrast)), false);
      } else {
        const int n = options.texture_size;
        out[i] = Texture(generate_procedural_texture(t, n, n, static_cast<float>(options.texture_contrast)), true);
      }
    }
  });
  return out;
}

SceneRenderer::SceneRenderer(const Scene& scene, const SynthOptions& options)
    : scene_(scene), edge_samples_(options.render.edge_samples) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  const int threads = resolve_threads(options.render.threads);
  textures_ = make_scene_textures(scene_, options.scene, threads);
  std::vector<Eigen::Vector2i> sizes;
  for (const Texture& t : textures_) sizes.emplace_back(t.width(), t.height());
  geometry_ = tessellate_scene(scene_, sizes);
  caster_ = std::make_unique<RayCaster>(geometry_.vertices, geometry_.triangles);
  lightmap_ = bake_lighting(scene_, geometry_, *caster_, options.lighting, threads);
  prepare_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SceneRenderer::~SceneRenderer() = default;

Eigen::Vector3f SceneRenderer::shade(const RayHit& hit, const V3& origin, const V3& dir, float inv_focal) const {
  const Patch& p = geometry_.patches[geometry_.triangle_patch[hit.triangle]];
  const Material& m = scene_.materials[static_cast<std::size_t>(p.material)];
  const V3 x = origin + hit.t * dir;
  Eigen::Vector2f uv;
  V3 n;
  surface_coordinates(p, x, &uv, &n);
  V3 albedo = m.tint;
  if (m.texture >= 0) {
    const Texture& tex = textures_[static_cast<std::size_t>(m.texture)];
    const float dir_norm = dir.norm();
    // Ray cone: the pixel's footprint across the ray, widened by the incidence angle (geometric
    // mean of the footprint ellipse's axes), in texels.
    const float cos_incidence = std::max(std::abs(n.dot(dir)) / dir_norm, 0.05f);
    const float footprint = hit.t * inv_focal / dir_norm / std::sqrt(cos_incidence) * p.texels_per_metre;
    const Eigen::Vector2f tc = p.tex_matrix * uv + p.tex_offset;
    albedo = albedo.cwiseProduct(tex.sample(tc.x(), tc.y(), fast_log2(std::max(footprint, 1e-6f))));
  }
  V3 radiance = albedo.cwiseProduct(lightmap_lookup(lightmap_, p, uv)) + m.emission;
  if (m.texture_emission > 0) radiance += m.texture_emission * albedo;
  return radiance;
}

RenderedView SceneRenderer::render(const PinholeCamera& camera, const SE3d& T_wc, int threads) const {
  RenderedView v;
  render(camera, T_wc, threads, &v);
  return v;
}

void SceneRenderer::render(const PinholeCamera& cam, const SE3d& T_wc, int threads, RenderedView* out) const {
  const int w = cam.width, h = cam.height;
  if (out->radiance.width != w || out->radiance.height != h) out->radiance = LinearImage(w, h);
  if (out->depth.width() != w || out->depth.height() != h) out->depth = ImageF(w, h);
  std::vector<std::uint32_t> patch_of(static_cast<std::size_t>(w) * h, kNoPatch);
  const Eigen::Matrix3f R = T_wc.rotation().cast<float>();
  const V3 origin = T_wc.translation().cast<float>();
  const float ifx = static_cast<float>(1.0 / cam.fx), ify = static_cast<float>(1.0 / cam.fy);
  const float cx = static_cast<float>(cam.cx), cy = static_cast<float>(cam.cy);
  const float inv_focal = static_cast<float>(1.0 / std::sqrt(cam.fx * cam.fy));
  // Camera ray through (x, y) with z = 1, in the world: t along it is the z-depth.
  auto ray = [&](float x, float y) { return V3(R * V3((x - cx) * ifx, (y - cy) * ify, 1.0f)); };
  const int threads_n = resolve_threads(threads);

  // Pass 1: the centre ray of every pixel, in packets of 16 along a row.
  parallel_for(static_cast<std::size_t>(h), threads_n, kRowsPerChunk, [&](std::size_t b, std::size_t e) {
    V3 dir[kPacket];
    RayHit hits[kPacket];
    for (int y = static_cast<int>(b); y < static_cast<int>(e); ++y) {
      float* drow = out->depth.row(y);
      for (int x0 = 0; x0 < w; x0 += kPacket) {
        const int n = std::min(kPacket, w - x0);
        for (int k = 0; k < n; ++k) dir[k] = ray(float(x0 + k), float(y));
        caster_->intersect16(origin, dir, n, 0.0f, std::numeric_limits<float>::infinity(), hits);
        for (int k = 0; k < n; ++k) {
          const std::size_t i = static_cast<std::size_t>(y) * w + x0 + k;
          if (!hits[k].hit()) {
            drow[x0 + k] = 0;
            out->radiance.pixels[i] = V3::Zero();
            continue;
          }
          drow[x0 + k] = hits[k].t;
          patch_of[i] = geometry_.patches[geometry_.triangle_patch[hits[k].triangle]].group;
          out->radiance.pixels[i] = shade(hits[k], origin, dir[k], inv_focal);
        }
      }
    }
  });
  if (edge_samples_ <= 0) return;

  // Pass 2: more colour samples where a 4-neighbour sees another surface.
  const int samples = edge_samples_;
  parallel_for(static_cast<std::size_t>(h), threads_n, kRowsPerChunk, [&](std::size_t b, std::size_t e) {
    std::vector<int> edge_pixels;
    std::vector<V3> dirs, sums;
    for (int y = static_cast<int>(b); y < static_cast<int>(e); ++y) {
      edge_pixels.clear();
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        const std::uint32_t c = patch_of[i];
        const bool edge = (x > 0 && patch_of[i - 1] != c) || (x + 1 < w && patch_of[i + 1] != c) ||
                          (y > 0 && patch_of[i - w] != c) || (y + 1 < h && patch_of[i + w] != c);
        if (edge) edge_pixels.push_back(x);
      }
      if (edge_pixels.empty()) continue;
      dirs.clear();
      for (int x : edge_pixels)
        for (int s = 0; s < samples; ++s) dirs.push_back(ray(float(x) + kEdgeOffsets[s][0], float(y) + kEdgeOffsets[s][1]));
      sums.assign(edge_pixels.size(), V3::Zero());
      RayHit hits[kPacket];
      for (std::size_t r = 0; r < dirs.size(); r += kPacket) {
        const int n = static_cast<int>(std::min<std::size_t>(kPacket, dirs.size() - r));
        caster_->intersect16(origin, &dirs[r], n, 0.0f, std::numeric_limits<float>::infinity(), hits);
        for (int k = 0; k < n; ++k)
          if (hits[k].hit()) sums[(r + k) / samples] += shade(hits[k], origin, dirs[r + k], inv_focal);
      }
      for (std::size_t k = 0; k < edge_pixels.size(); ++k) {
        V3& px = out->radiance.pixels[static_cast<std::size_t>(y) * w + edge_pixels[k]];
        px = (px + sums[k]) / float(samples + 1);
      }
    }
  });
}

}  // namespace df::synth
