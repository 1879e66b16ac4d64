#pragma once
// Every tunable of the factors (DESIGN.md section 3), with its default and the reason for it.
// The factors' error is Σ w·ρ(r)/σ² over their residuals r (ρ the robust kernel, ρ(r) ≈ r²/2 near
// zero, w a fixed per-residual weight), so σ sets the factor's weight against the others and the
// kernel threshold stays in the residual's own units.
#include "core/options.h"

namespace df {

struct PhotometricOptions {
  double huber_delta = 0.1;   ///< [intensity in 0..1] Huber threshold (the tracker's, src/track)
  double sigma = 1.0;         ///< [intensity] residual scale; 1: error in intensity² like the tracker
  int uncertainty_power = 0;  ///< weight (b̄/b)^n by the network's proximity scale b: 0 off, 1 Laplace, 2 Gaussian
  double max_uncertainty_weight = 10;  ///< cap of (b̄/b)^n, so that a few overconfident pixels cannot dominate
  bool exact_image_gradient =
      false;        ///< ∇I_j of the bilinear interpolant (exact) instead of sampled central differences
  int threads = 2;  ///< worker threads over pixels (the machine has 2 cores)
  /// Levels with fewer pixels per thread use fewer threads: fork-join latency costs more than
  /// splitting saves below level 0 (docs/factors.md).
  int min_pixels_per_thread = 16384;
  int block_size = 96;  ///< pixels per Jacobian block for the blockᵀ·block rank update
  /// Share of keyframe i's pixels that carry residuals: those with the largest image gradient
  /// (1: every pixel, the paper's dense factor). Pixels without gradient add almost nothing to H
  /// and g but cost as much as the others. 0.35: twice as fast a system, TUM clip ATE 16.1 →
  /// 14.0 mm, generated loops 0–46 % worse (docs/slam.md, "Pixel share").
  double pixel_share = 0.35;
  /// Leave out the pixels of i that are occluded in j: their point lies more than
  /// occlusion_tolerance (relative) behind j's own decoded depth where it lands. The test needs
  /// j's depth (keyframe pairs, not one-way frames) and a current estimate, so it is an explicit
  /// step of the factor's owner (PhotometricFactor::without_occluded): the slam graph builder runs
  /// it whenever a pair moves a level finer, `dfslam sfm` before each level.
  bool mask_occlusions = false;
  double occlusion_tolerance = 0.1;  ///< relative depth margin of the occlusion test (0.1: 10 % behind)

  void visit(OptionsVisitor& v) {
    v.field("huber_delta", huber_delta, "Huber threshold on intensity residuals [0..1]", Range::above(0));
    v.field("sigma", sigma, "intensity residual scale; error = sum w*huber(r)/sigma^2", Range::above(0));
    v.field("uncertainty_power", uncertainty_power,
            "per-pixel weight (mean b / b)^n from the network's log b: 0 off, 1, 2", Range::between(0, 4));
    v.field("max_uncertainty_weight", max_uncertainty_weight, "cap of the uncertainty weight", Range::above(0));
    v.field("exact_image_gradient", exact_image_gradient,
            "use the bilinear interpolant's own gradient of I_j (else sampled central differences)");
    v.field("threads", threads, "worker threads over pixels, >= 1", Range::threads());
    v.field("min_pixels_per_thread", min_pixels_per_thread, "use at most (pixels / this) threads, >= 1", Range::at_least(1));
    v.field("block_size", block_size, "pixels per Jacobian block in the Hessian accumulation, >= 1", Range::between(1, 1048576));
    v.field("pixel_share", pixel_share, "share of keyframe i's pixels used, largest gradient first (1: all)",
            Range::above_up_to(0, 1));
    v.field("mask_occlusions", mask_occlusions,
            "leave out pixels of i that lie behind keyframe j's decoded depth (tested when a pair moves a level finer)");
    v.field("occlusion_tolerance", occlusion_tolerance,
            "relative depth margin of the occlusion test: occluded when deeper than (1 + this) x j's depth",
            Range::above(0));
  }
  /// The threads used for a level of `pixels` pixels.
  int threads_for(int pixels) const {
    const int by_size = pixels / (min_pixels_per_thread > 0 ? min_pixels_per_thread : 1);
    return by_size < 1 ? 1 : (by_size < threads ? by_size : threads);
  }
};

struct GeometricOptions {
  /// [m] Huber threshold and residual scale of the depth residuals. 0.5 rather than 0.1: a residual
  /// in metres is smallest when every depth shrinks (the scale is free in monocular mapping), and at
  /// 0.1 that pull dominated the `dfslam sfm` runs (docs/sfm.md: with pho+rep+geo the depth got
  /// worse on 2 of 3 generated sequences; at 0.5 it improved on 3 of 4 datasets, the poses too).
  double huber_delta = 0.5;
  double sigma = 0.5;
  int samples = 1000;        ///< pixels of keyframe i sampled uniformly (with replacement)
  int seed = 0;              ///< seed of the sample set
  bool resample = false;     ///< the slam mapper draws a new sample set every mapping step (stochastic, see docs/factors.md)
  int threads = 1;           ///< worker threads over samples (1000 samples: threading costs more than it gives)
  int block_size = 96;       ///< samples per Jacobian block

  void visit(OptionsVisitor& v) {
    v.field("huber_delta", huber_delta, "Huber threshold on depth residuals [m]", Range::above(0));
    v.field("sigma", sigma, "depth residual scale [m]", Range::above(0));
    v.field("samples", samples, "number of sampled pixels of keyframe i, >= 1", Range::between(1, 100000000));
    v.field("seed", seed, "seed of the pixel sample", Range::at_least(0));
    v.field("resample", resample, "slam: draw a new pixel sample every mapping step");
    v.field("threads", threads, "worker threads over samples, >= 1", Range::threads());
    v.field("block_size", block_size, "samples per Jacobian block, >= 1", Range::between(1, 1048576));
  }
};

struct ReprojectionOptions {
  double cauchy_scale = 4.0;  ///< [px] Cauchy scale on the reprojection distance (≈ matching noise of BRISK)
  /// [px] reprojection residual scale. Above BRISK's ~1 px: the residual also carries the error of
  /// the decoded depth at the keypoint, and at 1 px the matches outweighed the photometric factors.
  /// The generated loops break on both sides: up to 2.5 px a living room (seed 101, 90 mm, its
  /// rotation half the true one) and a 600-frame office loop, from 4 px a close-up office loop
  /// (seed 4242, 66 mm) whose poor predicted depth the weaker matches no longer correct. 3.5 px
  /// maps all sixteen sequences measured (docs/slam.md, "The reprojection weight between two cliffs").
  double sigma = 3.5;

  void visit(OptionsVisitor& v) {
    v.field("cauchy_scale", cauchy_scale, "Cauchy scale on the reprojection distance [px]", Range::above(0));
    v.field("sigma", sigma, "reprojection residual scale [px]", Range::above(0));
  }
};

struct CodePriorOptions {
  /// The latent space is trained towards N(0, I), but 2 (a weaker prior) made the system's maps
  /// better on every sequence measured: ATE 14.9 → 9.8 mm on the real TUM clip, 15.0 → 11.2 mm on
  /// the generated corridor, 34.5 → 30.7 mm on the 600-frame loop (docs/slam.md, 2026-12-18); 4
  /// was worse again on the real clip (16.2 mm).
  double sigma = 2.0;
  /// [relative] The first keyframe's mean proximity is held at its prediction with this σ (a share
  /// of it): monocular scale is the map's seventh gauge freedom, which the pose prior leaves open and
  /// the weak code priors (σ 2) hold only loosely, so without it the whole map keeps sliding along
  /// it and every code is relinearised again and again (factors/priors.h make_scale_prior). 0.003
  /// rather than 0 (2026-12-22): the twelve generated loops ran at 34–62 instead of 18–57 frames/s
  /// and their summed ATE fell 62.9 → 58.9 mm, but the seed-11 corridor went from 0.50 to 0.54 % of
  /// its path, and the 600-frame loops got worse (docs/slam.md, "Holding the scale gauge"). 0: none.
  double scale_sigma = 0.003;

  void visit(OptionsVisitor& v) {
    v.field("sigma", sigma, "standard deviation of the zero-mean code prior", Range::above(0));
    v.field("scale_sigma", scale_sigma, "relative sigma of the first keyframe's mean-proximity (scale) prior; 0: none",
            Range::at_least(0));
  }
};

struct PosePriorOptions {
  double sigma_translation = 1e-4;  ///< [m] small: the prior fixes the gauge
  double sigma_rotation = 1e-4;     ///< [rad]

  void visit(OptionsVisitor& v) {
    v.field("sigma_translation", sigma_translation, "pose prior standard deviation of translation [m]", Range::above(0));
    v.field("sigma_rotation", sigma_rotation, "pose prior standard deviation of rotation [rad]", Range::above(0));
  }
};

struct FactorOptions {
  PhotometricOptions photometric;
  GeometricOptions geometric;
  ReprojectionOptions reprojection;
  CodePriorOptions code_prior;
  PosePriorOptions pose_prior;

  void visit(OptionsVisitor& v) {
    v.section("photometric", photometric, "dense photometric factor");
    v.section("geometric", geometric, "sparse geometric (depth consistency) factor");
    v.section("reprojection", reprojection, "keypoint reprojection factor");
    v.section("code_prior", code_prior, "zero-mean prior on every keyframe code");
    v.section("pose_prior", pose_prior, "prior fixing the first keyframe's pose");
  }
};

}  // namespace df
