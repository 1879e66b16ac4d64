#pragma once
// Every tunable of the tracker (DESIGN.md section 3), with its default and the reason for it.
#include "core/options.h"

namespace df {

struct TrackerOptions {
  int levels = 3;                 ///< pyramid levels used, coarse to fine (level 0 = 256×192)
  int max_iterations_fine = 6;    ///< cap on accepted+rejected steps at level 0
  int max_iterations_coarse = 10; ///< cap at every coarser level (cheap, they do the large motions)
  double huber_delta = 0.1;       ///< [intensity in 0..1] Huber threshold; also the inlier threshold
  double min_update_norm = 1e-4;  ///< stop a level when |Δξ| (m and rad mixed) falls below this
  double min_relative_decrease = 1e-3;  ///< stop a level when the error falls by less than this fraction
  double initial_lambda = 0;      ///< Levenberg–Marquardt damping at the start of a level (0: Gauss–Newton)
  double lambda_first = 0.01;     ///< damping set by the first rejected step when it was 0 (relative to diag H)
  double lambda_up = 10;          ///< damping factor after a rejected step
  double lambda_down = 0.1;       ///< damping factor after an accepted step
  int max_rejections = 4;         ///< consecutive rejected steps that end a level
  double min_inlier_ratio = 0.4;  ///< below: lost (inliers / keyframe pixels with depth)
  double max_error = 0.01;        ///< above: lost (mean Huber loss per used pixel)
  int min_pixels = 50;            ///< fewer usable pixels at a level: the level is skipped / lost
  bool brightness = true;         ///< affine gain/bias compensation (on: fewer losses on fr1_xyz, docs/track.md)
  double min_gain = 0.5;          ///< gain is clamped to [min_gain, 1/min_gain]
  int threads = 1;                ///< worker threads over pixel rows (1: measured faster on this shared 2-core machine, docs/track.md)
  int relocalisation_level = 2;   ///< finest level relocalisation aligns at (64×48)

  void visit(OptionsVisitor& v) {
    v.field("levels", levels, "pyramid levels used, coarse to fine, >= 1", Range::between(1, 16));
    v.field("max_iterations_fine", max_iterations_fine, "iteration cap at level 0", Range::between(1, 10000));
    v.field("max_iterations_coarse", max_iterations_coarse, "iteration cap at each coarser level", Range::between(0, 10000));
    v.field("huber_delta", huber_delta, "Huber threshold on intensity residuals [0..1]; also the inlier test", Range::above(0));
    v.field("min_update_norm", min_update_norm, "a level stops when the update norm is below this", Range::at_least(0));
    v.field("min_relative_decrease", min_relative_decrease, "a level stops when the error falls by less than this fraction", Range::at_least(0));
    v.field("initial_lambda", initial_lambda, "LM damping at the start of each level (0: Gauss-Newton)", Range::at_least(0));
    v.field("lambda_first", lambda_first, "damping set by a rejected step when it was 0 (relative to diag H)", Range::above(0));
    v.field("lambda_up", lambda_up, "damping multiplier after a rejected step", Range::above(1));
    v.field("lambda_down", lambda_down, "damping multiplier after an accepted step", Range::above_up_to(0, 1));
    v.field("max_rejections", max_rejections, "consecutive rejected steps that end a level", Range::between(1, 1000));
    v.field("min_inlier_ratio", min_inlier_ratio, "below this inlier ratio tracking is lost", Range::probability());
    v.field("max_error", max_error, "above this mean Huber loss tracking is lost", Range::above(0));
    v.field("min_pixels", min_pixels, "fewest usable pixels for a level to be solved", Range::at_least(1));
    v.field("brightness", brightness, "affine brightness (gain, bias) compensation");
    v.field("min_gain", min_gain, "gain is clamped to [min_gain, 1/min_gain]", Range::above_up_to(0, 1));
    v.field("threads", threads, "worker threads over pixel rows", Range::threads());
    v.field("relocalisation_level", relocalisation_level, "finest pyramid level used by relocalisation", Range::between(0, 15));
  }
};

}  // namespace df
