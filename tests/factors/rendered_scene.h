#pragma once
// Two (or more) views of a procedural synth scene with exact depth, for the ground-truth tests:
// grayscale in [0, 1] (one exposure for all views), P0 = the true proximity, J a smooth random
// model, so that the zero code decodes the true depth.
#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <vector>

#include "factor_test_util.h"
#include "factors/keyframe.h"
#include "core/proximity.h"
#include "synth/camera_path.h"
#include "synth/scene_family.h"
#include "synth/scene_renderer.h"

namespace df::test {

struct RenderedViews {
  PinholeCamera camera;
  std::vector<SE3d> T_wc;
  std::vector<ImageF> depth;  ///< [m], 0 = none
  std::vector<std::shared_ptr<Keyframe>> keyframes;
};

/// Views of a scene (office by default) looking at its focus target from positions `offsets` [m] (camera
/// frame of the first view) around a base pose.
inline RenderedViews render_views(int width, int height, int levels, int code_size, double avg_depth,
                                  const std::vector<Eigen::Vector3d>& offsets,
                                  synth::SceneFamily family = synth::SceneFamily::kOffice) {
  synth::SynthOptions o;
  o.scene.texture_size = 128;
  o.scene.poster_texture_size = 128;
  o.lighting.lightmap_texel = 0.15;
  o.lighting.ao_samples = 4;
  o.lighting.light_samples = 2;
  o.render.threads = 2;
  const synth::Scene scene = synth::build_scene(family, 3, o.scene);
  const synth::SceneRenderer renderer(scene, o);
  const synth::CameraTarget& target = scene.targets[scene.focus];
  const Eigen::Vector3d dir = (target.point - scene.camera_region.center()).normalized();
  const Eigen::Vector3d base = target.point - dir * target.distance;

  RenderedViews out;
  out.camera = {0.8 * width, 0.8 * width, (width - 1) / 2.0, (height - 1) / 2.0, width, height};
  const Eigen::Matrix3d R0 = synth::look_at(base, target.point);
  std::mt19937 rng(7);
  double exposure = 0;
  for (std::size_t v = 0; v < offsets.size(); ++v) {
    const Eigen::Vector3d pos = base + R0 * offsets[v];
    const SE3d T(Eigen::Quaterniond(synth::look_at(pos, target.point)), pos);
    const synth::RenderedView view = renderer.render(out.camera, T, 2);
    ImageF gray(width, height);
    for (int k = 0; k < width * height; ++k) gray.data()[k] = view.radiance.pixels[k].mean();
    if (v == 0) {
      double sum = 0;
      for (std::size_t k = 0; k < gray.size(); ++k) sum += gray.data()[k];
      exposure = 0.45 / (sum / gray.size());
    }
    for (std::size_t k = 0; k < gray.size(); ++k) gray.data()[k] = std::min(1.f, float(gray.data()[k] * exposure));

    // P0 = true proximity (pixels without a surface get an invalid proximity), J smooth random.
    std::vector<ProximityLevel> depth(levels);
    for (int l = 0; l < levels; ++l) {
      const PinholeCamera c = out.camera.at_level(l);
      ImageF dl(c.width, c.height);
      for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
          dl(x, y) = view.depth(std::min(width - 1, x << l), std::min(height - 1, y << l));
      ProximityLevel& pl = depth[l];
      pl.p0 = ImageF(c.width, c.height);
      for (std::size_t k = 0; k < dl.size(); ++k)
        pl.p0.data()[k] = dl.data()[k] > 0 ? float(depth_to_proximity(double(dl.data()[k]), avg_depth)) : -1.f;
      pl.J.resize(dl.size() * code_size);
      std::vector<SmoothField> cols;
      for (int k = 0; k < code_size; ++k) cols.emplace_back(rng, 3, 40, 200);
      for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
          for (int k = 0; k < code_size; ++k)
            pl.J[(std::size_t(y) * c.width + x) * code_size + k] = float(0.01 * cols[k](x << l, y << l));
    }
    out.T_wc.push_back(T);
    out.depth.push_back(view.depth);
    out.keyframes.push_back(
        std::make_shared<Keyframe>(make_keyframe(gray, out.camera, std::move(depth), avg_depth, code_size)));
  }
  return out;
}

}  // namespace df::test
