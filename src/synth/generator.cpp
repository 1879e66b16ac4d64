#include "synth/generator.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>

#include "core/error.h"
#include "io/config_file.h"
#include "synth/parallel.h"
#include "synth/sequence_writer.h"
#include "synth/synthetic_camera.h"

namespace df::synth {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr int kMaxFrames = 1000000;

void add(LinearImage& sum, const LinearImage& x) {
  for (std::size_t i = 0; i < sum.pixels.size(); ++i) sum.pixels[i] += x.pixels[i];
}
}  // namespace

void SequenceSpec::visit(OptionsVisitor& v) {
  v.field("scene", scene, "scene family: office, living_room, corridor, tabletop, textured_wall or low_texture");
  v.field("motion", motion, "motion family: xyz, rpy, 360, desk, loop, fast or tour");
  v.field("frames", frames, "number of frames", Range::between(1, 10000000));
  v.field("seed", seed, "scene seed, >= 0", Range::at_least(0));
  v.field("trajectory_seed", trajectory_seed, "trajectory seed, >= 0; -1: the scene seed", Range::at_least(-1));
  v.field("size", size, "image size WIDTHxHEIGHT");
}

void SequenceSpec::validate() const {
  scene_family_from_string(scene);
  motion_family_from_string(motion);
  if (frames < 1 || frames > kMaxFrames) throw UsageError("frames must be in 1.." + std::to_string(kMaxFrames));
  if (seed < 0) throw UsageError("seed must be >= 0");
  if (trajectory_seed < -1) throw UsageError("trajectory_seed must be >= 0, or -1 for the scene seed");
  int w, h;
  parse_image_size(size, "size", &w, &h);
}

SequenceRenderSetup setup_sequence(const SceneRenderer& renderer, const SequenceSpec& spec, const SynthOptions& o) {
  int w, h;
  parse_image_size(spec.size, "size", &w, &h);
  const PinholeCamera camera = synthetic_camera(w, h, o.render.focal_factor);
  GeneratedTrajectory traj = generate_trajectory(motion_family_from_string(spec.motion), renderer.scene(),
                                                 renderer.caster(), camera, spec.frames, spec.path_seed(), o.trajectory);
  // Auto exposure once per sequence, from its first, middle and last frames: constant over time,
  // as brightness constancy wants (exposure_variation adds changes on top when asked).
  std::vector<RenderedView> views;
  std::vector<const LinearImage*> ptrs;
  std::set<int> picks{0, spec.frames / 2, spec.frames - 1};
  const int threads = resolve_threads(o.render.threads);
  for (int i : picks) views.push_back(renderer.render(camera, traj.poses[static_cast<std::size_t>(i)].T_wc, threads));
  for (const RenderedView& v : views) ptrs.push_back(&v.radiance);
  const double base = auto_exposure(ptrs, o.effects.exposure_target);
  const std::uint64_t effects_seed = hash64(spec.path_seed(), hash_string("effects " + spec.motion));
  return {camera, std::move(traj), CameraEffects(o.effects, effects_seed, base)};
}

void render_frame(const SceneRenderer& renderer, const SequenceRenderSetup& s, const SynthOptions& o, int index,
                  int threads, ImageRgb8* colour, ImageF* depth) {
  const StampedPose& pose = s.trajectory.poses[static_cast<std::size_t>(index)];
  RenderedView view = renderer.render(s.camera, pose.T_wc, threads);
  const int k = o.effects.motion_blur_samples;
  if (k > 1) {
    // The shutter is open over [t − τ/2, t + τ/2]: average k renders spread over it (the pose at
    // t itself gives the depth, which a depth camera does not blur).
    const double tau = o.effects.shutter / o.trajectory.fps;
    LinearImage sum(view.radiance.width, view.radiance.height);
    RenderedView sub;
    for (int j = 0; j < k; ++j) {
      const double t = pose.timestamp + tau * ((j + 0.5) / k - 0.5);
      renderer.render(s.camera, s.trajectory.path.pose(t), threads, &sub);
      add(sum, sub.radiance);
    }
    for (Eigen::Vector3f& p : sum.pixels) p /= float(k);
    view.radiance = std::move(sum);
  }
  *colour = s.effects.apply(view.radiance, pose.timestamp, index, threads);
  *depth = std::move(view.depth);
}

std::string describe_sequence(const SequenceSpec& spec, const SynthOptions& options, const SceneRenderer& renderer,
                              int attempts) {
  const Scene& s = renderer.scene();
  int images = 0;
  std::set<std::string> files;
  for (const TextureSpec& t : s.textures)
    if (t.kind == TextureKind::kImage) ++images, files.insert(t.image_path);
  char summary[512];
  const Eigen::Vector3d size = s.room.sizes();
  std::snprintf(summary, sizeof summary,
                "# scene: %s, room %.2f x %.2f x %.2f m, %zu objects (%zu triangles), %zu lights, %zu textures "
                "(%d from image files), %zu lightmap texels\n# trajectory: %s, %d frames, accepted at attempt %d\n",
                s.family.c_str(), size.x(), size.y(), size.z(), s.object_count(), renderer.caster().triangle_count(),
                s.lights.size(), s.textures.size(), images, renderer.lightmap_texels(), spec.motion.c_str(), spec.frames,
                attempts);
  std::string text = std::string(kDescriptionMarker) + ", made by `dfslam synth`.\n" +
                     "# Make it again, byte for byte (same machine and build): dfslam synth --spec THIS_FILE --out DIR\n" +
                     summary;
  for (const std::string& f : files) text += "# image texture: " + f + "\n";
  // Real furniture models (Sweet Home 3D catalogues): each with its creator and licence, as the
  // CC-BY licences ask.
  std::set<std::string> models;
  for (const MeshObject& m : s.meshes) models.insert(m.source);
  for (const std::string& m : models) text += "# furniture model: " + m + "\n";
  SequenceDescription d{spec, options};
  return text + "\n" + dump_options_yaml(d);
}

SequenceStats write_sequence(const SceneRenderer& renderer, const SequenceSpec& spec, const SynthOptions& o,
                             const std::string& folder, bool replace, const ProgressFn& progress, double prepare_seconds) {
  spec.validate();
  o.validate();
  const auto start = Clock::now();
  const SequenceRenderSetup setup = setup_sequence(renderer, spec, o);
  prepare_output_folder(folder, replace);
  SequenceWriter writer(folder, "dfslam synth: " + spec.scene + " scene " + std::to_string(spec.seed) + ", " +
                                    spec.motion + " motion, " + spec.size);
  // Whole frames in parallel (each rendered on one thread): rendering, effects and PNG encoding
  // all scale, and every frame's bytes depend only on its index.
  const int threads = resolve_threads(o.render.threads);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  parallel_for(static_cast<std::size_t>(spec.frames), threads, 1, [&](std::size_t b, std::size_t e) {
    ImageRgb8 colour;
    ImageF depth;
    for (std::size_t i = b; i < e; ++i) {
      render_frame(renderer, setup, o, static_cast<int>(i), 1, &colour, &depth);
      writer.write_frame(setup.trajectory.poses[i].timestamp, colour, depth);
      const int n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(n, spec.frames);
      }
    }
  });
  CameraModel camera;
  camera.pinhole = setup.camera;
  writer.finish(setup.trajectory.poses, camera, describe_sequence(spec, o, renderer, setup.trajectory.attempts));
  SequenceStats stats;
  stats.frames = spec.frames;
  stats.attempts = setup.trajectory.attempts;
  stats.prepare_seconds = prepare_seconds;
  stats.write_seconds = since(start);
  stats.bytes = writer.bytes_written();
  return stats;
}

SequenceStats generate_sequence(const SequenceSpec& spec, const SynthOptions& o, const std::string& folder, bool replace,
                                const ProgressFn& progress) {
  spec.validate();
  o.validate();
  const auto start = Clock::now();
  const Scene scene = build_scene(scene_family_from_string(spec.scene), static_cast<std::uint64_t>(spec.seed), o.scene);
  const SceneRenderer renderer(scene, o);
  return write_sequence(renderer, spec, o, folder, replace, progress, since(start));
}

}  // namespace df::synth
