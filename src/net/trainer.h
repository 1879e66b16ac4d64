#pragma once
// `dfslam train`: training of the depth-code network (torch-free interface).
#include <cstdint>
#include <string>
#include <vector>

#include "core/options.h"
#include "io/io_options.h"
#include "net/net_config.h"
#include "net/training_data.h"

namespace df::net {

struct TrainOptions {
  int iterations = 4000;        ///< optimiser steps in all (a resumed run continues to this count)
  int batch_size = 8;
  double learning_rate = 3e-3;  ///< Adam (1e-3 learnt nothing in 900 steps, docs/net.md)
  /// The learning rate drops to learning_rate × lr_decay_factor for the last share of the
  /// iterations from lr_decay_start (a fraction of `iterations`), to settle the final weights.
  double lr_decay_start = 0.8;
  double lr_decay_factor = 0.1;
  /// Decay d of an exponential moving average of the weights (Polyak averaging), kept beside the
  /// optimiser's weights: validation, the real-clip evaluation and weights.pt use the average,
  /// which spans about the last 1/(1 − d) steps; the checkpoint keeps both. 0: off (the
  /// optimiser's weights are saved). At a constant learning rate the real-clip prediction swung by
  /// ±0.05 absrel from one validation to the next (docs/net.md); the average damps those swings.
  double weight_average = 0.0;
  /// KL weight β (both codes), reached linearly over kl_warmup iterations from 0: the code first
  /// learns to reconstruct, then is pulled towards N(0, I) so that the zero-mean code prior of the
  /// factor graph matches it (see docs/net.md).
  double kl_weight = 1e-3;
  int kl_warmup = 1000;
  /// Scale of the reparameterisation noise of the encoder's code, reached over kl_warmup like β.
  /// Full noise from the start lets the decoder learn to ignore a code that is mostly noise (the
  /// reconstruction and the prediction losses stayed equal for 400 iterations, docs/net.md); a
  /// nearly deterministic start makes the code carry the depth first.
  double code_noise = 1.0;
  double prediction_weight = 1.0;  ///< weight of the L1 loss of the predicted code's depth
  /// Iterations over which the prediction weight rises linearly from 0. Both codes go through the
  /// same decoder; from the start, the image-only prediction (no better than a mean at first) pulls
  /// the decoder towards ignoring the code, and on the full training set the reconstruction never
  /// left the mean (docs/net.md). The code learns depth first, then the predictor learns the code.
  int prediction_warmup = 1000;
  int validate_every = 250;        ///< iterations between validations on the held-out scenes
  int checkpoint_every = 100;      ///< iterations between checkpoints
  int max_frames_per_dataset = 0;  ///< ≤ 0: all frames with depth
  /// Training sets with more frames than this are read from disk for every batch instead of
  /// being held in memory (384 kB per 256×192 frame).
  int in_memory_frames = 20000;
  /// Held-out frames used for validation when they are split off the training set (no --val).
  int max_validation_frames = 400;
  double validation_fraction = 0.05;  ///< share of scenes held out when no validation set is given
  int seed = 0;
  int threads = 2;                 ///< torch threads (CPU)
  bool quiet = false;              ///< no progress bar
  AugmentOptions augment;
  void visit(OptionsVisitor& v) {
    v.field("iterations", iterations, "optimiser steps in all", Range::between(1, 100000000));
    v.field("batch_size", batch_size, "frames per step", Range::between(1, 4096));
    v.field("learning_rate", learning_rate, "Adam learning rate", Range::above(0));
    v.field("lr_decay_start", lr_decay_start, "fraction of the iterations after which the learning rate drops", Range::between(0, 1));
    v.field("lr_decay_factor", lr_decay_factor, "factor of that drop", Range::above_up_to(0, 1));
    v.field("weight_average", weight_average, "decay of the moving average of the weights that is saved, 0: off", Range{0, 1, false, true});
    v.field("kl_weight", kl_weight, "final KL weight beta", Range::at_least(0));
    v.field("kl_warmup", kl_warmup, "iterations over which beta rises linearly from 0", Range::at_least(0));
    v.field("code_noise", code_noise, "final scale of the code sampling noise (rises with beta)", Range::at_least(0));
    v.field("prediction_weight", prediction_weight, "weight of the single-image prediction L1 loss", Range::at_least(0));
    v.field("prediction_warmup", prediction_warmup, "iterations over which the prediction weight rises from 0", Range::at_least(0));
    v.field("validate_every", validate_every, "iterations between validations", Range::at_least(1));
    v.field("checkpoint_every", checkpoint_every, "iterations between checkpoints", Range::at_least(1));
    v.field("max_frames_per_dataset", max_frames_per_dataset, "frames used per dataset, <= 0: all");
    v.field("in_memory_frames", in_memory_frames, "larger training sets are read from disk per batch", Range::at_least(0));
    v.field("max_validation_frames", max_validation_frames, "held-out frames validated on when split off the training set", Range::at_least(1));
    v.field("validation_fraction", validation_fraction, "share of scenes held out without a validation set", Range{0, 1, false, true});
    v.field("seed", seed, "seed of initialisation, data order and augmentation", Range::at_least(0));
    v.field("threads", threads, "torch threads", Range::threads());
    v.section("augment", augment, "photometric and flip augmentation");
  }
};

/// Losses of one evaluation [proximity units].
struct TrainStats {
  int iteration = 0;
  double loss = 0, recon_l1 = 0, pred_l1 = 0, kl = 0;
};

/// The iteration stored in out_dir/checkpoint.pt, or -1 when there is none. Throws InputError
/// naming the file when it exists but cannot be read.
int checkpoint_iteration(const std::string& out_dir);

/// Trains into `out_dir` (config.json, weights.pt, checkpoint.pt, training_log.txt); resumes from
/// out_dir/checkpoint.pt when it exists. Returns the last validation (or training) stats.
/// `eval_paths` (real datasets with depth, e.g. the TUM clip) are scored at every validation with
/// `dfslam net eval`'s metrics (training_log.txt lines "real it ..."), and the weights with the
/// best prediction there (metric + median-scaled absrel) are copied to out_dir/best/.
TrainStats train(const std::vector<std::string>& train_paths, const std::vector<std::string>& val_paths,
                 const std::string& out_dir, NetConfig config, const TrainOptions& options, const IoOptions& io,
                 const std::vector<std::string>& eval_paths = {});

/// The same on frames already loaded (tests).
TrainStats train_on_frames(std::vector<TrainingFrame> train_frames, std::vector<TrainingFrame> val_frames,
                           const std::string& out_dir, const NetConfig& config, const TrainOptions& options);

}  // namespace df::net
