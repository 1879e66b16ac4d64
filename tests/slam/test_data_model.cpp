// The system's data model: the frame pipeline, keyframes with versioned tracking snapshots
// (consistent under concurrent publishing and tracking), and the graph builder's keys, factor
// bookkeeping and coarse-to-fine schedule.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/image_ops.h"
#include "factors/keyframe.h"
#include "io/open_sequence.h"
#include "factors/geometric_factor.h"
#include "factors/photometric_factor.h"
#include "graph/linear_form_prior_factor.h"
#include "slam/graph_builder.h"
#include "slam/map_keyframe.h"
#include "slam/sfm_experiment.h"
#include "slam/tracking_worker.h"
#include "slam_test_data.h"

namespace df {
namespace {

struct Fixture {
  std::unique_ptr<Sequence> seq;
  std::unique_ptr<FramePipeline> pipeline;
};

Fixture open_fixture() {
  Fixture f;
  f.seq = open_sequence(test::generated_sequence("office", "loop", 90, 11), IoOptions());
  f.pipeline = std::make_unique<FramePipeline>(f.seq->calibration().colour,
                                               test::shipped_network().config().camera(0), 4);
  return f;
}

std::shared_ptr<MapKeyframe> keyframe_of(const Fixture& f, int id, int index) {
  const Frame frame = f.seq->load(std::size_t(index));
  auto sf = f.pipeline->process(index, frame.timestamp, frame.colour, "test");
  const net::DepthNet& net = test::shipped_network();
  const net::Prediction p = net.predict(sf->gray());
  std::vector<ProximityLevel> levels;
  for (const auto& L : p.levels) levels.push_back({L.p0, L.J, L.log_b});
  auto kf = std::make_shared<const Keyframe>(
      make_keyframe(sf->gray(), net.config().camera(0), levels, net.config().avg_depth, net.config().code_size));
  BriskDetector brisk;
  auto mk = std::make_shared<MapKeyframe>(id, sf, kf, p.code.cast<double>(), brisk.detect(sf->gray()));
  mk->publish(*frame.T_wc, mk->predicted_code(), 3);
  return mk;
}

TEST(FramePipeline, RectifiesOntoTheNetworkCamera) {
  const Fixture f = open_fixture();
  const Frame frame = f.seq->load(0);
  const auto sf = f.pipeline->process(7, 1.5, frame.colour, "test");
  EXPECT_EQ(sf->id, 7);
  EXPECT_EQ(sf->timestamp, 1.5);
  ASSERT_EQ(sf->pyramid.size(), 4u);
  EXPECT_EQ(sf->gray().width(), 256);
  EXPECT_EQ(sf->gray().height(), 192);
  EXPECT_EQ(sf->pyramid[3].width(), 32);
  EXPECT_EQ(sf->colour.width(), 256);
}

TEST(FramePipeline, RefusesImagesOfAnotherSize) {
  const Fixture f = open_fixture();
  EXPECT_INPUT_ERROR(f.pipeline->process(0, 0, ImageRgb8(640, 480), "frame_17.png"), "frame_17.png");
}

TEST(FramePipeline, RefusesACalibrationThatCannotCoverTheNetworkView) {
  CameraModel tele;
  tele.pinhole = {2000, 2000, 319.5, 239.5, 640, 480};  // a 18° lens: the network expects ~63°
  EXPECT_INPUT_ERROR(FramePipeline(tele, test::shipped_network().config().camera(0), 4, "calib.yaml"), "calib.yaml");
}

TEST(MapKeyframe, PublishingMakesNewVersionsWithTheirOwnDepth) {
  const Fixture f = open_fixture();
  auto kf = keyframe_of(f, 0, 0);
  const auto s1 = kf->snapshot();
  EXPECT_EQ(s1->version, 1u);
  EXPECT_GT(s1->median_depth, 0.3);
  EXPECT_GT(s1->problem->levels[0].size(), 10000);
  Eigen::VectorXd code = kf->predicted_code();
  code[0] += 1.0;
  kf->publish(s1->T_wk, code, 3);
  const auto s2 = kf->snapshot();
  EXPECT_EQ(s2->version, 2u);
  EXPECT_NE(s2->median_depth, s1->median_depth);
  EXPECT_EQ(s1->version, 1u);  // the old snapshot is untouched for whoever still holds it
  EXPECT_EQ(s1->code, kf->predicted_code());
}

TEST(MapKeyframe, APoseOnlyPublishKeepsTheDepthAndMovesThePose) {
  const Fixture f = open_fixture();
  auto kf = keyframe_of(f, 0, 0);
  const auto s1 = kf->snapshot();
  SE3d::Tangent xi = SE3d::Tangent::Zero();
  xi[2] = 0.03;
  xi[4] = 0.01;
  const SE3d moved = s1->T_wk * SE3d::exp(xi);
  kf->publish_pose(moved);
  const auto s2 = kf->snapshot();
  EXPECT_EQ(s2->version, 2u);
  EXPECT_EQ(s2->T_wk.matrix(), moved.matrix());
  EXPECT_EQ(s2->problem->T_wk.matrix(), moved.matrix());  // the tracker reads the problem's pose
  EXPECT_EQ(s2->code, s1->code);
  EXPECT_EQ(s2->median_depth, s1->median_depth);
  ASSERT_EQ(s2->problem->num_levels(), s1->problem->num_levels());
  for (int l = 0; l < s1->problem->num_levels(); ++l) {
    EXPECT_EQ(s2->problem->levels[l].x, s1->problem->levels[l].x);  // keyframe-camera points: unchanged
    EXPECT_EQ(s2->problem->levels[l].jacobian[5], s1->problem->levels[l].jacobian[5]);
  }
  EXPECT_NE(s1->problem->T_wk.matrix(), moved.matrix());  // the old snapshot is untouched
  // The same as a full rebuild at the new pose and the old code.
  kf->publish(moved, s1->code, 3);
  const auto s3 = kf->snapshot();
  EXPECT_EQ(s3->version, 3u);
  EXPECT_EQ(s3->problem->levels[0].z, s2->problem->levels[0].z);
  EXPECT_EQ(s3->problem->levels[0].intensity, s2->problem->levels[0].intensity);
}

TEST(MapKeyframe, ADeferredRebuildIsDoneWhenTrackingAsksForTheSnapshot) {
  const Fixture f = open_fixture();
  auto kf = keyframe_of(f, 0, 0);
  const auto s1 = kf->snapshot();
  Eigen::VectorXd code = kf->predicted_code();
  code[0] += 1.0;
  kf->defer_rebuild(code, 3);
  EXPECT_TRUE(kf->rebuild_deferred());
  EXPECT_EQ(kf->snapshot(), s1);  // nothing is built yet
  SE3d::Tangent xi = SE3d::Tangent::Zero();
  xi[1] = 0.02;
  const SE3d moved = s1->T_wk * SE3d::exp(xi);
  kf->publish_pose(moved);  // a pose published meanwhile keeps the rebuild waiting
  EXPECT_TRUE(kf->rebuild_deferred());
  const auto s3 = kf->current_snapshot();
  EXPECT_FALSE(kf->rebuild_deferred());
  EXPECT_EQ(s3->version, 3u);
  EXPECT_EQ(s3->code, code);
  EXPECT_EQ(s3->T_wk.matrix(), moved.matrix());
  EXPECT_EQ(kf->snapshot(), s3);
  EXPECT_EQ(kf->current_snapshot(), s3);  // nothing waits: no second build
  // Exactly what an immediate publish at that pose and code builds.
  kf->publish(moved, code, 3);
  const auto s4 = kf->snapshot();
  EXPECT_EQ(s4->median_depth, s3->median_depth);
  EXPECT_EQ(s4->problem->levels[0].z, s3->problem->levels[0].z);
  // A publish supersedes a deferred code: the newer build wins.
  Eigen::VectorXd older = code;
  older[1] -= 0.5;
  kf->defer_rebuild(older, 3);
  kf->publish(moved, code, 3);
  EXPECT_FALSE(kf->rebuild_deferred());
  EXPECT_EQ(kf->current_snapshot()->code, code);
}

TEST(MapKeyframe, SnapshotsStayConsistentUnderConcurrentPublishing) {
  const Fixture f = open_fixture();
  auto kf = keyframe_of(f, 0, 0);
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    for (int k = 1; k <= 20; ++k) {
      SE3d::Tangent xi = SE3d::Tangent::Zero();
      xi[0] = 0.01 * k;
      Eigen::VectorXd code = kf->predicted_code();
      code[1] += 0.05 * k;
      kf->publish(SE3d::exp(xi), code, 3);
    }
    done = true;
  });
  std::uint64_t last = 0;
  int reads = 0;
  while (!done || reads < 5) {
    const auto s = kf->snapshot();
    ASSERT_GE(s->version, last);
    last = s->version;
    // The problem was built at the snapshot's own pose and code.
    EXPECT_EQ((s->problem->T_wk.translation() - s->T_wk.translation()).norm(), 0.0);
    if (s->version > 1) {
      EXPECT_NEAR(s->T_wk.translation().x(), 0.01 * double(s->version - 1), 1e-12);
    }
    ++reads;
  }
  publisher.join();
  EXPECT_EQ(kf->snapshot()->version, 21u);
}

TEST(TrackingWorker, TracksABatchAsTheCallersTrackerWouldWhileTheCallerGoesOn) {
  const Fixture f = open_fixture();
  auto kf = keyframe_of(f, 0, 0);
  const auto snap = kf->snapshot();
  std::vector<TrackingJob> jobs;
  for (int index : {2, 4, 6}) {
    const Frame frame = f.seq->load(std::size_t(index));
    jobs.push_back({f.pipeline->process(index, frame.timestamp, frame.colour, "test"), snap, snap->T_wk});
  }
  TrackingWorker worker{TrackerOptions()};
  EXPECT_FALSE(worker.busy());
  EXPECT_TRUE(worker.wait().empty());  // nothing started
  worker.start(jobs);
  EXPECT_TRUE(worker.busy());
  EXPECT_THROW(worker.start(jobs), std::logic_error);  // one batch at a time
  // This thread tracks the same jobs meanwhile, with a tracker of its own.
  Tracker mine{TrackerOptions()};
  std::vector<TrackResult> expected;
  for (const TrackingJob& j : jobs) expected.push_back(mine.track(*j.snapshot->problem, j.frame->pyramid, j.T_wc_init));
  const std::vector<TrackingOutcome> out = worker.wait();
  EXPECT_FALSE(worker.busy());
  ASSERT_EQ(out.size(), jobs.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_FALSE(out[k].result.lost) << k;
    EXPECT_EQ(out[k].result.T_wc.matrix(), expected[k].T_wc.matrix()) << k;
    EXPECT_EQ(out[k].result.inlier_ratio, expected[k].inlier_ratio) << k;
    EXPECT_GT(out[k].ms, 0.0) << k;
  }
  // The next batch.
  worker.start({jobs[1]});
  EXPECT_EQ(worker.wait().at(0).result.T_wc.matrix(), expected[1].T_wc.matrix());
}

/// Solver options of one iteration per update (the builder tests look at the graph, not the optimum).
GraphOptions one_iteration() {
  GraphOptions go;
  go.max_iterations_per_update = 1;
  return go;
}

/// Keyframes a and b added to `builder` and connected, the change solved and committed.
void add_connected_pair(GraphBuilder& builder, IncrementalSolver& solver, const std::shared_ptr<MapKeyframe>& a,
                        const std::shared_ptr<MapKeyframe>& b) {
  GraphBuilder::Change c;
  builder.add_keyframe(*a, a->snapshot()->T_wk, c);
  builder.add_keyframe(*b, b->snapshot()->T_wk, c);
  builder.connect(a, b, false, c);
  builder.commit(c, solver.update(c.factors, c.values, c.remove));
}

TEST(GraphBuilder, KeysFactorsAndTheCoarseToFineSchedule) {
  const Fixture f = open_fixture();
  auto a = keyframe_of(f, 0, 0), b = keyframe_of(f, 1, 6);
  MappingOptions mo;
  mo.coarsest_level = 2;
  mo.steps_per_level = 1;
  GraphBuilder builder(mo, FactorOptions(), FeatureOptions(), parse_factor_set("pho+rep"), 3);
  GraphOptions go;
  go.max_iterations_per_update = 1;
  IncrementalSolver solver(go);

  GraphBuilder::Change c;
  builder.add_keyframe(*a, a->snapshot()->T_wk, c);
  builder.add_keyframe(*b, b->snapshot()->T_wk, c);
  const int matches = builder.connect(a, b, false, c);
  EXPECT_GT(matches, 10);
  // Code priors ×2, the gauge's pose and scale priors, photometric ×2 and reprojection ×2.
  EXPECT_EQ(c.factors.size(), 8u);
  EXPECT_TRUE(c.values.contains(Key::keyframe_pose(1)));
  EXPECT_TRUE(c.values.contains(Key::keyframe_code(1)));
  UpdateStats s = solver.update(c.factors, c.values, c.remove);
  builder.commit(c, s);
  EXPECT_TRUE(builder.connected(0, 1));
  EXPECT_TRUE(builder.connected(1, 0));
  EXPECT_EQ(builder.pairs_in_schedule(), 1);
  GraphBuilder::Change again;
  EXPECT_EQ(builder.connect(b, a, false, again), 0);  // already connected: nothing added
  EXPECT_TRUE(again.empty());

  // Two steps take the pair from level 2 to level 0; each swaps its two photometric factors.
  for (int step = 0; step < 2; ++step) {
    GraphBuilder::Change next;
    builder.advance_schedule(next);
    EXPECT_EQ(next.remove.size(), 2u);
    EXPECT_EQ(next.factors.size(), 2u);
    const auto* pho = dynamic_cast<const PhotometricFactor*>(next.factors[0].get());
    ASSERT_NE(pho, nullptr);
    EXPECT_EQ(pho->level(), 1 - step);
    for (FactorId id : next.remove) EXPECT_NO_THROW(solver.factor(id));
    s = solver.update(next.factors, next.values, next.remove);
    builder.commit(next, s);
    EXPECT_EQ(solver.num_factors(), 8u);
  }
  EXPECT_EQ(builder.pairs_in_schedule(), 0);
  GraphBuilder::Change none;
  builder.advance_schedule(none);
  EXPECT_TRUE(none.empty());
  const auto edges = builder.edges();
  EXPECT_EQ(edges.size(), 2u);  // photometric and reprojection between 0 and 1
}

TEST(GraphBuilder, TheFirstKeyframeAloneHoldsTheGaugeIncludingTheScale) {
  const Fixture f = open_fixture();
  auto a = keyframe_of(f, 0, 0), b = keyframe_of(f, 1, 6);
  for (const double scale_sigma : {0.0, 0.003}) {
    FactorOptions fo;
    fo.code_prior.scale_sigma = scale_sigma;
    GraphBuilder builder(MappingOptions(), fo, FeatureOptions(), parse_factor_set("pho"), 3);
    GraphBuilder::Change first, second;
    builder.add_keyframe(*a, a->snapshot()->T_wk, first);
    builder.add_keyframe(*b, b->snapshot()->T_wk, second);
    // The first: its code prior, the pose prior and (scale_sigma > 0) the scale prior; the second: its code prior.
    ASSERT_EQ(first.factors.size(), scale_sigma > 0 ? 3u : 2u) << scale_sigma;
    EXPECT_EQ(second.factors.size(), 1u);
    if (scale_sigma == 0) continue;
    const auto* scale = dynamic_cast<const LinearFormPriorFactor*>(first.factors[2].get());
    ASSERT_NE(scale, nullptr);
    EXPECT_EQ(scale->keys(), std::vector<Key>{Key::keyframe_code(0)});
    // Zero at the predicted code, where the code variable starts.
    EXPECT_LT(scale->error(first.values), 1e-6);
  }
}

TEST(GraphBuilder, TheScheduleStopsAtTheFinestLevel) {
  const Fixture f = open_fixture();
  auto a = keyframe_of(f, 0, 0), b = keyframe_of(f, 1, 6);
  MappingOptions mo;
  mo.coarsest_level = 2;
  mo.finest_level = 1;
  GraphBuilder builder(mo, FactorOptions(), FeatureOptions(), parse_factor_set("pho"), 3);
  IncrementalSolver solver(one_iteration());
  add_connected_pair(builder, solver, a, b);
  EXPECT_EQ(builder.pairs_in_schedule(), 1);
  GraphBuilder::Change next;
  builder.advance_schedule(next);
  ASSERT_EQ(next.factors.size(), 2u);
  EXPECT_EQ(dynamic_cast<const PhotometricFactor&>(*next.factors[0]).level(), 1);
  builder.commit(next, solver.update(next.factors, next.values, next.remove));
  EXPECT_EQ(builder.pairs_in_schedule(), 0);
  GraphBuilder::Change none;
  builder.advance_schedule(none);
  EXPECT_TRUE(none.empty()) << "level 1 is the finest: the pair stays there";

  mo.finest_level = 3;  // finer than the coarsest level is a contradiction
  EXPECT_THROW(GraphBuilder(mo, FactorOptions(), FeatureOptions(), parse_factor_set("pho"), 3), UsageError);
}

TEST(GraphBuilder, MaskingOcclusionsMasksTheFinerFactorsAtTheEstimate) {
  const Fixture f = open_fixture();
  auto a = keyframe_of(f, 0, 0), b = keyframe_of(f, 1, 6);
  MappingOptions mo;
  mo.coarsest_level = 1;
  FactorOptions fo;
  fo.photometric.mask_occlusions = true;
  fo.photometric.occlusion_tolerance = 0.01;  // tight, so that the predicted depths leave some pixels out
  GraphBuilder builder(mo, fo, FeatureOptions(), parse_factor_set("pho"), 3);
  EXPECT_TRUE(builder.masks_occlusions());
  IncrementalSolver solver(one_iteration());
  add_connected_pair(builder, solver, a, b);
  // Moving a level finer needs the estimate, and masks both directions at it.
  GraphBuilder::Change without;
  EXPECT_THROW(builder.advance_schedule(without), std::invalid_argument);
  GraphBuilder::Change next;
  const Values estimate = solver.estimate();
  builder.advance_schedule(next, &estimate);
  ASSERT_EQ(next.factors.size(), 2u);
  // Factor k is i → j with (i, j) = (a, b), then (b, a).
  const std::shared_ptr<MapKeyframe> ends[2][2] = {{a, b}, {b, a}};
  for (int k = 0; k < 2; ++k) {
    const auto* pho = dynamic_cast<const PhotometricFactor*>(next.factors[k].get());
    ASSERT_NE(pho, nullptr);
    EXPECT_EQ(pho->level(), 0);
    EXPECT_GT(pho->occluded_pixels(), 0);
    // The same mask as the factor's own step at that estimate.
    const auto& [i, j] = ends[k];
    const PhotometricFactor unmasked(i->pose_key(), i->code_key(), j->pose_key(), i->network(), j->network(), 0,
                                     fo.photometric);
    EXPECT_EQ(unmasked.without_occluded(estimate, estimate.vector(j->code_key()))->valid_pixels(estimate),
              pho->valid_pixels(estimate));
  }
}

TEST(GraphBuilder, ResamplingReplacesGeometricFactorsEachStep) {
  const Fixture f = open_fixture();
  auto a = keyframe_of(f, 0, 0), b = keyframe_of(f, 1, 6);
  MappingOptions mo;
  mo.coarsest_level = 0;  // no photometric schedule: only the resampling changes the graph
  FactorOptions fo;
  fo.geometric.resample = true;
  GraphBuilder builder(mo, fo, FeatureOptions(), parse_factor_set("pho+geo"), 3);
  IncrementalSolver solver(one_iteration());
  add_connected_pair(builder, solver, a, b);
  const std::size_t factors = solver.num_factors();
  std::vector<int> previous;
  for (std::uint64_t step = 1; step <= 2; ++step) {
    GraphBuilder::Change next;
    builder.advance_schedule(next);
    ASSERT_EQ(next.remove.size(), 2u);
    ASSERT_EQ(next.factors.size(), 2u);
    const auto* geo = dynamic_cast<const GeometricFactor*>(next.factors[0].get());
    ASSERT_NE(geo, nullptr);
    EXPECT_EQ(geo->epoch(), step);
    EXPECT_NE(geo->sample(), previous);
    previous = geo->sample();
    for (FactorId id : next.remove) EXPECT_NE(dynamic_cast<const GeometricFactor*>(&solver.factor(id)), nullptr);
    builder.commit(next, solver.update(next.factors, next.values, next.remove));
    EXPECT_EQ(solver.num_factors(), factors);
  }
  // Without resampling the same graph stays as it is.
  GraphBuilder fixed(mo, FactorOptions(), FeatureOptions(), parse_factor_set("pho+geo"), 3);
  GraphBuilder::Change d;
  fixed.connect(a, b, false, d);
  GraphBuilder::Change none;
  fixed.advance_schedule(none);
  EXPECT_TRUE(none.empty());
}

TEST(GraphBuilder, OneWayFramesAndFactorSets) {
  EXPECT_THROW(parse_factor_set("rep"), UsageError);  // the system always needs the photometric factor
  EXPECT_EQ(parse_factor_set("all"), kSfmPhotometric | kSfmReprojection | kSfmGeometric);
  MappingOptions bad;
  bad.coarsest_level = 3;
  EXPECT_THROW(GraphBuilder(bad, FactorOptions(), FeatureOptions(), kSfmPhotometric, 3), UsageError);

  const Fixture f = open_fixture();
  auto a = keyframe_of(f, 0, 0);
  GraphBuilder builder(MappingOptions(), FactorOptions(), FeatureOptions(), kSfmPhotometric, 3);
  GraphBuilder::Change c;
  builder.add_keyframe(*a, a->snapshot()->T_wk, c);
  const Frame frame = f.seq->load(2);
  auto sf = f.pipeline->process(2, frame.timestamp, frame.colour, "test");
  auto images = std::make_shared<const Keyframe>(make_keyframe(sf->gray(), a->network()->level(0).camera, {},
                                                               a->network()->avg_depth(), a->network()->code_size(), 3));
  builder.add_one_way_frame(2, images, *frame.T_wc, a, c);
  EXPECT_TRUE(c.values.contains(Key::frame_pose(2)));
  EXPECT_EQ(builder.edges().size(), 1u);
  EXPECT_EQ(builder.edges()[0].kind, EdgeKind::kOneWay);
  builder.forget_one_way_frame(2);
  EXPECT_TRUE(builder.edges().empty());
}

}  // namespace
}  // namespace df
