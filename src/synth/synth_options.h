#pragma once
// Every tunable of the synthetic generator (src/synth), with its default and unit, grouped the way
// the pipeline runs: scene → lighting → rendering → camera effects → trajectory → output. The
// `synth` section of the dfslam configuration (`dfslam config --dump`).
//
// Defaults aim at sequences that behave like real handheld RGB-D footage for dense tracking:
// view-independent (Lambertian) shading, so that brightness constancy holds between views, a mild
// lens blur and sensor noise; exposure changes, vignetting and motion blur are off unless a
// sequence asks for them (the benchmark suite turns them on for single sequences).
#include <string>

#include "core/options.h"

namespace df::synth {

struct SceneOptions {
  /// Texels per side of periodic procedural textures (a power of two); with each material's texel
  /// size this sets the period after which a texture repeats (1024 × 3 mm ≈ 3 m).
  int texture_size = 1024;
  /// Texels per side of posters, paper and other one-off textures (a power of two).
  int poster_texture_size = 512;
  /// Folder of image textures (PNG, JPEG, GIMP .pat) used beside the procedural ones: "" none,
  /// "auto" the first of /usr/share/gimp/2.0/patterns and /usr/share/gimp/3.0/patterns that
  /// exists (Debian's gimp-data), or a path. Files are taken in sorted name order, and the scene
  /// description lists the ones used.
  std::string texture_folder = "";
  /// Folder of Sweet Home 3D furniture catalogues (*.sh3f; furniture_catalog.h): "" none (the
  /// procedural furniture only, identical on every machine), "auto" Debian's
  /// sweethome3d-furniture (/usr/share/sweethome3d/furniture) when installed, or a path.
  std::string furniture_folder = "";
  /// Chance that a piece of furniture (chair, table, sofa, shelf, bed, lamp, plant, clutter item)
  /// is a real model of that kind, when the catalogue has one that fits.
  double furniture_probability = 0.75;
  /// Models whose OBJ is larger are not used (their triangles make the lighting slow to bake).
  int furniture_max_obj_kb = 3000;
  /// Chance that a surface which could carry an image texture does, when any were found.
  double image_texture_probability = 0.3;
  /// Multiplies the number of small objects (clutter) each family places.
  double clutter = 1.0;
  /// Multiplies the contrast of every procedural texture (< 1: flatter, harder to track).
  double texture_contrast = 1.0;

  void visit(OptionsVisitor& v);
};

struct LightingOptions {
  /// Multiplies the radiance of every light (the exposure adapts, so this mainly trades the
  /// lights against the ambient term).
  double light_intensity = 1.0;
  /// Uniform ambient radiance that stands in for light bounced off walls, times ambient occlusion.
  double ambient = 0.35;
  /// Cast shadows from the lights.
  bool shadows = true;
  /// Samples per area light and lightmap texel: > 1 gives soft shadows, 1 hard ones.
  int light_samples = 8;
  /// Ambient-occlusion rays per lightmap texel (0: no occlusion, flat ambient).
  int ao_samples = 16;
  /// [m] Occluders further than this do not darken the ambient term.
  double ao_distance = 0.5;
  /// [m] Spacing of the baked lighting (shadows, occlusion): finer is sharper and slower to bake.
  double lightmap_texel = 0.04;

  void visit(OptionsVisitor& v);
};

struct RenderOptions {
  /// Threads that render (image rows for one frame; whole frames when writing sequences).
  /// 0: all hardware threads. The output is byte-identical for every value.
  int threads = 2;
  /// Extra colour samples per pixel where geometry edges cross it (anti-aliasing; textures are
  /// prefiltered by mip-mapping instead). 0: one sample per pixel.
  int edge_samples = 3;
  /// fx = fy = focal_factor × image width [pixels] (525 / 640, the Kinect's, by default); the
  /// principal point is the image centre.
  double focal_factor = 525.0 / 640.0;

  void visit(OptionsVisitor& v);
};

struct CameraEffectsOptions {
  /// Auto exposure: the median scene luminance maps to this linear value (0.18: middle grey).
  /// Fixed per sequence, from a few frames spread over it.
  double exposure_target = 0.18;
  /// [stops] Amplitude of smooth exposure changes over time (0: constant, as brightness
  /// constancy assumes). Real auto-exposure cameras drift by ±0.5 stop.
  double exposure_variation = 0.0;
  /// [s] Typical period of those exposure changes.
  double exposure_period = 3.0;
  /// [stops] Amplitude of sensor gain changes (they also scale the noise).
  double gain_variation = 0.0;
  /// Read noise: standard deviation in linear intensity (1 = white).
  double read_noise = 0.002;
  /// Shot noise: standard deviation at intensity 1; it grows as the square root of intensity.
  double shot_noise = 0.012;
  /// Relative brightness lost at the image corners (0: none; 0.3 is a typical webcam).
  double vignetting = 0.0;
  /// [pixels] Standard deviation of the lens point-spread function (Gaussian; 0: sharp).
  double lens_blur = 0.5;
  /// Renders per frame averaged along the motion during the shutter time (motion blur); 0 or 1: off.
  int motion_blur_samples = 0;
  /// Shutter time as a fraction of the frame interval (for motion blur).
  double shutter = 0.5;

  void visit(OptionsVisitor& v);
};

struct TrajectoryOptions {
  /// [frames/s] Frame rate; timestamps are index / fps.
  double fps = 30.0;
  /// Multiplies every family's nominal speed (translation and rotation).
  double speed = 1.0;
  /// [m] Closest any surface may come to the camera centre.
  double clearance = 0.3;
  /// [m] The same, for close-up families (tabletop), whose camera works near objects.
  double close_clearance = 0.12;
  /// [m] Handheld shake: RMS translation jitter added to the smooth path.
  double jitter_position = 0.003;
  /// [deg] Handheld shake: RMS rotation jitter.
  double jitter_rotation = 0.25;
  /// Visibility check per frame on a grid of rays through the image: at least this fraction must
  /// hit geometry nearer than max_view_depth.
  double min_hit_fraction = 0.95;
  /// [m] Depth beyond which a ray counts as seeing nothing (also the depth sensor's range).
  double max_view_depth = 10.0;
  /// [m] The median depth of a view must be at least this (no staring into a surface).
  double min_median_depth = 0.4;
  /// [m] ... and at most max_near_fraction of the rays may be nearer than near_depth.
  double near_depth = 0.25;
  double max_near_fraction = 0.1;
  /// Most attempts (each a new random path) before a family gives up with an error.
  int max_attempts = 60;

  void visit(OptionsVisitor& v);
};

struct SynthOptions {
  SceneOptions scene;
  LightingOptions lighting;
  RenderOptions render;
  CameraEffectsOptions effects;
  TrajectoryOptions trajectory;

  void visit(OptionsVisitor& v) {
    v.section("scene", scene, "procedural scenes and their textures");
    v.section("lighting", lighting, "baked Lambertian lighting: lights, ambient, shadows");
    v.section("render", render, "ray casting (Embree)");
    v.section("effects", effects, "camera effects applied to the rendered radiance");
    v.section("trajectory", trajectory, "camera trajectories and their checks");
  }

  /// Throws UsageError naming the first option out of range (`synth.SECTION.KEY`).
  void validate() const;
};

}  // namespace df::synth
