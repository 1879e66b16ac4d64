#pragma once
// Inference with the depth-code network (DESIGN.md section 4). Public, torch-free (pimpl): other
// modules include this without paying for libtorch.
//
// For an image, predict() gives per pyramid level l (0 = network resolution):
//   p0     proximity P(0) of the zero code, p = a / (a + d) with a = config().avg_depth
//   J      the exact Jacobian ∂P/∂c, row-major per pixel: J[(y·w + x)·C + i]
//   log_b  log of the Laplace scale b of the proximity (natural log, proximity units)
// and the code predicted from the image, c0. Because the decoder is affine in the code,
// P(c) = P0 + J·c exactly, for every code.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/options.h"
#include "net/net_config.h"

namespace df::net {

struct NetOptions {
  std::string model = "";  ///< model folder (config.json + weights.pt); empty = the shipped default
  int threads = 2;         ///< torch intra-op threads at inference (process-wide: set_torch_threads)
  void visit(OptionsVisitor& v) {
    v.field("model", model, "network model folder (config.json + weights.pt); empty: the shipped models/default");
    v.field("threads", threads, "torch threads used by the network at inference", Range::threads());
  }
};

/// The shipped model folder (models/default in the source tree).
std::string default_model_path();

/// Sets libtorch's intra-op thread pool, which is process-wide: the program calls it once at
/// start (apps/thread_budget.cpp), never a constructor. Without a call torch uses every core.
void set_torch_threads(int threads);

struct LevelPrediction {
  int width = 0, height = 0;
  ImageF p0;             ///< proximity of the zero code
  std::vector<float> J;  ///< width·height × code_size, row-major per pixel
  ImageF log_b;          ///< log Laplace scale of the proximity
};

struct Prediction {
  Eigen::VectorXf code;                ///< c0, the code predicted from the image (code_size)
  std::vector<LevelPrediction> levels;
  /// P0 + J·code at `level` (proximity).
  ImageF decode(const Eigen::VectorXf& code, int level) const;
};

/// Where predict() spent its time [ms].
struct PredictTiming {
  double features = 0;  ///< the feature U-Net
  double code = 0;      ///< the code predictor
  double p0 = 0;        ///< the decoder's constant part at 1/8
  double jacobian = 0;  ///< the code basis through the decoder's linear part at 1/8 (batch C)
  double upsample = 0;  ///< convex upsampling of J and P0 to 1/4, 1/2, 1
  double copy = 0;      ///< splitting into the per-level outputs
  double total() const { return features + code + p0 + jacobian + upsample + copy; }
};

class DepthNet {
 public:
  /// Loads config.json and weights.pt from `folder`; InputError naming the file on any problem
  /// (missing, truncated, weights of another architecture).
  static DepthNet load(const std::string& folder, const NetOptions& options = {});
  /// A freshly initialised network (tests, training from scratch), deterministic for a seed.
  static DepthNet create(const NetConfig& config, std::uint64_t seed, const NetOptions& options = {});
  ~DepthNet();
  DepthNet(DepthNet&&) noexcept;
  DepthNet& operator=(DepthNet&&) noexcept;

  const NetConfig& config() const;
  /// `gray` must be config().width × height, [0, 1], rectified onto config().camera().
  Prediction predict(const ImageF& gray, PredictTiming* timing = nullptr) const;
  /// Proximity at every level for `code`, through the decoder itself (not through J).
  std::vector<ImageF> decode(const ImageF& gray, const Eigen::VectorXf& code) const;
  /// Writes config.json and weights.pt into `folder` (created), atomically per file.
  void save(const std::string& folder) const;
  /// Depth [m] of a proximity image (0 where invalid).
  ImageF to_depth(const ImageF& proximity) const;

  struct Impl;
  Impl& impl() const { return *impl_; }  ///< for the trainer (src/net only; the type is internal)
  explicit DepthNet(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace df::net
