#pragma once
// Every tunable of the SLAM system (`dfslam run`, DESIGN.md section 6), with its default and why.
// Distances that decide keyframes are relative to the keyframe's median depth, so that they mean
// the same at any map scale (a monocular map's scale is only as good as the network's prediction).
#include <string>

#include "core/options.h"
#include "slam/loop_closure_options.h"

namespace df {

struct KeyframeSelectionOptions {
  double min_inlier_ratio = 0.6;       ///< below this tracking inlier ratio: a new keyframe
  /// translation from the keyframe / its median depth beyond which: a new keyframe (0.06 rather than
  /// 0.12: better poses and depth on the TUM clip and on a generated loop, docs/slam.md)
  double max_translation_ratio = 0.06;
  double max_rotation_deg = 10;        ///< [deg] rotation from the keyframe beyond which: a new keyframe
  int min_frames_between = 2;          ///< frames tracked at least between two keyframes
  /// After this many tracked frames a new keyframe is made whatever the pose says (0: never). A
  /// translation the tracker takes for a rotation stays under both pose thresholds while the
  /// frames drift from the truth (a 600-frame loop: 33 frames, errors up to 15 cm; 15 lowered the
  /// ATE on 4 of 7 sequences, left 2 unchanged and raised it on one; docs/slam.md, "A keyframe at
  /// least every 15 frames").
  int max_frames_between = 15;
  /// … provided the camera has moved at least this fraction of max_translation_ratio or of
  /// max_rotation_deg from its keyframe: a camera at rest makes no keyframes.
  double max_frames_min_motion = 0.25;
  void visit(OptionsVisitor& v) {
    v.field("min_inlier_ratio", min_inlier_ratio, "tracking inlier ratio below which a new keyframe is made", Range::probability());
    v.field("max_translation_ratio", max_translation_ratio,
            "translation from the keyframe over its median depth beyond which a new keyframe is made", Range::above(0));
    v.field("max_rotation_deg", max_rotation_deg, "rotation from the keyframe [deg] beyond which a new keyframe is made", Range::above_up_to(0, 180));
    v.field("min_frames_between", min_frames_between, "fewest tracked frames between two keyframes", Range::between(0, 1000));
    v.field("max_frames_between", max_frames_between, "tracked frames after which a new keyframe is made (0: no limit)",
            Range::between(0, 100000));
    v.field("max_frames_min_motion", max_frames_min_motion,
            "... if the camera moved this fraction of the translation or rotation threshold", Range::probability());
  }
};

/// How the map starts (paper section V-C, "Initialization").
struct InitialisationOptions {
  /// "single": the first frame is the first keyframe, its depth the network's prediction (the
  /// paper's default, which also starts a camera at rest); "multi": the first `frames` frames all
  /// become keyframes and their graph is optimised before tracking starts (the paper's fallback
  /// when the prediction cannot track the first motion); "auto": single, switching to multi when
  /// `lost_frames` frames in a row are lost while the map still holds only its first keyframe.
  std::string mode = "auto";
  /// Keyframes of a multi-frame initialisation, the first included. 4 with the default 3
  /// connections: every initial keyframe is connected to every other.
  int frames = 4;
  int lost_frames = 2;  ///< auto: lost frames in a row (before a second keyframe) that start multi-frame
  int max_steps = 20;   ///< mapping steps on the initial graph before tracking starts (fewer when converged)
  void visit(OptionsVisitor& v) {
    v.field("mode", mode, "how the map starts: single, multi or auto (single, multi when the first frames are lost)");
    v.field("frames", frames, "keyframes of a multi-frame initialisation, the first included", Range::between(2, 100));
    v.field("lost_frames", lost_frames, "auto: lost frames in a row before a second keyframe that start multi-frame",
            Range::between(1, 1000));
    v.field("max_steps", max_steps, "mapping steps on the initial graph before tracking starts", Range::between(0, 10000));
  }
};

struct MappingOptions {
  /// "pho", "pho+rep", "pho+geo", "all": the factors connecting keyframes. pho+rep by default:
  /// the reprojection factors widen the basin and cost little (docs/slam.md).
  std::string factors = "pho+rep";
  int connections = 3;          ///< each new keyframe is connected to the last N keyframes, both directions
  int coarsest_level = 2;       ///< photometric factors of a new pair start at this pyramid level …
  int steps_per_level = 1;      ///< … and move one level finer after this many mapping steps …
  int finest_level = 0;         ///< … down to this level (0: the network's full resolution)
  int iterations_per_step = 3;  ///< solver iterations of one mapping step
  int iterations_new_keyframe = 10;  ///< offline: iterations after a new keyframe (mapping to convergence)
  /// The map counts as converged when a mapping step lowers the error by less than this share;
  /// offline mode then runs no step until something new arrives.
  double converged_relative_decrease = 1e-3;
  /// Centre each code prior on the network's predicted code (the CVAE's conditional prior): with
  /// the shipped weights the latent is far from N(0, I), and a zero-mean prior pulls every depth
  /// towards the zero code's (docs/sfm.md).
  bool prior_on_prediction = true;
  int one_way_every = 3;        ///< every n-th tracked frame that is not a keyframe becomes a one-way frame (0: none)
  /// Pyramid level of a one-way frame's photometric factor. 2 rather than 1 since the weaker code
  /// prior (2026-12-18): at level 1 the one-way frames collapsed the map of a close-up office loop
  /// (seed 4242: 77.7 mm, depth absrel 20), at 2 it maps (6.8 mm), and the generated loops are
  /// better (office 7.01 → 5.26 mm, living room 4.66 → 4.41, corridor 11.35 → 11.25); the real
  /// clip is worse, 11.4 → 15.5 mm (docs/slam.md, "One-way frames at level 2").
  int one_way_level = 2;
  int one_way_lifetime = 4;     ///< mapping steps after which a one-way frame is marginalised
  int active_window = 10;       ///< local loop closure looks at the last N keyframes
  double loop_max_translation_ratio = 0.25;  ///< local loop candidate: translation / median depth below this
  double loop_max_rotation_deg = 20;         ///< local loop candidate: rotation below this [deg]
  double loop_min_inlier_ratio = 0.6;        ///< a local loop is accepted when tracking reaches this inlier ratio
  double snapshot_code_change = 0.01;  ///< a keyframe's tracking problem is rebuilt when its code moved this far
  double snapshot_pose_change = 1e-4;  ///< … or its pose (tangent norm)
  int queue_capacity = 8;       ///< realtime mode: keyframes/one-way frames waiting for the mapper at most
  /// Realtime mode: a network thread makes new keyframes (network pass, features, first snapshot)
  /// while tracking goes on against the previous ones (at ~50 ms the network pass on the tracking
  /// thread cost the next frame or two at 30 Hz; on the mapping thread it waited behind mapping
  /// steps). Offline mode is unaffected.
  bool network_thread = true;
  int threads = 2;              ///< keyframes whose tracking snapshot is rebuilt side by side (graph.threads runs the factors)
  void visit(OptionsVisitor& v) {
    v.field("factors", factors, "factors between keyframes: pho, pho+rep, pho+geo or all");
    v.field("connections", connections, "a new keyframe is connected to the last N keyframes", Range::between(1, 100));
    v.field("coarsest_level", coarsest_level, "photometric factors of a new pair start at this pyramid level", Range::between(0, 16));
    v.field("steps_per_level", steps_per_level, "mapping steps before a pair's photometric factor moves one level finer", Range::between(1, 1000));
    v.field("finest_level", finest_level, "finest pyramid level of keyframe pairs' photometric factors (0: full resolution)", Range::between(0, 16));
    v.field("iterations_per_step", iterations_per_step, "solver iterations per mapping step", Range::between(1, 1000));
    v.field("iterations_new_keyframe", iterations_new_keyframe, "offline: solver iterations after a new keyframe", Range::between(1, 1000));
    v.field("converged_relative_decrease", converged_relative_decrease,
            "a mapping step gaining less than this share of the error means converged", Range::between(0, 1));
    v.field("prior_on_prediction", prior_on_prediction, "centre code priors on the predicted code (else zero)");
    v.field("one_way_every", one_way_every, "every n-th tracked non-keyframe becomes a one-way frame (0: none)", Range::between(0, 1000));
    v.field("one_way_level", one_way_level, "pyramid level of one-way frames' photometric factors", Range::between(0, 16));
    v.field("one_way_lifetime", one_way_lifetime, "mapping steps before a one-way frame is marginalised", Range::between(0, 1000));
    v.field("active_window", active_window, "local loop closure considers the last N keyframes", Range::between(1, 1000));
    v.field("loop_max_translation_ratio", loop_max_translation_ratio, "local loop: translation / median depth below this", Range::at_least(0));
    v.field("loop_max_rotation_deg", loop_max_rotation_deg, "local loop: rotation below this [deg]", Range::between(0, 180));
    v.field("loop_min_inlier_ratio", loop_min_inlier_ratio, "local loop: tracking inlier ratio needed to accept", Range::probability());
    v.field("snapshot_code_change", snapshot_code_change, "rebuild a keyframe's tracking problem when its code moved this far", Range::at_least(0));
    v.field("snapshot_pose_change", snapshot_pose_change, "... or its pose (tangent norm)", Range::at_least(0));
    v.field("queue_capacity", queue_capacity, "realtime: mapping jobs waiting at most", Range::between(1, 10000));
    v.field("network_thread", network_thread,
            "realtime: a network thread makes new keyframes (network, features) while tracking goes on");
    v.field("threads", threads, "worker threads rebuilding tracking snapshots of moved keyframes", Range::threads());
  }
};

struct FrontEndOptions {
  bool motion_model = true;  ///< start tracking from the constant-velocity prediction (else the last pose)
  /// Rotation hypotheses [deg] tried at the coarsest level when the first attempt is lost (about
  /// the camera's x and y axes, ±this), as DSO does when it is unsure; 0: none.
  double rotation_hypothesis_deg = 4;
  /// Lost test against a wrong convergence: a frame whose velocity jumps past this multiple of
  /// the previous one (and past max_rotation_step_deg) is re-tracked from the other starts.
  double max_rotation_step_deg = 12;
  /// … and so is a translation step beyond this share of the keyframe's median depth (0.1 at 2 m
  /// and 30 Hz: 6 m/s, far beyond a hand-held or robot camera) …
  double max_translation_step_ratio = 0.1;
  /// … and a frame whose inlier ratio falls by more than this below the previous frame's.
  double max_inlier_drop = 0.12;
  int relocalisation_candidates = 3;  ///< keyframes whose coarse alignment is refined when relocalising
  /// A relocalised pose needs this inlier ratio at full resolution (stricter than tracking's
  /// lost test: a wrong relocalisation puts the rest of the run in the wrong place).
  double relocalisation_min_inlier_ratio = 0.6;
  /// A frame is tracked against its keyframe's depth as it is then: for the newest keyframe that is
  /// still the network's prediction. So each tracked frame is kept and tracked again (from its
  /// pose at the current map) once its keyframe has left the active window, its depth refined by
  /// the keyframes after it, and at the end of the run; the trajectory takes the second pose.
  bool retrack = true;
  int retrack_per_frame = 2;      ///< re-trackings at most per new frame (spreads the work)
  int retrack_max_pending = 300;  ///< frames kept at most (memory): past it the oldest is re-tracked at once
  /// A frame tracked against the keyframe before it is re-tracked against the next keyframe (made
  /// after it, so unknown when it was tracked) when that one is nearer in time, and keeps its
  /// first keyframe when that tracking is lost or fits clearly worse. (On the TUM clip the frames
  /// just before a keyframe, tracked against one 10 frames back, lagged by up to 46 mm.)
  bool retrack_nearest_in_time = true;
  void visit(OptionsVisitor& v) {
    v.field("motion_model", motion_model, "start tracking from the constant-velocity prediction");
    v.field("rotation_hypothesis_deg", rotation_hypothesis_deg,
            "rotation hypotheses tried when tracking is lost [deg]; 0: none");
    v.field("max_rotation_step_deg", max_rotation_step_deg,
            "a tracked rotation step above this [deg] is checked against the other starts", Range::above_up_to(0, 180));
    v.field("max_translation_step_ratio", max_translation_step_ratio,
            "a tracked translation step above this share of the median depth is checked against the other starts",
            Range::above(0));
    v.field("max_inlier_drop", max_inlier_drop,
            "a tracked frame whose inlier ratio drops by more than this is checked against the other starts",
            Range::probability());
    v.field("relocalisation_candidates", relocalisation_candidates,
            "keyframes whose coarse relocalisation is refined at full resolution", Range::between(1, 1000));
    v.field("relocalisation_min_inlier_ratio", relocalisation_min_inlier_ratio,
            "inlier ratio a relocalised pose needs at full resolution", Range::probability());
    v.field("retrack", retrack,
            "track each frame again once its keyframe's depth is refined (left the active window; end of run)");
    v.field("retrack_per_frame", retrack_per_frame, "re-trackings at most per new frame", Range::between(1, 1000));
    v.field("retrack_max_pending", retrack_max_pending,
            "frames kept for re-tracking at most; past it the oldest is re-tracked at once", Range::between(1, 100000));
    v.field("retrack_nearest_in_time", retrack_nearest_in_time,
            "re-track against the next keyframe when it is nearer in time than the one before the frame");
  }
};

/// What `dfslam run` writes (slam/run_outputs.h).
struct OutputOptions {
  int cloud_stride = 2;           ///< every n-th pixel in x and y of each keyframe goes into map.ply
  double max_relative_sigma = 0.3;  ///< points whose σ_d / d exceeds this are left out of map.ply
  /// confidence = exp(−(σ_d / d) / confidence_scale): 0.37 at this relative standard deviation
  double confidence_scale = 0.1;
  void visit(OptionsVisitor& v) {
    v.field("cloud_stride", cloud_stride, "map.ply takes every n-th pixel of each keyframe, >= 1", Range::between(1, 1000));
    v.field("max_relative_sigma", max_relative_sigma, "map.ply leaves out points with sigma_d / d above this", Range::above(0));
    v.field("confidence_scale", confidence_scale, "confidence = exp(-(sigma_d / d) / this)", Range::above(0));
  }
};

struct SlamOptions {
  InitialisationOptions init;
  KeyframeSelectionOptions keyframes;
  MappingOptions mapping;
  FrontEndOptions front_end;
  OutputOptions output;
  LoopClosureOptions loops;
  void visit(OptionsVisitor& v) {
    v.section("init", init, "how the map starts: one frame's prediction, or several frames optimised together");
    v.section("keyframes", keyframes, "keyframe selection");
    v.section("mapping", mapping, "the keyframe map: factors, schedule, one-way frames, local loops");
    v.section("front_end", front_end, "frame tracking: motion model, hypotheses, lost test");
    v.section("output", output, "outputs of dfslam run: point cloud density and confidence");
    v.section("loops", loops, "global loop closure and appearance relocalisation (place recognition)");
  }
};

}  // namespace df
