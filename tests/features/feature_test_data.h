#pragma once
// Image pairs for the feature tests and the benchmark: two views of a rendered office scene with
// known poses (src/synth, a few hundred milliseconds to prepare and render), and frames of the real
// TUM fr1/xyz clip rectified onto the 256×192 network camera when ../shared/data is present.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "core/image.h"
#include "core/image_ops.h"
#include "core/pinhole_camera.h"
#include "core/rectifier.h"
#include "core/se3.h"
#include "io/open_sequence.h"
#include "synth/camera_effects.h"
#include "synth/camera_path.h"
#include "synth/scene_family.h"
#include "synth/scene_renderer.h"
#include "synth/synthetic_camera.h"

namespace df::test {

struct ViewPair {
  ImageF image_i, image_j;  ///< grayscale [0, 1], 256×192
  PinholeCamera camera;
  SE3d T_wi, T_wj;  ///< camera to world
  SE3d T_ji() const { return T_wj.inverse() * T_wi; }
};

/// Office scene, seed 5, looking at its focus target; j is i moved by `motion` (ξ = (υ, ω), in i).
inline ViewPair rendered_pair(const Eigen::Matrix<double, 6, 1>& motion) {
  synth::SynthOptions o;
  o.scene.texture_size = 256;  // detail enough for corners at 256×192, quick to prepare
  o.scene.poster_texture_size = 256;
  o.lighting.lightmap_texel = 0.15;
  o.lighting.ao_samples = 4;
  o.lighting.light_samples = 2;
  o.render.threads = 2;
  const synth::Scene scene = synth::build_scene(synth::SceneFamily::kOffice, 5, o.scene);
  const synth::SceneRenderer renderer(scene, o);
  ViewPair p;
  p.camera = synth::synthetic_camera(256, 192, o.render.focal_factor);
  const synth::CameraTarget& t = scene.targets[static_cast<std::size_t>(scene.focus)];
  const Eigen::Vector3d c =
      t.point + Eigen::Vector3d(0, 0, 0.6) + 0.9 * (scene.camera_region.center() - t.point).normalized();
  p.T_wi = SE3d(SO3d::from_matrix(synth::look_at(c, t.point)), c);
  p.T_wj = p.T_wi * SE3d::exp(motion);
  const synth::RenderedView vi = renderer.render(p.camera, p.T_wi, 2), vj = renderer.render(p.camera, p.T_wj, 2);
  const double exposure = synth::auto_exposure({&vi.radiance, &vj.radiance}, o.effects.exposure_target);
  const synth::CameraEffects effects(o.effects, 1, exposure);  // default blur and sensor noise
  p.image_i = to_gray_float(effects.apply(vi.radiance, 0.0, 0));
  p.image_j = to_gray_float(effects.apply(vj.radiance, 0.1, 1));
  return p;
}

/// The default test motion: 12 cm sideways and down, 5 cm forward, ~4° of rotation.
inline Eigen::Matrix<double, 6, 1> default_motion() {
  return (Eigen::Matrix<double, 6, 1>() << 0.12, -0.04, 0.05, 0.03, -0.05, 0.02).finished();
}

/// The default pair, rendered once per process.
inline const ViewPair& rendered_pair() {
  static const ViewPair p = rendered_pair(default_motion());
  return p;
}

inline const std::string& real_clip_path() {
  static const std::string path = std::string(DFSLAM_SHARED_DATA) + "/tum_fr1_xyz_head";
  return path;
}
inline bool have_real_clip() { return std::filesystem::exists(real_clip_path() + "/rgb.txt"); }

/// Frames a and b of the real clip on the 256×192 network camera, with ground-truth poses.
inline ViewPair real_pair(int a, int b) {
  const auto seq = open_sequence(real_clip_path(), IoOptions{});
  const CameraModel& colour = seq->calibration().colour;
  const Rectifier rect(colour, fit_target_camera(colour, 256, 192));
  const Frame fa = seq->load(static_cast<std::size_t>(a)), fb = seq->load(static_cast<std::size_t>(b));
  ViewPair p;
  p.camera = rect.target();
  p.image_i = rect.rectify(to_gray_float(fa.colour));
  p.image_j = rect.rectify(to_gray_float(fb.colour));
  if (fa.T_wc) p.T_wi = *fa.T_wc;
  if (fb.T_wc) p.T_wj = *fb.T_wc;
  return p;
}

inline double rotation_angle_deg(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp((R.trace() - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
}
inline double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

/// [pixels] Distance of x_j from the epipolar line of x_i under the relative pose (R, t) = T_ji.
inline double epipolar_distance(const PinholeCamera& cam, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                const Eigen::Vector2f& x_i, const Eigen::Vector2f& x_j) {
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  const Eigen::Matrix3d Kinv = cam.K().inverse();
  const Eigen::Matrix3d F = Kinv.transpose() * tx * R * Kinv;
  const Eigen::Vector3d l = F * Eigen::Vector3d(x_i.x(), x_i.y(), 1);
  return std::abs(l.dot(Eigen::Vector3d(x_j.x(), x_j.y(), 1))) / l.head<2>().norm();
}

}  // namespace df::test
