#include "synth/training_set.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "synth/synthetic_camera.h"

namespace df::synth {
namespace fs = std::filesystem;
namespace {
// How often each family appears: furnished rooms most, the special cases less.
const std::vector<double> kSceneWeights = {3, 3, 1.5, 2, 1, 1};   // all_scene_families() order
const std::vector<double> kMotionWeights = {1, 1, 1, 2, 1, 1.5, 1.5};  // all_motion_families() order
constexpr int kSeedMask = 0x7FFFFFFF;

int seed_of(std::uint64_t h) { return static_cast<int>(h & kSeedMask); }

std::string clip_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "clip_%05d", index);
  return buf;
}
}  // namespace

void TrainingOptions::visit(OptionsVisitor& v) {
  v.field("frames", frames, "frames in all clips together", Range::between(1, 100000000));
  v.field("clip_frames", clip_frames, "frames per clip", Range::between(1, 10000000));
  v.field("clips_per_scene", clips_per_scene, "clips that share one scene", Range::between(1, 1000000));
  v.field("size", size, "image size WIDTHxHEIGHT");
  v.field("seed", seed, "seed of the whole set", Range::at_least(0));
  v.field("texture_size", texture_size, "texels per side of periodic textures", Range::between(64, 4096));
  v.field("poster_texture_size", poster_texture_size, "texels per side of posters, paper, screens", Range::between(64, 4096));
  v.field("lightmap_texel", lightmap_texel, "[m] spacing of the baked lighting", Range::between(0.005, 0.5));
  v.field("light_samples", light_samples, "soft-shadow samples per light and lightmap texel", Range::between(1, 64));
  v.field("ao_samples", ao_samples, "ambient-occlusion rays per lightmap texel", Range::between(0, 256));
}

void TrainingOptions::validate() const {
  if (frames < 1) throw UsageError("training: --frames must be >= 1");
  if (clip_frames < 2) throw UsageError("training: --clip-frames must be >= 2");
  if (clips_per_scene < 1) throw UsageError("training: --clips-per-scene must be >= 1");
  if (seed < 0) throw UsageError("training: --seed must be >= 0");
  int w, h;
  parse_image_size(size, "--size", &w, &h);
}

TrainingClip training_clip(const TrainingOptions& t, const SynthOptions& base, int index) {
  const int group = index / t.clips_per_scene;
  const std::uint64_t set = hash64(static_cast<std::uint64_t>(t.seed), hash_string("training set"));
  Rng scene_rng(hash64(set, hash_string("scene"), static_cast<std::uint64_t>(group)));
  Rng clip_rng(hash64(set, hash_string("clip"), static_cast<std::uint64_t>(index)));
  TrainingClip c;
  c.name = clip_name(index);
  c.spec.scene = to_string(all_scene_families()[static_cast<std::size_t>(scene_rng.pick_weighted(kSceneWeights))]);
  c.spec.seed = seed_of(scene_rng.bits());
  c.spec.motion = to_string(all_motion_families()[static_cast<std::size_t>(clip_rng.pick_weighted(kMotionWeights))]);
  c.spec.trajectory_seed = seed_of(clip_rng.bits());
  const int clips = (t.frames + t.clip_frames - 1) / t.clip_frames;
  c.spec.frames = index + 1 < clips ? t.clip_frames : t.frames - t.clip_frames * (clips - 1);
  c.spec.size = t.size;

  SynthOptions& o = c.options;
  o = base;
  o.scene.texture_size = t.texture_size;
  o.scene.poster_texture_size = t.poster_texture_size;
  o.lighting.lightmap_texel = t.lightmap_texel;
  o.lighting.light_samples = t.light_samples;
  o.lighting.ao_samples = t.ao_samples;
  // Camera effects vary from clip to clip, as cameras and their settings do.
  CameraEffectsOptions& e = o.effects;
  e.exposure_target = clip_rng.uniform(0.12, 0.28);
  e.exposure_variation = clip_rng.chance(0.4) ? clip_rng.uniform(0.1, 0.6) : 0.0;
  e.gain_variation = clip_rng.chance(0.2) ? clip_rng.uniform(0.1, 0.4) : 0.0;
  const double noise = clip_rng.uniform(0.5, 2.5);
  e.read_noise = base.effects.read_noise * noise;
  e.shot_noise = base.effects.shot_noise * noise;
  e.lens_blur = clip_rng.uniform(0.3, 1.0);
  e.vignetting = clip_rng.chance(0.4) ? clip_rng.uniform(0.1, 0.4) : 0.0;
  e.motion_blur_samples = clip_rng.chance(0.1) ? 3 : 0;
  return c;
}

TrainingStats generate_training_set(const TrainingOptions& t, const SynthOptions& base, const std::string& folder,
                                    bool replace, const ClipProgressFn& on_clip, const ProgressFn& progress) {
  t.validate();
  base.validate();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder)) throw InputError(folder, "cannot create the training folder: " + ec.message());
  const int clips = (t.frames + t.clip_frames - 1) / t.clip_frames;
  TrainingStats stats;
  std::string index = "# dfslam synthetic training set (dfslam synth training)\n# clip scene scene_seed motion trajectory_seed frames size\n";
  int done_frames = 0;
  for (int first = 0; first < clips; first += t.clips_per_scene) {
    TrainingClip c0 = training_clip(t, base, first);
    if (on_clip) on_clip(first, clips, c0);
    const Scene scene = build_scene(scene_family_from_string(c0.spec.scene), static_cast<std::uint64_t>(c0.spec.seed), c0.options.scene);
    const SceneRenderer renderer(scene, c0.options);
    ++stats.scenes;
    for (int i = first; i < std::min(clips, first + t.clips_per_scene); ++i) {
      TrainingClip c = training_clip(t, base, i);
      const ProgressFn clip_progress = [&](int done, int) {
        if (progress) progress(done_frames + done, t.frames);
      };
      // A motion that finds no valid path in this scene gives way to the next family.
      const auto& motions = all_motion_families();
      std::size_t m = 0;
      while (motions[m] != motion_family_from_string(c.spec.motion)) ++m;
      for (std::size_t tries = 0;; ++tries) {
        try {
          const SequenceStats s = write_sequence(renderer, c.spec, c.options, (fs::path(folder) / c.name).string(), replace, clip_progress);
          stats.bytes += s.bytes;
          break;
        } catch (const std::runtime_error& e) {
          if (dynamic_cast<const InputError*>(&e) || tries + 1 >= motions.size()) throw;
          ++stats.failed;
          c.spec.motion = to_string(motions[(m + tries + 1) % motions.size()]);
        }
      }
      ++stats.clips;
      stats.frames += c.spec.frames;
      done_frames += c.spec.frames;
      char line[256];
      std::snprintf(line, sizeof line, "%s %s %d %s %d %d %s\n", c.name.c_str(), c.spec.scene.c_str(), c.spec.seed,
                    c.spec.motion.c_str(), c.spec.trajectory_seed, c.spec.frames, c.spec.size.c_str());
      index += line;
    }
  }
  write_file_atomic(fs::path(folder) / "clips.txt", index, Overwrite::kYes);
  return stats;
}

}  // namespace df::synth
