#pragma once
// The whole configuration of the dfslam program: every module's options in one YAML file
// (`dfslam config --dump` prints it with the defaults; `--config FILE` loads one).
#include "core/options.h"
#include "core/pyramid.h"
#include "core/rectifier.h"
#include "eval/eval_options.h"
#include "factors/factor_options.h"
#include "features/feature_options.h"
#include "graph/graph_options.h"
#include "io/io_options.h"
#include "synth/synth_options.h"
#include "track/odometry.h"
#include "net/depth_net.h"
#include "net/trainer.h"
#include "place/place_options.h"
#include "slam/sfm_experiment.h"
#include "slam/slam_options.h"
#include "viz/live_options.h"
#include "viz/viz_options.h"

namespace df::app {

struct Config {
  RectifierOptions camera;
  PyramidOptions pyramid;
  IoOptions io;
  EvalOptions eval;
  GraphOptions graph;
  OdometryOptions track;
  synth::SynthOptions synth;
  net::NetOptions net;
  net::TrainOptions train;
  FeatureOptions features;
  FactorOptions factors;
  SfmOptions sfm;
  SlamOptions slam;
  PlaceOptions place;
  VizOptions viz;
  LiveViewOptions live;

  void visit(OptionsVisitor& v) {
    v.section("camera", camera, "the network camera that input frames are rectified onto");
    v.section("pyramid", pyramid, "image pyramid");
    v.section("io", io, "dataset readers");
    v.section("eval", eval, "trajectory and depth evaluation");
    v.section("graph", graph, "factor-graph back end");
    v.section("synth", synth, "synthetic RGB-D sequence generator (dfslam synth)");
    v.section("track", track, "dense SE3 tracking and frame-to-keyframe odometry (dfslam track)");
    v.section("net", net, "the depth-code network at inference");
    v.section("train", train, "training of the depth-code network (dfslam train)");
    v.section("features", features, "BRISK keypoints, matching and essential-matrix RANSAC");
    v.section("factors", factors, "the keyframe map's factors: photometric, geometric, reprojection, priors");
    v.section("sfm", sfm, "the multi-view code optimisation experiment (dfslam sfm)");
    v.section("slam", slam, "the SLAM system (dfslam run); tracking options come from track.tracker");
    v.section("viz", viz, "the report page and its plots (dfslam report, view, demo)");
    v.section("live", live, "the live viewer (dfslam run --view)");
    v.section("place", place, "place recognition: vocabulary, keyframe database (dfslam run's loops; dfslam vocab and place-eval take flags)");
  }
};

}  // namespace df::app
