#pragma once
// Data for the place tests: random binary descriptors grouped around known patterns, and rendered
// views of generated scenes (src/synth) at 256×192, one per camera target of a scene, so that the
// tests can ask whether a query finds its own place among distractors.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "core/image.h"
#include "core/image_ops.h"
#include "core/se3.h"
#include "features/descriptors.h"
#include "synth/camera_effects.h"
#include "synth/camera_path.h"
#include "synth/scene_family.h"
#include "synth/scene_renderer.h"
#include "synth/synthetic_camera.h"

namespace df::test {

/// A random 64-byte descriptor.
inline std::vector<std::uint8_t> random_descriptor(std::mt19937& rng) {
  std::vector<std::uint8_t> d(64);
  for (auto& b : d) b = static_cast<std::uint8_t>(rng() & 0xff);
  return d;
}

/// `d` with `flips` distinct random bits flipped.
inline std::vector<std::uint8_t> flipped(std::vector<std::uint8_t> d, int flips, std::mt19937& rng) {
  std::vector<int> bits(512);
  for (int k = 0; k < 512; ++k) bits[static_cast<std::size_t>(k)] = k;
  std::shuffle(bits.begin(), bits.end(), rng);
  for (int k = 0; k < flips; ++k) d[static_cast<std::size_t>(bits[k] / 8)] ^= static_cast<std::uint8_t>(1u << (bits[k] % 8));
  return d;
}

/// One view per camera target of a generated scene (looking at the target from 0.9 m towards
/// the room centre, 0.6 m above it), and the same views moved by `motion` (ξ = (υ, ω)).
struct SceneViews {
  std::vector<ImageF> views, moved;
};

inline SceneViews render_scene_views(synth::SceneFamily family, int seed, int max_views,
                                     const Eigen::Matrix<double, 6, 1>& motion) {
  synth::SynthOptions o;
  o.scene.texture_size = 256;
  o.scene.poster_texture_size = 256;
  o.lighting.lightmap_texel = 0.15;
  o.lighting.ao_samples = 4;
  o.lighting.light_samples = 2;
  o.render.threads = 2;
  const synth::Scene scene = synth::build_scene(family, seed, o.scene);
  const synth::SceneRenderer renderer(scene, o);
  const PinholeCamera camera = synth::synthetic_camera(256, 192, o.render.focal_factor);
  SceneViews out;
  for (std::size_t t = 0; t < scene.targets.size() && static_cast<int>(t) < max_views; ++t) {
    const Eigen::Vector3d target = scene.targets[t].point;
    const Eigen::Vector3d c =
        target + Eigen::Vector3d(0, 0, 0.6) + 0.9 * (scene.camera_region.center() - target).normalized();
    const SE3d T = SE3d(SO3d::from_matrix(synth::look_at(c, target)), c);
    const synth::RenderedView a = renderer.render(camera, T, 2), b = renderer.render(camera, T * SE3d::exp(motion), 2);
    const double exposure = synth::auto_exposure({&a.radiance, &b.radiance}, o.effects.exposure_target);
    const synth::CameraEffects effects(o.effects, static_cast<std::uint64_t>(seed * 100 + static_cast<int>(t)), exposure);
    out.views.push_back(to_gray_float(effects.apply(a.radiance, 0.0, 0)));
    out.moved.push_back(to_gray_float(effects.apply(b.radiance, 0.1, 1)));
  }
  return out;
}

}  // namespace df::test
