// The whole system end to end on generated sequences: it tracks every frame, makes keyframes and
// one-way frames (all marginalised at the end), keeps the trajectory error bounded, is
// deterministic offline, writes outputs io reads back, and recovers from black frames and jumps.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "eval/ate.h"
#include "io/depth_png.h"
#include "io/image_file.h"
#include "io/open_sequence.h"
#include "io/ply_file.h"
#include "io/trajectory_file.h"
#include "slam/run_evaluation.h"
#include "slam/run_outputs.h"
#include "slam/sequence_runner.h"
#include "slam_test_data.h"

namespace df {
namespace {

struct SystemRun {
  std::unique_ptr<Sequence> seq;
  std::unique_ptr<FramePipeline> pipeline;
  std::unique_ptr<System> system;
  RunReport report;
};

SystemRun run_system(const std::string& folder, const SystemConfig& config, RunMode mode = RunMode::kOffline,
               int max_frames = 0, int read_ahead = RunSettings().read_ahead) {
  SystemRun r;
  r.seq = open_sequence(folder, IoOptions());
  r.system = std::make_unique<System>(config, test::shipped_network(), mode);
  r.pipeline = std::make_unique<FramePipeline>(r.seq->calibration().colour, r.system->camera(),
                                               r.system->frame_levels());
  RunSettings s;
  s.max_frames = max_frames;
  s.read_ahead = read_ahead;
  r.report = run_sequence(*r.seq, *r.pipeline, *r.system, s);
  return r;
}

constexpr int kFrames = 90;

TEST(System, TracksAGeneratedLoopWithBoundedError) {
  const std::string seq = test::generated_sequence("office", "loop", kFrames, 11);
  SystemRun r = run_system(seq, test::test_config());
  EXPECT_EQ(r.report.processed, kFrames);
  EXPECT_EQ(r.system->lost(), 0);
  const auto kfs = r.system->keyframes();
  EXPECT_GE(kfs.size(), 3u);
  const MapperStats& m = r.system->mapper_stats();
  EXPECT_GT(m.one_way_frames, 0);
  EXPECT_EQ(m.marginalised, m.one_way_frames);  // every one-way frame is gone after finish()
  EXPECT_FALSE(m.failed);
  const RunEvaluation ev = evaluate_run(*r.seq, *r.pipeline, *r.system, EvalOptions());
  EXPECT_EQ(ev.ate_pairs, kFrames);
  EXPECT_GT(ev.path_length_m, 0.3);
  // Bounded: a few percent of the path (the note reports the real numbers on longer sequences).
  EXPECT_LT(ev.ate_sim3_rmse_m, 0.05 * ev.path_length_m);
  ASSERT_TRUE(ev.depth_absrel.has_value());
  EXPECT_LT(*ev.depth_absrel, 0.5);
  // The map's depth and its trajectory agree in scale (both against the ground truth). Not closely
  // on 90 frames of this orbit (0.87 against 1.04): early on, the orbit's angle trades against the
  // predicted depth relief, which wider baselines resolve (within 3 % on the 300-frame loops).
  ASSERT_TRUE(ev.depth_scale.has_value());
  EXPECT_NEAR(std::log(*ev.depth_scale / ev.ate_scale), 0.0, std::log(1.3)) << *ev.depth_scale << " vs " << ev.ate_scale;
}

TEST(System, OfflineModeIsDeterministic) {
  const std::string seq = test::generated_sequence("office", "loop", kFrames, 11);
  SystemRun a = run_system(seq, test::test_config(), RunMode::kOffline, 40);
  SystemRun b = run_system(seq, test::test_config(), RunMode::kOffline, 40);
  const Trajectory ta = a.system->trajectory(), tb = b.system->trajectory();
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].timestamp, tb[i].timestamp);
    EXPECT_EQ((ta[i].T_wc.translation() - tb[i].T_wc.translation()).norm(), 0.0) << i;
  }
  EXPECT_EQ(a.system->keyframes().size(), b.system->keyframes().size());
}

TEST(System, ReadingFramesAheadLeavesTheRunAsItIs) {
  // The runner's reader thread (RunSettings::read_ahead) only moves the reading: the same frames,
  // in the same order, give the same run as reading each when it is due.
  const std::string seq = test::generated_sequence("office", "loop", kFrames, 11);
  ASSERT_GT(RunSettings().read_ahead, 0);  // the default reads ahead
  SystemRun ahead = run_system(seq, test::test_config(), RunMode::kOffline, 30);
  SystemRun inline_ = run_system(seq, test::test_config(), RunMode::kOffline, 30, 0);
  EXPECT_EQ(ahead.report.read, 30);
  EXPECT_EQ(ahead.report.processed, inline_.report.processed);
  EXPECT_EQ(ahead.report.rectify_ms.size(), inline_.report.rectify_ms.size());
  EXPECT_EQ(ahead.report.last_colour.width(), 320);  // the input image, not the rectified one
  const Trajectory ta = ahead.system->trajectory(), tb = inline_.system->trajectory();
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i)
    EXPECT_EQ((ta[i].T_wc.translation() - tb[i].T_wc.translation()).norm(), 0.0) << i;
  EXPECT_EQ(ahead.system->retracked(), inline_.system->retracked());
}

TEST(System, RealtimeModeMapsOnItsOwnThread) {
  const std::string seq = test::generated_sequence("office", "loop", kFrames, 11);
  SystemRun r = run_system(seq, test::test_config(), RunMode::kRealtime, 60);
  EXPECT_EQ(r.report.processed, 60);
  EXPECT_GE(r.system->keyframes().size(), 2u);
  EXPECT_GT(r.system->mapper_stats().steps, 0);
  // Keyframes are made on the network thread (slam.mapping.network_thread): each one
  // ends up as the keyframe of its own frame's record, at the identity, and of no other record.
  const auto keyframes = r.system->keyframes();
  std::vector<int> made_by(keyframes.size(), -1);
  for (const FrameRecord& rec : r.system->records()) {
    if (!rec.new_keyframe) continue;
    ASSERT_GE(rec.keyframe, 0);
    ASSERT_LT(rec.keyframe, int(keyframes.size()));
    EXPECT_EQ(made_by[std::size_t(rec.keyframe)], -1) << "keyframe " << rec.keyframe << " made twice";
    made_by[std::size_t(rec.keyframe)] = rec.id;
    EXPECT_EQ(keyframes[std::size_t(rec.keyframe)]->frame().id, rec.id);
    EXPECT_EQ(rec.T_kc.log().norm(), 0.0);
  }
  for (std::size_t k = 0; k < made_by.size(); ++k) EXPECT_GE(made_by[k], 0) << "keyframe " << k << " has no record";
  const RunEvaluation ev = evaluate_run(*r.seq, *r.pipeline, *r.system, EvalOptions());
  EXPECT_LT(ev.ate_sim3_rmse_m, 0.1 * ev.path_length_m);
  // The copy of the graph the mapping thread publishes with its estimate (what the live viewer
  // reads while it runs) is the graph.
  const MapEstimate e = r.system->estimate();
  const std::vector<GraphEdge> edges = r.system->edges();
  ASSERT_EQ(e.edges.size(), edges.size());
  EXPECT_GE(edges.size(), r.system->keyframes().size() - 1);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    EXPECT_EQ(e.edges[k].i, edges[k].i);
    EXPECT_EQ(e.edges[k].j, edges[k].j);
    EXPECT_EQ(e.edges[k].kind, edges[k].kind);
  }
  EXPECT_EQ(e.loops_local, r.system->mapper_stats().loops_local);
}

TEST(System, OutputsAreReadableByIo) {
  const std::string seq = test::generated_sequence("office", "loop", kFrames, 11);
  SystemRun r = run_system(seq, test::test_config(), RunMode::kOffline, 30);
  const std::optional<RunEvaluation> ev = evaluate_run(*r.seq, *r.pipeline, *r.system, EvalOptions());
  test::TempDir out;
  const nlohmann::json summary = run_summary(*r.system, r.report, ev);
  write_run_outputs(out.str(), *r.system, summary, OutputOptions());
  const Trajectory t = read_tum_trajectory(out / "trajectory.txt");
  EXPECT_EQ(int(t.size()), 30);
  const Trajectory k = read_tum_trajectory(out / "keyframes.txt");
  EXPECT_EQ(k.size(), r.system->keyframes().size());
  const PointCloud cloud = read_ply(out / "map.ply");
  EXPECT_GT(cloud.size(), 1000u);
  EXPECT_EQ(cloud.confidence.size(), cloud.size());
  EXPECT_EQ(cloud.colours.size(), cloud.size());
  const ImageF depth = read_depth_png(out / "keyframes/000000_depth.png", 1000.0);
  const ImageF sigma = read_depth_png(out / "keyframes/000000_sigma.png", 1000.0);
  EXPECT_EQ(depth.width(), 256);
  EXPECT_EQ(sigma.height(), 192);
  int valid = 0, with_sigma = 0;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    valid += depth.data()[i] > 0;
    with_sigma += sigma.data()[i] > 0;
  }
  EXPECT_GT(valid, int(depth.size() / 2));
  EXPECT_GT(with_sigma, int(depth.size() / 2));
  EXPECT_EQ(read_colour_image(out / "keyframes/000000_rgb.png").width(), 256);
  const nlohmann::json j = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(j["frames"], 30);
  for (const char* key : {"keyframes", "one_way_frames", "lost", "relocalised", "dropped", "loops_local", "wall_s", "fps"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* stage : {"rectify", "track", "network", "mapping", "features"})
    EXPECT_TRUE(j["timing_ms"].contains(stage)) << stage;
  // The solver's counters: every factor is linearised at least once, rejected steps are iterations.
  EXPECT_GT(j["solver_iterations"].get<int>(), 0);
  EXPECT_LE(j["solver_rejected_steps"].get<int>(), j["solver_iterations"].get<int>());
  EXPECT_GT(j["solver_linearisations"].get<long>(), 0);
  for (const char* key : {"ate_sim3_rmse_m", "ate_scale", "ate_pairs", "rpe_trans_rmse_m", "rpe_rot_rmse_deg",
                          "depth_absrel", "depth_pc110", "depth_scale"})
    EXPECT_TRUE(j["eval"].contains(key)) << key;
}

/// Feeds n frames through an offline system; `transform(i)` decides what the i-th frame is: nullopt
/// for frame i of `seq` as read, or (index of the frame whose timestamp it takes, image).
template <typename Transform>
std::unique_ptr<System> feed(const Sequence& seq, int n, Transform transform,
                             const SystemConfig& config = test::test_config()) {
  auto system = std::make_unique<System>(config, test::shipped_network(), RunMode::kOffline);
  const FramePipeline pipeline(seq.calibration().colour, system->camera(), system->frame_levels());
  for (int i = 0; i < n; ++i) {
    const std::optional<std::pair<int, ImageRgb8>> f = transform(i);
    const Frame frame = seq.load(std::size_t(f ? f->first : i));
    system->add_frame(pipeline.process(i, 0.1 * i, f ? f->second : frame.colour, "test"));
  }
  system->finish();
  return system;
}

TEST(System, StartsAndHoldsStillWhenTheCameraDoesNotMove) {
  // A robot at rest: the same view over and over. One-frame initialisation starts at once, and the
  // pose must not drift.
  const auto seq = open_sequence(test::generated_sequence("office", "loop", kFrames, 11), IoOptions());
  const ImageRgb8 still = seq->load(5).colour;
  auto system = feed(*seq, 40, [&](int i) -> std::optional<std::pair<int, ImageRgb8>> { return std::make_pair(i, still); });
  EXPECT_EQ(system->lost(), 0);
  EXPECT_EQ(system->keyframes().size(), 1u);
  const Trajectory t = system->trajectory();
  ASSERT_EQ(t.size(), 40u);
  for (const StampedPose& p : t) {
    EXPECT_LT(p.T_wc.translation().norm(), 1e-3);
    EXPECT_LT(p.T_wc.so3().log().norm(), 1e-3);
  }
}

TEST(System, TrackedFramesAreTrackedAgainOnceTheirKeyframeIsRefined) {
  // slam.front_end.retrack: a frame waits until its keyframe has left the active window (or the
  // pending bound is reached), then takes the pose of a second tracking; after finish() all have.
  const auto seq = open_sequence(test::generated_sequence("office", "loop", kFrames, 11), IoOptions());
  SystemConfig config = test::test_config();
  config.slam.mapping.active_window = 2;
  config.slam.front_end.retrack_max_pending = 6;
  System system(config, test::shipped_network(), RunMode::kOffline);
  const FramePipeline pipeline(seq->calibration().colour, system.camera(), system.frame_levels());
  for (int i = 0; i < 50; ++i) {
    system.add_frame(pipeline.process(i, 0.1 * i, seq->load(std::size_t(i)).colour, "test"));
    EXPECT_LE(system.retrack_pending(), 6) << i;
  }
  EXPECT_GT(system.retracked(), 0);  // during the run, not only at its end
  system.finish();
  EXPECT_EQ(system.retrack_pending(), 0);
  int frames = 0, flagged = 0;
  for (const FrameRecord& r : system.records()) {
    if (r.new_keyframe) {
      EXPECT_FALSE(r.retracked) << r.id;  // a keyframe's pose is the map's
    }
    frames += !r.lost && !r.new_keyframe;
    flagged += r.retracked;
  }
  EXPECT_EQ(flagged, system.retracked());
  // Only a second tracking that is lost or fits clearly worse keeps the first pose.
  EXPECT_GE(flagged, frames * 9 / 10);
  EXPECT_EQ(system.timings().retrack.size(), std::size_t(frames));
  // slam.front_end.retrack_nearest_in_time: frames nearer to the keyframe made after them than to
  // the one before are re-tracked against the later one, which did not exist when they were tracked.
  const auto keyframes = system.keyframes();
  std::vector<int> made_at;
  for (const auto& kf : keyframes) made_at.push_back(kf->frame().id);
  int later = 0;
  for (const FrameRecord& r : system.records()) {
    if (r.lost || r.new_keyframe || made_at[std::size_t(r.keyframe)] <= r.id) continue;
    ++later;
    EXPECT_TRUE(r.retracked) << r.id;
    int before = -1;  // the frame of the last keyframe made at or before this one
    for (int f : made_at)
      if (f <= r.id) before = std::max(before, f);
    EXPECT_LT(made_at[std::size_t(r.keyframe)] - r.id, r.id - before) << r.id;
  }
  EXPECT_GT(later, 0);

  config.slam.front_end.retrack = false;
  auto off = feed(*seq, 20, [](int) { return std::optional<std::pair<int, ImageRgb8>>(); }, config);
  EXPECT_EQ(off->retracked(), 0);
  EXPECT_TRUE(off->timings().retrack.empty());
  for (const FrameRecord& r : off->records()) {  // tracked frames only know earlier keyframes
    if (!r.lost) {
      EXPECT_LE(off->keyframes()[std::size_t(r.keyframe)]->frame().id, r.id) << r.id;
    }
  }
}

TEST(System, FastRotationsKeepTracking) {
  // rpy motion at 3.5× its nominal 40°/s: up to ~4.7° per frame at 30 Hz, like TUM fr1/rpy.
  const std::string folder = test::generated_sequence("office", "rpy", 60, 5, 3.5);
  SystemRun r = run_system(folder, test::test_config());
  double max_step = 0;
  for (std::size_t i = 1; i < r.seq->size(); ++i)
    max_step = std::max(max_step, (r.seq->info(i - 1).T_wc->inverse() * *r.seq->info(i).T_wc).so3().log().norm());
  EXPECT_GT(max_step * 180 / M_PI, 3.5);  // the sequence really is fast
  EXPECT_EQ(r.system->lost(), 0);
  const RunEvaluation ev = evaluate_run(*r.seq, *r.pipeline, *r.system, EvalOptions());
  EXPECT_LT(ev.rpe_rot_rmse_deg, 2.0);
}

TEST(System, BlackFramesAreLostAndTrackingRecovers) {
  const auto seq = open_sequence(test::generated_sequence("office", "loop", kFrames, 11), IoOptions());
  const ImageRgb8 black(320, 240, Rgb8{0, 0, 0});
  const ImageRgb8 white(320, 240, Rgb8{255, 255, 255});
  auto system = feed(*seq, 40, [&](int i) -> std::optional<std::pair<int, ImageRgb8>> {
    if (i >= 15 && i < 18) return std::make_pair(i, black);
    if (i == 18) return std::make_pair(i, white);
    return std::nullopt;
  });
  const auto& rec = system->records();
  for (int i = 15; i <= 18; ++i) {
    EXPECT_TRUE(rec[i].lost) << i;
    EXPECT_TRUE(rec[i].textureless) << i;
  }
  for (int i = 19; i < 40; ++i) EXPECT_FALSE(rec[i].lost) << i;
  EXPECT_EQ(system->lost(), 4);
  EXPECT_EQ(int(system->trajectory().size()), 36);  // lost frames have no pose
}

TEST(System, AJumpBackRecoversWithinAFewFrames) {
  const auto seq = open_sequence(test::generated_sequence("office", "loop", kFrames, 11), IoOptions());
  // Frames 0..44, then a cut back to frame 2 and on from there.
  auto system = feed(*seq, 55, [&](int i) -> std::optional<std::pair<int, ImageRgb8>> {
    if (i < 45) return std::nullopt;
    const int j = 2 + (i - 45);
    return std::make_pair(j, seq->load(std::size_t(j)).colour);  // the image of frame j
  });
  const auto& rec = system->records();
  int recovered_by = -1;
  for (int i = 45; i < 55; ++i)
    if (!rec[i].lost) {
      recovered_by = i;
      break;
    }
  ASSERT_GE(recovered_by, 45);
  EXPECT_LE(recovered_by, 50);
  // After the cut the frames show frames 2.. again. Within three frames their poses must be back
  // near those tracked for 2.. before (6 cm: the map's own inconsistency between the two passes
  // is 3–5 cm here). The first frame after the cut is not required to be right: tracking it from
  // the motion model converges to a wrong pose with 80 % inliers, which the lost test does not
  // catch yet (noted in the system issue).
  std::map<int, SE3d> pose_of;  // record index → pose
  {
    const Trajectory t = system->trajectory();
    std::size_t k = 0;
    for (int r = 0; r < int(rec.size()); ++r)
      if (!rec[r].lost) pose_of[r] = t[k++].T_wc;
  }
  for (int i = 48; i < 55; ++i) {
    ASSERT_FALSE(rec[i].lost) << i;
    const int before = 2 + (i - 45);
    EXPECT_LT((pose_of.at(i).translation() - pose_of.at(before).translation()).norm(), 0.06) << i;
  }
}

/// ATE (Sim3) of the tracked records from `first` on against the sequence's ground truth, where
/// record i shows frame i of `seq` (feed() gives the records their own timestamps).
double ate_from(const System& system, const Sequence& seq, int first) {
  Trajectory gt, est;
  const Trajectory t = system.trajectory();
  std::size_t k = 0;
  const auto& rec = system.records();
  for (int i = 0; i < int(rec.size()); ++i) {
    if (rec[i].lost) continue;
    if (i >= first) {
      gt.push_back({double(i), *seq.info(std::size_t(i)).T_wc});
      est.push_back({double(i), t[k].T_wc});
    }
    ++k;
  }
  EvalOptions o;
  o.alignment = "sim3";
  return evaluate_ate(gt, est, o).error.rmse;
}

TEST(System, MultiFrameInitialisationOptimisesTheFirstFramesTogether) {
  const auto seq = open_sequence(test::generated_sequence("office", "loop", kFrames, 11), IoOptions());
  SystemConfig config = test::test_config();
  config.slam.init.mode = "multi";
  auto system = feed(*seq, 40, [](int) { return std::optional<std::pair<int, ImageRgb8>>(); }, config);
  EXPECT_EQ(system->initialisation(), "multi");
  EXPECT_EQ(system->initial_keyframes(), 4);
  const auto& rec = system->records();
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(rec[i].new_keyframe && rec[i].initial) << i;
    EXPECT_EQ(rec[i].keyframe, i);
  }
  EXPECT_FALSE(rec[4].initial);
  EXPECT_EQ(system->lost(), 0);
  // The first keyframes see each other: every pair of them is connected.
  std::set<std::pair<int, int>> initial_pairs;
  for (const GraphEdge& e : system->edges())
    if (e.kind == EdgeKind::kPhotometric && e.i < 4 && e.j < 4) initial_pairs.insert(std::minmax(e.i, e.j));
  EXPECT_EQ(initial_pairs.size(), 6u);
  EXPECT_LT(ate_from(*system, *seq, 0), 0.02);
}

TEST(System, MultiFrameInitialisationInRealtimeModeWaitsForTheInitialGraph) {
  // The caller's thread waits once for the mapping thread to optimise the initial graph, then
  // tracks against its keyframes (a wrong wait would deadlock or track against unoptimised poses).
  const std::string folder = test::generated_sequence("office", "loop", kFrames, 11);
  SystemConfig config = test::test_config();
  config.slam.init.mode = "multi";
  SystemRun r = run_system(folder, config, RunMode::kRealtime, 30);
  EXPECT_EQ(r.system->initialisation(), "multi");
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(r.system->records()[i].initial) << i;
  EXPECT_EQ(r.system->lost(), 0);
  const RunEvaluation ev = evaluate_run(*r.seq, *r.pipeline, *r.system, EvalOptions());
  EXPECT_LT(ev.ate_sim3_rmse_m, 0.02);
}

TEST(System, AFirstFrameTheNextCannotBeTrackedAgainstStartsAMultiFrameInitialisation) {
  // The first image is garbage (noise, as a camera driver's garbled first frame): nothing after it
  // can be tracked against the single-frame start. (A first image of another room is no test of
  // this: tracking against it "converges" with 83 % inliers and the next keyframe heals the map.)
  const auto seq = open_sequence(test::generated_sequence("office", "loop", kFrames, 11), IoOptions());
  ImageRgb8 noise(320, 240);
  std::uint32_t state = 12345;
  for (int y = 0; y < noise.height(); ++y)
    for (int x = 0; x < noise.width(); ++x) {
      state = state * 1664525u + 1013904223u;  // a fixed LCG: the same image every run
      const auto v = std::uint8_t(state >> 24);
      noise(x, y) = Rgb8{v, v, v};
    }
  auto transform = [&](int i) -> std::optional<std::pair<int, ImageRgb8>> {
    if (i == 0) return std::make_pair(0, noise);
    return std::nullopt;
  };
  SystemConfig single = test::test_config();
  single.slam.init.mode = "single";
  auto a = feed(*seq, 30, transform, single);
  EXPECT_EQ(a->initialisation(), "single");
  EXPECT_GE(a->lost(), 25);  // without the fallback the run is lost

  SystemConfig automatic = test::test_config();
  ASSERT_EQ(automatic.slam.init.mode, "auto");  // the default
  auto b = feed(*seq, 30, transform, automatic);
  EXPECT_EQ(b->initialisation(), "multi");
  EXPECT_EQ(b->initial_keyframes(), 4);
  const auto& rec = b->records();
  // Frames 1 and 2 are lost against the first keyframe; frame 2 starts the initial graph.
  EXPECT_TRUE(rec[1].lost);
  EXPECT_TRUE(rec[2].initial && rec[2].new_keyframe);
  for (int i = 2; i < 30; ++i) EXPECT_FALSE(rec[i].lost) << i;
  EXPECT_EQ(b->lost(), 1);
  // The frames after the start are mapped consistently (the noise frame left out).
  EXPECT_LT(ate_from(*b, *seq, 2), 0.02);
}

}  // namespace
}  // namespace df
