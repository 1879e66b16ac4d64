// Global loop closure and appearance relocalisation in the whole system (issue 12) on generated
// sequences: a revisit closes a global loop and lowers the trajectory error, a path without a
// revisit accepts no loop, and a kidnapped camera (a run of black frames, then a jump cut to an
// earlier place outside the active window) relocalises within five frames, back on the map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>

#include "eval/alignment.h"
#include "io/open_sequence.h"
#include "slam/keyframe_places.h"
#include "slam/loop_closer.h"
#include "slam/run_evaluation.h"
#include "slam/sequence_runner.h"
#include "slam_test_data.h"

namespace df {
namespace {

struct LoopRun {
  std::unique_ptr<Sequence> seq;
  std::unique_ptr<FramePipeline> pipeline;
  std::unique_ptr<System> system;
};

/// Feeds `n` frames through an offline system; frame i shows the image of sequence frame
/// source(i) (nullopt: a black frame), with timestamp 0.1·i.
LoopRun feed(const std::string& folder, const SystemConfig& config, int n, const std::function<std::optional<int>(int)>& source) {
  LoopRun r;
  r.seq = open_sequence(folder, IoOptions());
  r.system = std::make_unique<System>(config, test::shipped_network(), RunMode::kOffline);
  r.pipeline = std::make_unique<FramePipeline>(r.seq->calibration().colour, r.system->camera(), r.system->frame_levels());
  const ImageRgb8 first = r.seq->load(0).colour;
  const ImageRgb8 black(first.width(), first.height(), Rgb8{0, 0, 0});
  for (int i = 0; i < n; ++i) {
    const std::optional<int> s = source(i);
    r.system->add_frame(r.pipeline->process(i, 0.1 * i, s ? r.seq->load(std::size_t(*s)).colour : black, "test"));
  }
  r.system->finish();
  return r;
}

using Source = std::function<std::optional<int>(int)>;

/// RMSE [m] of the tracked frames that `measured` names against the ground truth of the sequence
/// frames they show, after the Sim(3) alignment of those that `aligned` names (ATE when the two
/// are the same).
double ate(const LoopRun& r, const Source& aligned, const Source& measured) {
  const Trajectory t = r.system->trajectory();
  std::vector<Eigen::Vector3d> est, gt;
  std::vector<bool> use;
  std::size_t k = 0;
  for (const FrameRecord& rec : r.system->records()) {
    if (rec.lost) continue;
    const SE3d& T = t[k++].T_wc;
    const std::optional<int> s = aligned(rec.id);
    if (!s) continue;
    est.push_back(T.translation());
    gt.push_back(r.seq->info(std::size_t(*s)).T_wc->translation());
    use.push_back(measured(rec.id).has_value());
  }
  Eigen::Matrix3Xd model(3, est.size()), data(3, gt.size());
  for (std::size_t i = 0; i < est.size(); ++i) {
    model.col(Eigen::Index(i)) = est[i];
    data.col(Eigen::Index(i)) = gt[i];
  }
  const Sim3d a = align_umeyama(model, data);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < est.size(); ++i)
    if (use[i]) {
      sum += (a * est[i] - gt[i]).squaredNorm();
      ++n;
    }
  return std::sqrt(sum / std::max(1, n));
}
double ate(const LoopRun& r, const Source& source) { return ate(r, source, source); }

constexpr int kLoopFrames = 240;
/// Loop closure must cut the ATE of the room loop to below this share of the ATE without it.
constexpr double kAteGain = 0.7;
constexpr int kCut = 100, kBlack = 3, kBack = 10, kAfter = 15;

SystemConfig config(bool loops) {
  SystemConfig c = test::test_config();
  c.slam.loops.enabled = loops;
  c.slam.loops.relocalise_by_appearance = loops;
  return c;
}


/// A room loop: 240 frames around the office looking out at the walls, 2.5× the nominal speed so
/// that the path closes within a short test (frame 239 is back at frame 0's view). Seed 11: the
/// room of seed 2 gives its revisit too few BRISK corners to verify a loop (docs/slam.md, "Results:
/// global loop closure"), which is a known limit, not what this test is about.
std::string room_loop() { return test::generated_sequence("office", "loop", kLoopFrames, 11, 2.5); }

TEST(LoopClosure, ARevisitClosesAGlobalLoopAndLowersTheError) {
  const Source all = [](int i) -> std::optional<int> { return i; };
  const LoopRun off = feed(room_loop(), config(false), kLoopFrames, all);
  const LoopRun on = feed(room_loop(), config(true), kLoopFrames, all);
  const LoopStats& loops = on.system->mapper_stats().global_loops;
  EXPECT_GE(loops.closed, 1);
  for (const LoopRecord& l : loops.loops) {
    // Closed across the start of the path: the new keyframe late, the candidate early.
    EXPECT_GT(l.frame, kLoopFrames / 2) << l.keyframe << " -> " << l.candidate;
    EXPECT_LT(on.system->keyframes()[std::size_t(l.candidate)]->frame().id, kLoopFrames / 4) << l.candidate;
  }
  EXPECT_EQ(off.system->mapper_stats().global_loops.closed, 0);
  const double ate_off = ate(off, all), ate_on = ate(on, all);
  RecordProperty("ate_without_mm", int(1000 * ate_off));
  RecordProperty("ate_with_mm", int(1000 * ate_on));
  EXPECT_LT(ate_on, kAteGain * ate_off) << "without " << ate_off << " m, with " << ate_on << " m";
}

TEST(LoopClosure, TheLoopEdgeWidensWithTheViewsDistance) {
  LoopClosureOptions o;
  o.sigma_per_baseline = 0;
  EXPECT_EQ(loop_sigma_scale(o, 0.5, 2.0), 1.0);  // off: fixed deviations
  o.sigma_per_baseline = 4;
  EXPECT_EQ(loop_sigma_scale(o, 0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(loop_sigma_scale(o, 0.5, 2.0), 2.0);  // a quarter of the depth apart: twice
  EXPECT_DOUBLE_EQ(loop_sigma_scale(o, 1.0, 2.0), 3.0);  // half (the verifier's limit): three times
  EXPECT_DOUBLE_EQ(loop_sigma_scale(o, 0.001, 0.0), 5.0);  // no valid depth: floored at 1 mm
}

TEST(LoopClosure, NoLoopIsAcceptedWithoutARevisit) {
  // The first half of the room loop: the camera turns half way round the room and never sees a
  // place again; the place index still offers candidates (every view shares some words).
  const Source all = [](int i) -> std::optional<int> { return i; };
  const LoopRun r = feed(room_loop(), config(true), kLoopFrames / 2, all);
  const LoopStats& loops = r.system->mapper_stats().global_loops;
  EXPECT_GT(loops.candidates, 0);
  EXPECT_EQ(loops.closed, 0);
  EXPECT_EQ(loops.rejected, loops.candidates);
}

TEST(LoopClosure, AKidnappedCameraRelocalisesWithinFiveFrames) {
  // Frames 0..kCut-1 of the room loop, then kBlack black frames, then a jump cut back to frame
  // kBack (a place left many keyframes ago, outside the active window) and on from there.
  const Source source = [](int i) -> std::optional<int> {
    if (i < kCut) return i;
    if (i < kCut + kBlack) return std::nullopt;
    return kBack + (i - kCut - kBlack);
  };
  const int n = kCut + kBlack + kAfter;
  const LoopRun r = feed(room_loop(), config(true), n, source);
  const auto& rec = r.system->records();
  // The place left was outside the active window when the camera came back to it.
  int keyframe_back = -1;
  for (int i = 0; i <= kBack; ++i) keyframe_back = std::max(keyframe_back, rec[std::size_t(i)].keyframe);
  ASSERT_LT(keyframe_back, rec[std::size_t(kCut - 1)].keyframe - test::test_config().slam.mapping.active_window);
  for (int i = kCut; i < kCut + kBlack; ++i) EXPECT_TRUE(rec[std::size_t(i)].lost) << i;
  int recovered = -1;
  for (int i = kCut + kBlack; i < n; ++i)
    if (!rec[std::size_t(i)].lost) {
      recovered = i;
      break;
    }
  ASSERT_GE(recovered, 0) << "never relocalised";
  EXPECT_LT(recovered - (kCut + kBlack), 5);
  EXPECT_TRUE(rec[std::size_t(recovered)].relocalised);
  EXPECT_NE(rec[std::size_t(recovered)].relocalised_by, Relocalisation::kNone);
  std::printf("kidnapped camera: relocalised %d frames after the cut (frame %d, by %s, keyframe %d)\n",
              recovered - (kCut + kBlack), recovered, to_string(rec[std::size_t(recovered)].relocalised_by),
              rec[std::size_t(recovered)].keyframe);
  for (int i = recovered; i < n; ++i) EXPECT_FALSE(rec[std::size_t(i)].lost) << i;
  // Back on the same map: the error of the frames after the cut, in the alignment of the whole
  // run, within twice that of the frames before it.
  const Source before = [&](int i) { return i < kCut ? source(i) : std::nullopt; };
  const Source after = [&](int i) { return i >= recovered ? source(i) : std::nullopt; };
  const double e_before = ate(r, source, before), e_after = ate(r, source, after);
  EXPECT_LT(e_after, 2 * e_before) << "before " << e_before << " m, after " << e_after << " m";
}

}  // namespace
}  // namespace df
