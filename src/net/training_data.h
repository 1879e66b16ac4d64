#pragma once
// Training data for the depth network (torch-free): RGB-D frames from any dataset the io module
// reads that has depth, rectified onto the network camera, and their photometric augmentation.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/options.h"
#include "io/io_options.h"
#include "net/net_config.h"

namespace df::net {

/// One rectified training frame at the network resolution.
struct TrainingFrame {
  ImageF gray;       ///< [0, 1]
  ImageF proximity;  ///< p = a / (a + d); 0 where the depth is missing (masked in the losses)
  int scene = 0;     ///< index of the dataset it came from (held-out splits are by scene)
};

struct AugmentOptions {
  double brightness = 0.1;  ///< ± additive offset
  double contrast = 0.2;    ///< ± relative gain around the mean
  double gamma = 0.2;       ///< γ in [1 − g, 1 + g]
  double noise = 0.01;      ///< σ of additive Gaussian noise
  double blur_probability = 0.2;  ///< chance of a 3×3 box blur
  double flip_probability = 0.5;  ///< chance of a horizontal flip (camera mirrored: cx → W − 1 − cx)
  void visit(OptionsVisitor& v) {
    v.field("brightness", brightness, "± additive brightness offset", Range::between(0, 1));
    v.field("contrast", contrast, "± relative contrast gain", Range::between(0, 1));
    v.field("gamma", gamma, "gamma drawn in [1 - g, 1 + g]", Range{0, 1, false, true});
    v.field("noise", noise, "sigma of additive Gaussian noise", Range::between(0, 1));
    v.field("blur_probability", blur_probability, "probability of a 3x3 box blur", Range::probability());
    v.field("flip_probability", flip_probability, "probability of a horizontal flip", Range::probability());
  }
};

/// Dataset folders under `path`: the path itself when io can open it, else its sub-folders that
/// io can open (a `dfslam synth training` output), sorted by name.
std::vector<std::string> expand_dataset_paths(const std::string& path);

/// Loads every frame with depth of every dataset, rectified onto `config`'s camera. When the
/// config's intrinsics are unset, they are set from the first dataset (fit_target_camera).
/// `max_frames_per_dataset` ≤ 0: all. Scenes are numbered from `first_scene`.
std::vector<TrainingFrame> load_training_frames(const std::vector<std::string>& datasets, NetConfig& config,
                                                const IoOptions& io, int max_frames_per_dataset = 0,
                                                int first_scene = 0);

/// The frames with depth of many datasets, indexed once and read from disk (and rectified) each
/// time one is asked for: for training sets too large to hold in memory (a 256×192 frame takes
/// 384 kB as floats; 50,000 of them would not fit). Holds no open file; load() may run on any
/// thread.
class FrameIndex {
 public:
  /// As load_training_frames: sets the config's intrinsics from the first dataset when unset.
  FrameIndex(const std::vector<std::string>& datasets, NetConfig& config, const IoOptions& io,
             int max_frames_per_dataset = 0, int first_scene = 0);
  std::size_t size() const { return entries_.size(); }
  int scene(std::size_t i) const { return entries_[i].dataset + first_scene_; }
  TrainingFrame load(std::size_t i) const;
  /// Only the entries whose index `keep` accepts (e.g. a held-out split by scene).
  template <class Pred>
  FrameIndex subset(Pred keep) const {
    FrameIndex out = *this;
    out.entries_.clear();
    for (std::size_t i = 0; i < entries_.size(); ++i)
      if (keep(i)) out.entries_.push_back(entries_[i]);
    return out;
  }

 private:
  struct Entry {
    int dataset = 0;
    std::size_t frame = 0;
  };
  std::vector<std::string> datasets_;
  std::vector<Entry> entries_;
  NetConfig config_;
  IoOptions io_;
  int first_scene_ = 0;
};

/// A randomly augmented copy (deterministic for the generator's state).
TrainingFrame augment(const TrainingFrame& frame, const AugmentOptions& options, std::mt19937_64& rng);

}  // namespace df::net
