#include "net/training_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/image_ops.h"
#include "core/rectifier.h"
#include "io/open_sequence.h"
#include "net/code_fit.h"

namespace df::net {
namespace fs = std::filesystem;

std::vector<std::string> expand_dataset_paths(const std::string& path) {
  try {
    detect_dataset_kind(path);
    return {path};
  } catch (const InputError&) {
  }
  std::vector<std::string> out;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::directory_iterator(path)) {
      if (!e.is_directory()) continue;
      try {
        detect_dataset_kind(e.path().string());
        out.push_back(e.path().string());
      } catch (const InputError&) {
      }
    }
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw InputError(path, "no dataset with depth found here (nor in its sub-folders)");
  return out;
}

std::vector<TrainingFrame> load_training_frames(const std::vector<std::string>& datasets, NetConfig& config,
                                                const IoOptions& io, int max_frames_per_dataset,
                                                int first_scene) {
  std::vector<TrainingFrame> frames;
  int scene = first_scene;
  for (const std::string& path : datasets) {
    auto seq = open_sequence(path, io);
    const Calibration& calib = seq->calibration();
    if (config.fx <= 0) {
      const PinholeCamera t = fit_target_camera(calib.colour, config.width, config.height);
      config.fx = t.fx; config.fy = t.fy; config.cx = t.cx; config.cy = t.cy;
    }
    const Rectifier rect(calib.colour, config.camera(0));
    const Rectifier rect_depth(calib.depth_camera(), config.camera(0));
    int taken = 0;
    for (std::size_t i = 0; i < seq->size(); ++i) {
      if (!seq->info(i).has_depth()) continue;
      if (max_frames_per_dataset > 0 && taken >= max_frames_per_dataset) break;
      Frame f = seq->load(i);
      TrainingFrame t;
      t.gray = rect.rectify(to_gray_float(f.colour));
      t.proximity = depth_to_proximity(config, rect_depth.rectify_depth(*f.depth));
      t.scene = scene;
      frames.push_back(std::move(t));
      ++taken;
    }
    ++scene;
  }
  return frames;
}

FrameIndex::FrameIndex(const std::vector<std::string>& datasets, NetConfig& config, const IoOptions& io,
                       int max_frames_per_dataset, int first_scene)
    : datasets_(datasets), io_(io), first_scene_(first_scene) {
  for (std::size_t d = 0; d < datasets.size(); ++d) {
    auto seq = open_sequence(datasets[d], io);
    if (config.fx <= 0) {
      const PinholeCamera t = fit_target_camera(seq->calibration().colour, config.width, config.height);
      config.fx = t.fx; config.fy = t.fy; config.cx = t.cx; config.cy = t.cy;
    }
    int taken = 0;
    for (std::size_t i = 0; i < seq->size(); ++i) {
      if (!seq->info(i).has_depth()) continue;
      if (max_frames_per_dataset > 0 && taken >= max_frames_per_dataset) break;
      entries_.push_back({static_cast<int>(d), i});
      ++taken;
    }
  }
  config_ = config;
}

TrainingFrame FrameIndex::load(std::size_t i) const {
  const Entry& e = entries_.at(i);
  auto seq = open_sequence(datasets_[static_cast<std::size_t>(e.dataset)], io_);
  const Calibration& calib = seq->calibration();
  const Rectifier rect(calib.colour, config_.camera(0));
  const Rectifier rect_depth(calib.depth_camera(), config_.camera(0));
  Frame f = seq->load(e.frame);
  TrainingFrame t;
  t.gray = rect.rectify(to_gray_float(f.colour));
  t.proximity = depth_to_proximity(config_, rect_depth.rectify_depth(*f.depth));
  t.scene = e.dataset + first_scene_;
  return t;
}

TrainingFrame augment(const TrainingFrame& in, const AugmentOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  std::normal_distribution<float> noise(0.f, static_cast<float>(o.noise));
  TrainingFrame out = in;
  const int w = in.gray.width(), h = in.gray.height();
  const bool flip = u01(rng) < o.flip_probability;
  if (flip) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        out.gray(x, y) = in.gray(w - 1 - x, y);
        out.proximity(x, y) = in.proximity(w - 1 - x, y);
      }
  }
  if (u01(rng) < o.blur_probability) {
    const ImageF src = out.gray;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float s = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            s += src(std::clamp(x + dx, 0, w - 1), std::clamp(y + dy, 0, h - 1));
        out.gray(x, y) = s / 9.f;
      }
  }
  const double gain = 1 + o.contrast * u(rng), offset = o.brightness * u(rng), gamma = 1 + o.gamma * u(rng);
  double mean = 0;
  for (std::size_t k = 0; k < out.gray.size(); ++k) mean += out.gray.data()[k];
  mean /= std::max<std::size_t>(1, out.gray.size());
  for (std::size_t k = 0; k < out.gray.size(); ++k) {
    float& v = out.gray.data()[k];
    double g = std::pow(std::clamp(static_cast<double>(v), 0.0, 1.0), gamma);
    g = (g - mean) * gain + mean + offset + noise(rng);
    v = static_cast<float>(std::clamp(g, 0.0, 1.0));
  }
  return out;
}

}  // namespace df::net
