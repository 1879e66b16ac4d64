#include "synth/lightmap.h"

#include <algorithm>
#include <cmath>

#include "synth/parallel.h"
#include "synth/rng.h"

namespace df::synth {
namespace {
using V3 = Eigen::Vector3f;

// [m] Texel points are lifted this far off their surface before rays leave them (the
// tessellation of curved surfaces lies within kChordTolerance inside the true surface).
constexpr float kLift = 0.003f;
// A texel is covered when this fraction of its probe rays hit something within kCoverDistance
// texel spacings: true under boxes and behind posters, false in corners (about one half).
constexpr float kCoveredFraction = 0.9f;
constexpr float kCoverDistance = 1.5f;
constexpr int kMinProbeRays = 8;
constexpr int kMaxLightmapSide = 4096;
// Plastic's R2 sequence constants (the generalised golden ratio): well-stratified 2-D samples.
constexpr double kR2a = 0.7548776662466927, kR2b = 0.5698402909980532;

/// Cosine-weighted direction of sample k of n in the hemisphere around normal n.
V3 hemisphere(const V3& n, double a, double b) {
  const double r = std::sqrt(a), phi = 2 * M_PI * b;
  const V3 t = (std::abs(n.x()) < 0.9f ? V3::UnitX() : V3::UnitY()).cross(n).normalized();
  const V3 s = n.cross(t);
  return (static_cast<float>(r * std::cos(phi)) * t + static_cast<float>(r * std::sin(phi)) * s +
          static_cast<float>(std::sqrt(std::max(0.0, 1 - a))) * n)
      .normalized();
}

struct TexelResult {
  V3 value = V3::Zero();
  bool covered = false;
};

class Baker {
 public:
  Baker(const Scene& scene, const RayCaster& caster, const LightingOptions& o) : scene_(scene), caster_(caster), o_(o) {}

  TexelResult texel(const Patch& p, int i, int j, std::uint64_t key) const {
    const Eigen::Vector2f uv =
        p.lightmap_width == 1 ? p.centre_uv
                              : Eigen::Vector2f(p.extent.x() * float(i) / float(p.lightmap_width - 1),
                                                p.extent.y() * float(j) / float(p.lightmap_height - 1));
    V3 n;
    const V3 x = surface_point(p, uv, &n) + kLift * n;
    const float spacing = static_cast<float>(o_.lightmap_texel);
    TexelResult out;

    // Ambient occlusion, and coverage from the same probe rays.
    const int probes = std::max(o_.ao_samples, kMinProbeRays);
    const double sa = unit_double(hash64(key, 1)), sb = unit_double(hash64(key, 2));
    const float reach = std::max(static_cast<float>(o_.ao_distance), kCoverDistance * spacing);
    int open = 0, near = 0;
    for (int k = 0; k < probes; k += 8) {
      const int m = std::min(8, probes - k);
      V3 org[8], dir[8];
      RayHit hits[8];
      for (int r = 0; r < m; ++r) {
        const double a = std::fmod(sa + (k + r + 0.5) * kR2a, 1.0), b = std::fmod(sb + (k + r + 0.5) * kR2b, 1.0);
        org[r] = x;
        dir[r] = hemisphere(n, a, b);
      }
      caster_.intersect8(org, dir, m, 0.0f, reach, hits);
      for (int r = 0; r < m; ++r) {
        if (!hits[r].hit() || hits[r].t > o_.ao_distance) ++open;
        if (hits[r].hit() && hits[r].t < kCoverDistance * spacing) ++near;
      }
    }
    out.covered = near >= kCoveredFraction * probes;
    const float ao = o_.ao_samples > 0 ? float(open) / float(probes) : 1.0f;
    out.value = scene_.ambient * static_cast<float>(o_.ambient) * ao;

    // Area lights.
    const int m = o_.light_samples;
    for (std::size_t l = 0; l < scene_.lights.size(); ++l) {
      const AreaLight& light = scene_.lights[l];
      const Eigen::Matrix3d R = light.pose.rotation();
      const V3 nl = R.col(2).cast<float>();
      const float area = static_cast<float>(light.size.x() * light.size.y());
      const double la = m > 1 ? unit_double(hash64(key, 10 + l)) : 0.5, lb = m > 1 ? unit_double(hash64(key, 100 + l)) : 0.5;
      V3 sum = V3::Zero();
      for (int k = 0; k < m; k += 8) {
        const int c = std::min(8, m - k);
        V3 org[8], dir[8], contrib[8];
        float t_far[8];
        bool blocked[8];
        int rays = 0;
        for (int r = 0; r < c; ++r) {
          const double a = m > 1 ? std::fmod(la + (k + r) * kR2a, 1.0) : 0.5;
          const double b = m > 1 ? std::fmod(lb + (k + r) * kR2b, 1.0) : 0.5;
          const Eigen::Vector3d s_local((a - 0.5) * light.size.x(), (b - 0.5) * light.size.y(), 0);
          const V3 s = (light.pose * s_local).cast<float>();
          const V3 w = s - x;
          const float r2 = std::max(w.squaredNorm(), 1e-4f);
          const float inv_r = 1.0f / std::sqrt(r2);
          const float cos_p = n.dot(w) * inv_r, cos_l = -nl.dot(w) * inv_r;
          if (cos_p <= 0 || cos_l <= 0) continue;
          // Near a light, bound the kernel by the light's own size (its solid angle ≤ 2π).
          const float g = cos_p * cos_l / std::max(r2, area / float(2 * M_PI));
          org[rays] = x, dir[rays] = w, t_far[rays] = 1.0f - 1e-4f;
          contrib[rays] = light.radiance * (g * area / (float(M_PI) * float(m)));
          ++rays;
        }
        if (rays == 0) continue;
        if (o_.shadows) caster_.occluded8(org, dir, rays, 0.0f, t_far, blocked);
        for (int r = 0; r < rays; ++r)
          if (!o_.shadows || !blocked[r]) sum += contrib[r];
      }
      out.value += sum * static_cast<float>(o_.light_intensity);
    }
    return out;
  }

 private:
  const Scene& scene_;
  const RayCaster& caster_;
  const LightingOptions& o_;
};

/// Covered texels take the mean of uncovered neighbours, growing inwards ring by ring.
void fill_covered(std::vector<V3>& texels, std::vector<char>& covered, const Patch& p) {
  const int w = p.lightmap_width, h = p.lightmap_height;
  V3* t = texels.data() + p.lightmap_offset;
  char* c = covered.data() + p.lightmap_offset;
  bool any_open = false;
  for (int k = 0; k < w * h; ++k) any_open |= !c[k];
  if (!any_open) return;  // wholly covered: nothing sees it, keep the values
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::pair<int, V3>> updates;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!c[y * w + x]) continue;
        V3 sum = V3::Zero();
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if ((dx || dy) && xx >= 0 && yy >= 0 && xx < w && yy < h && !c[yy * w + xx]) sum += t[yy * w + xx], ++n;
          }
        if (n > 0) updates.emplace_back(y * w + x, sum / float(n));
      }
    for (const auto& [k, v] : updates) t[k] = v, c[k] = 0, changed = true;
  }
}
}  // namespace

std::vector<Eigen::Vector3f> bake_lighting(const Scene& scene, SceneGeometry& g, const RayCaster& caster,
                                           const LightingOptions& options, int threads) {
  int total = 0;
  for (Patch& p : g.patches) {
    const auto side = [&](float extent) {
      const int n = static_cast<int>(std::ceil(extent / options.lightmap_texel)) + 1;
      return std::clamp(n, 2, kMaxLightmapSide);
    };
    const bool one = p.mesh_triangle && p.extent.maxCoeff() < options.lightmap_texel;
    p.lightmap_width = one ? 1 : side(p.extent.x());
    p.lightmap_height = one ? 1 : side(p.extent.y());
    p.lightmap_offset = total;
    total += p.lightmap_width * p.lightmap_height;
  }
  // Texel k → (patch, i, j), for a flat parallel loop.
  std::vector<std::uint32_t> owner(static_cast<std::size_t>(total));
  for (std::size_t pi = 0; pi < g.patches.size(); ++pi) {
    const Patch& p = g.patches[pi];
    std::fill_n(owner.begin() + p.lightmap_offset, p.lightmap_width * p.lightmap_height, static_cast<std::uint32_t>(pi));
  }
  std::vector<V3> texels(static_cast<std::size_t>(total));
  std::vector<char> covered(texels.size());
  const Baker baker(scene, caster, options);
  const std::uint64_t seed = hash64(scene.seed, hash_string("lightmap"));
  parallel_for(texels.size(), threads, 256, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      const Patch& p = g.patches[owner[k]];
      const int local = static_cast<int>(k) - p.lightmap_offset;
      const TexelResult r = baker.texel(p, local % p.lightmap_width, local / p.lightmap_width, hash64(seed, k));
      texels[k] = r.value;
      covered[k] = r.covered;
    }
  });
  for (const Patch& p : g.patches) fill_covered(texels, covered, p);
  return texels;
}

}  // namespace df::synth
