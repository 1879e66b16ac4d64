#pragma once
// Tunables of global loop closure and appearance-based relocalisation (paper section V, "Loop
// Closure"; docs/slam.md): the bag-of-words query (src/place), the verification of a candidate
// (BRISK matches, PnP RANSAC with the candidate's decoded depth, then dense tracking against the
// candidate's snapshot), and the loop edge added to the graph. Distances relative to the
// candidate's median depth, as the keyframe selection's, so they mean the same at any map scale.
#include "core/options.h"

namespace df {

struct LoopClosureOptions {
  /// Each new keyframe queries the place database outside the active window (ids older than
  /// mapping.active_window) and closes verified loops. Needs BRISK features: they are detected
  /// for every keyframe when this is on, whatever the factor set.
  bool enabled = true;
  /// A lost frame is first relocalised against the place database's candidates (its BRISK
  /// features, PnP start, tracking), then by the all-keyframe low-resolution alignment.
  bool relocalise_by_appearance = true;
  /// Database candidates verified per new keyframe (best score first).
  int candidates = 3;
  /// Database candidates verified per lost frame.
  int relocalisation_candidates = 3;
  /// Candidates scoring below this normalised L1 similarity are not verified: on the generated
  /// rooms a true revisit scores 0.05–0.3, so this only skips what has nothing in common.
  double min_score = 0.01;
  /// [pixels] PnP RANSAC inlier threshold at the network resolution.
  double pnp_threshold = 3.0;
  /// Fewest PnP inliers (BRISK matches consistent with the candidate's depth) for a candidate.
  int min_pnp_inliers = 20;
  int pnp_iterations = 500;    ///< PnP RANSAC iteration cap
  /// Tracking the keyframe's frame against the candidate (from the PnP pose) must reach this
  /// inlier ratio (the local loops' and relocalisation's bar).
  double min_inlier_ratio = 0.6;
  /// The tracked pose may differ from the PnP pose by at most this translation / median depth …
  double max_pnp_disagreement_ratio = 0.05;
  /// … and this rotation [deg]: both must see the same geometry.
  double max_pnp_disagreement_deg = 3;
  /// Pose distance of a loop: the two views may be at most this translation / median depth …
  double max_translation_ratio = 0.5;
  /// … and this rotation [deg] apart (the paper's "estimated pose distance").
  double max_rotation_deg = 30;
  /// Loop edge: the tracked relative pose as a between factor, standard deviations [m], [deg] …
  /// 3 cm and 1.5° rather than the 5 mm and 0.25° of an alignment as precise as the chain's
  /// photometric edges: loops close between views up to half a median depth apart, where the
  /// tracked pose on predicted depth is off by centimetres, and the stiff edge pulled the map
  /// towards it (2026-12-22: all twelve generated 300-frame loops within 0.5 % of their path,
  /// 72.1 → 63.3 mm summed ATE; docs/slam.md, "Softer loop edges").
  double sigma_translation = 0.03;
  double sigma_rotation_deg = 1.5;
  /// … both times 1 + this × the views' distance / the candidate's median depth (0: fixed σ): at
  /// the verifier's limit of half a depth, three times. With the keypoints of low-contrast frames
  /// (features.keypoints.min_threshold) more loops close between distant views; fixed deviations
  /// took the seed-11 corridor to 12.4 mm (0.53 %), widening to 11.5 mm (docs/slam.md).
  double sigma_per_baseline = 4;
  /// … and reprojection factors on the PnP inliers in both directions (the paper's loop factors).
  bool reprojection = true;
  /// Solver iterations after a loop was closed (the whole chain moves).
  int iterations = 30;

  void visit(OptionsVisitor& v) {
    v.field("enabled", enabled, "close global loops by place recognition (needs BRISK features on every keyframe)");
    v.field("relocalise_by_appearance", relocalise_by_appearance,
            "relocalise lost frames by place recognition first, then by all-keyframe alignment");
    v.field("candidates", candidates, "place candidates verified per new keyframe", Range::between(1, 100));
    v.field("relocalisation_candidates", relocalisation_candidates, "place candidates verified per lost frame",
            Range::between(1, 100));
    v.field("min_score", min_score, "place candidates scoring below this are not verified", Range::probability());
    v.field("pnp_threshold", pnp_threshold, "PnP RANSAC inlier threshold [pixels]", Range::above(0));
    v.field("min_pnp_inliers", min_pnp_inliers, "fewest PnP inliers of a verified candidate", Range::between(4, 100000));
    v.field("pnp_iterations", pnp_iterations, "PnP RANSAC iteration cap", Range::between(1, 1000000));
    v.field("min_inlier_ratio", min_inlier_ratio, "tracking inlier ratio a verified candidate needs", Range::probability());
    v.field("max_pnp_disagreement_ratio", max_pnp_disagreement_ratio,
            "tracked and PnP pose may differ by this translation / median depth", Range::above(0));
    v.field("max_pnp_disagreement_deg", max_pnp_disagreement_deg, "... and this rotation [deg]", Range::above_up_to(0, 180));
    v.field("max_translation_ratio", max_translation_ratio, "loop views at most this translation / median depth apart",
            Range::above(0));
    v.field("max_rotation_deg", max_rotation_deg, "loop views at most this rotation [deg] apart", Range::above_up_to(0, 180));
    v.field("sigma_translation", sigma_translation, "loop edge: relative pose standard deviation [m]", Range::above(0));
    v.field("sigma_rotation_deg", sigma_rotation_deg, "loop edge: relative rotation standard deviation [deg]", Range::above(0));
    v.field("sigma_per_baseline", sigma_per_baseline,
            "loop edge: both deviations times 1 + this x distance / median depth (0: fixed)", Range::at_least(0));
    v.field("reprojection", reprojection, "loop edge: reprojection factors on the PnP inliers, both directions");
    v.field("iterations", iterations, "solver iterations after a closed loop", Range::between(1, 1000));
  }
};

}  // namespace df
