#include "synth/synth_options.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace df::synth {
namespace {
void require(bool ok, const char* key, const std::string& what) {
  if (!ok) throw UsageError(std::string("synth.") + key + " " + what);
}
bool finite_in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
bool power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }
}  // namespace

void SceneOptions::visit(OptionsVisitor& v) {
  v.field("texture_size", texture_size, "texels per side of periodic procedural textures, a power of two in 64..4096", Range::between(64, 4096));
  v.field("poster_texture_size", poster_texture_size, "texels per side of posters and other one-off textures, a power of two in 64..4096", Range::between(64, 4096));
  v.field("texture_folder", texture_folder,
          "image textures beside the procedural ones: \"\" none, \"auto\" (GIMP patterns if installed) or a folder");
  v.field("furniture_folder", furniture_folder,
          "Sweet Home 3D furniture catalogues (.sh3f): \"\" none (procedural furniture), \"auto\" (Debian's "
          "sweethome3d-furniture if installed) or a folder");
  v.field("furniture_probability", furniture_probability,
          "chance that a piece of furniture is a real model when one fits, in [0, 1]", Range::probability());
  v.field("furniture_max_obj_kb", furniture_max_obj_kb, "[kB] larger furniture models are not used, >= 1",
          Range::between(1, 1000000));
  v.field("image_texture_probability", image_texture_probability,
          "chance that a surface uses an image texture when the folder has any, in [0, 1]", Range::probability());
  v.field("clutter", clutter, "multiplies the number of small objects, in [0, 4]", Range::between(0, 4));
  v.field("texture_contrast", texture_contrast, "multiplies the contrast of procedural textures, in [0, 2]", Range::between(0, 2));
}

void LightingOptions::visit(OptionsVisitor& v) {
  v.field("light_intensity", light_intensity, "multiplies every light's radiance, > 0", Range::above(0));
  v.field("ambient", ambient, "uniform ambient radiance (stands in for bounced light), >= 0", Range::at_least(0));
  v.field("shadows", shadows, "lights cast shadows");
  v.field("light_samples", light_samples, "samples per area light and lightmap texel (1: hard shadows), 1..64", Range::between(1, 64));
  v.field("ao_samples", ao_samples, "ambient-occlusion rays per lightmap texel (0: none), 0..256", Range::between(0, 256));
  v.field("ao_distance", ao_distance, "[m] occluders further than this do not darken the ambient term, > 0", Range::above(0));
  v.field("lightmap_texel", lightmap_texel, "[m] spacing of the baked lighting, in [0.005, 0.5]", Range::between(0.005, 0.5));
}

void RenderOptions::visit(OptionsVisitor& v) {
  v.field("threads", threads, "rendering threads (0: all hardware threads); output is identical for any value", Range::between(0, kMaxThreads));
  v.field("edge_samples", edge_samples, "extra colour samples in pixels crossed by geometry edges (0: none), 0..16", Range::between(0, 16));
  v.field("focal_factor", focal_factor, "fx = fy = focal_factor x image width (Kinect: 525/640)", Range::above(0));
}

void CameraEffectsOptions::visit(OptionsVisitor& v) {
  v.field("exposure_target", exposure_target, "linear value the median scene luminance is exposed to, in (0, 1)", Range::open(0, 1));
  v.field("exposure_variation", exposure_variation, "[stops] amplitude of exposure changes over time (0: constant)", Range::at_least(0));
  v.field("exposure_period", exposure_period, "[s] typical period of exposure and gain changes, > 0", Range::above(0));
  v.field("gain_variation", gain_variation, "[stops] amplitude of sensor gain changes (they scale the noise too)", Range::at_least(0));
  v.field("read_noise", read_noise, "read noise standard deviation, linear intensity (white = 1), >= 0", Range::at_least(0));
  v.field("shot_noise", shot_noise, "shot noise standard deviation at intensity 1 (grows as sqrt), >= 0", Range::at_least(0));
  v.field("vignetting", vignetting, "brightness lost at the image corners, in [0, 0.9]", Range::between(0, 0.9));
  v.field("lens_blur", lens_blur, "[px] standard deviation of the lens blur (0: sharp), in [0, 3]", Range::between(0, 3));
  v.field("motion_blur_samples", motion_blur_samples, "renders averaged over the shutter time (0 or 1: no motion blur), 0..32", Range::between(0, 32));
  v.field("shutter", shutter, "shutter time as a fraction of the frame interval, in (0, 1]", Range::above_up_to(0, 1));
}

void TrajectoryOptions::visit(OptionsVisitor& v) {
  v.field("fps", fps, "[frames/s] frame rate, > 0", Range::above(0));
  v.field("speed", speed, "multiplies every motion family's nominal speed, in (0, 10]", Range::above_up_to(0, 10));
  v.field("clearance", clearance, "[m] closest a surface may come to the camera, > 0", Range::above(0));
  v.field("close_clearance", close_clearance, "[m] the same for close-up scenes (tabletop), > 0", Range::above(0));
  v.field("jitter_position", jitter_position, "[m] RMS handheld translation jitter, >= 0", Range::at_least(0));
  v.field("jitter_rotation", jitter_rotation, "[deg] RMS handheld rotation jitter, >= 0", Range::at_least(0));
  v.field("min_hit_fraction", min_hit_fraction, "fraction of view rays that must hit geometry within max_view_depth, in [0, 1]", Range::probability());
  v.field("max_view_depth", max_view_depth, "[m] rays beyond this see nothing, > 0", Range::above(0));
  v.field("min_median_depth", min_median_depth, "[m] smallest median depth of a view, >= 0", Range::at_least(0));
  v.field("near_depth", near_depth, "[m] depth below which a view ray counts as near, >= 0", Range::at_least(0));
  v.field("max_near_fraction", max_near_fraction, "largest fraction of near view rays, in [0, 1]", Range::probability());
  v.field("max_attempts", max_attempts, "random paths tried before giving up, >= 1", Range::between(1, 1000000));
}

void SynthOptions::validate() const {
  const SceneOptions& s = scene;
  require(power_of_two(s.texture_size) && s.texture_size >= 64 && s.texture_size <= 4096, "scene.texture_size",
          "must be a power of two in 64..4096");
  require(power_of_two(s.poster_texture_size) && s.poster_texture_size >= 64 && s.poster_texture_size <= 4096,
          "scene.poster_texture_size", "must be a power of two in 64..4096");
  require(finite_in(s.image_texture_probability, 0, 1), "scene.image_texture_probability", "must be in [0, 1]");
  require(finite_in(s.clutter, 0, 4), "scene.clutter", "must be in [0, 4]");
  require(finite_in(s.texture_contrast, 0, 2), "scene.texture_contrast", "must be in [0, 2]");

  const LightingOptions& l = lighting;
  require(std::isfinite(l.light_intensity) && l.light_intensity > 0, "lighting.light_intensity", "must be > 0");
  require(finite_in(l.ambient, 0, 100), "lighting.ambient", "must be >= 0");
  require(l.light_samples >= 1 && l.light_samples <= 64, "lighting.light_samples", "must be in 1..64");
  require(l.ao_samples >= 0 && l.ao_samples <= 256, "lighting.ao_samples", "must be in 0..256");
  require(std::isfinite(l.ao_distance) && l.ao_distance > 0, "lighting.ao_distance", "must be > 0");
  require(finite_in(l.lightmap_texel, 0.005, 0.5), "lighting.lightmap_texel", "must be in [0.005, 0.5]");

  const RenderOptions& r = render;
  require(r.threads >= 0 && r.threads <= 256, "render.threads", "must be in 0..256");
  require(r.edge_samples >= 0 && r.edge_samples <= 16, "render.edge_samples", "must be in 0..16");
  require(finite_in(r.focal_factor, 0.05, 20), "render.focal_factor", "must be in [0.05, 20]");

  const CameraEffectsOptions& e = effects;
  require(std::isfinite(e.exposure_target) && e.exposure_target > 0 && e.exposure_target < 1,
          "effects.exposure_target", "must be in (0, 1)");
  require(finite_in(e.exposure_variation, 0, 4), "effects.exposure_variation", "must be in [0, 4]");
  require(std::isfinite(e.exposure_period) && e.exposure_period > 0, "effects.exposure_period", "must be > 0");
  require(finite_in(e.gain_variation, 0, 4), "effects.gain_variation", "must be in [0, 4]");
  require(finite_in(e.read_noise, 0, 1), "effects.read_noise", "must be in [0, 1]");
  require(finite_in(e.shot_noise, 0, 1), "effects.shot_noise", "must be in [0, 1]");
  require(finite_in(e.vignetting, 0, 0.9), "effects.vignetting", "must be in [0, 0.9]");
  require(finite_in(e.lens_blur, 0, 3), "effects.lens_blur", "must be in [0, 3]");
  require(e.motion_blur_samples >= 0 && e.motion_blur_samples <= 32, "effects.motion_blur_samples", "must be in 0..32");
  require(std::isfinite(e.shutter) && e.shutter > 0 && e.shutter <= 1, "effects.shutter", "must be in (0, 1]");

  const TrajectoryOptions& t = trajectory;
  require(std::isfinite(t.fps) && t.fps > 0 && t.fps <= 1000, "trajectory.fps", "must be in (0, 1000]");
  require(std::isfinite(t.speed) && t.speed > 0 && t.speed <= 10, "trajectory.speed", "must be in (0, 10]");
  require(finite_in(t.clearance, 1e-3, 5), "trajectory.clearance", "must be in [0.001, 5]");
  require(finite_in(t.close_clearance, 1e-3, 5), "trajectory.close_clearance", "must be in [0.001, 5]");
  require(finite_in(t.jitter_position, 0, 0.5), "trajectory.jitter_position", "must be in [0, 0.5]");
  require(finite_in(t.jitter_rotation, 0, 20), "trajectory.jitter_rotation", "must be in [0, 20]");
  require(finite_in(t.min_hit_fraction, 0, 1), "trajectory.min_hit_fraction", "must be in [0, 1]");
  require(std::isfinite(t.max_view_depth) && t.max_view_depth > 0, "trajectory.max_view_depth", "must be > 0");
  require(finite_in(t.min_median_depth, 0, 100), "trajectory.min_median_depth", "must be >= 0");
  require(finite_in(t.near_depth, 0, 100), "trajectory.near_depth", "must be >= 0");
  require(finite_in(t.max_near_fraction, 0, 1), "trajectory.max_near_fraction", "must be in [0, 1]");
  require(t.max_attempts >= 1 && t.max_attempts <= 10000, "trajectory.max_attempts", "must be in 1..10000");
}

}  // namespace df::synth
