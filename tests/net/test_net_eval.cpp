// Tests of `dfslam net eval`'s scores: metric and median-scaled absrel / pc110 and the median
// scale factor, on depth maps whose errors are known, and on a (random) network end to end.
#include <gtest/gtest.h>

#include <cmath>

#include "net/depth_net.h"
#include "net/net_eval.h"

namespace df::net {
namespace {

/// A ramp of depths 1..3 m with a hole (no ground truth) in the first row.
ImageF ramp(int w, int h) {
  ImageF d(w, h, 0.f);
  for (int y = 1; y < h; ++y)
    for (int x = 0; x < w; ++x) d(x, y) = 1.0f + 2.0f * static_cast<float>(x) / (w - 1);
  return d;
}

ImageF scaled(const ImageF& d, float s) {
  ImageF out = d;
  for (std::size_t k = 0; k < out.size(); ++k) out.data()[k] *= s;
  return out;
}

TEST(NetEval, MedianScalingRemovesAGlobalScaleError) {
  const ImageF truth = ramp(40, 30);
  NetEvalAccumulator acc{EvalOptions{}};
  // The prediction is right in shape but 1.4x too far; the best code is exact.
  ASSERT_TRUE(acc.add(truth, scaled(truth, 1.4f), truth));
  const NetEvalResult r = acc.finish();
  EXPECT_EQ(r.frames, 1);
  EXPECT_NEAR(r.prediction.absrel, 0.4, 1e-5);
  EXPECT_NEAR(r.prediction.pc110, 0.0, 1e-9);
  EXPECT_NEAR(r.prediction.scale, 1.0, 1e-9);
  EXPECT_NEAR(r.prediction_median.absrel, 0.0, 1e-5);
  EXPECT_NEAR(r.prediction_median.pc110, 1.0, 1e-9);
  EXPECT_NEAR(r.prediction_median.scale, 1 / 1.4, 1e-5);
  EXPECT_NEAR(r.code.absrel, 0.0, 1e-6);
  EXPECT_NEAR(r.code_median.scale, 1.0, 1e-6);
  // A constant map knows only the median: depths 1..3 m, median 2 m, mean |2/d - 1| > 0.2.
  EXPECT_GT(r.constant_median.absrel, 0.2);
  EXPECT_LT(r.constant_median.absrel, 0.5);
  NetEvalAccumulator flat{EvalOptions{}};
  ASSERT_TRUE(flat.add(truth, ImageF(40, 30, 2.5f), truth));
  EXPECT_NEAR(flat.finish().prediction_median.absrel, r.constant_median.absrel, 1e-6);
}

TEST(NetEval, MedianScalingKeepsShapeErrorsAndMeansPerImage) {
  const ImageF truth = ramp(40, 30);
  // Shape error: the right half 20 % too near, at scale 1 (median of the estimate moves a little).
  ImageF bent = truth;
  for (int y = 0; y < bent.height(); ++y)
    for (int x = 20; x < bent.width(); ++x) bent(x, y) *= 0.8f;
  NetEvalAccumulator acc{EvalOptions{}};
  ASSERT_TRUE(acc.add(truth, bent, truth));
  ASSERT_TRUE(acc.add(truth, scaled(truth, 0.5f), truth));
  EXPECT_FALSE(acc.add(truth, ImageF(40, 30, 0.f), truth));  // nothing to evaluate: not counted
  const NetEvalResult r = acc.finish();
  EXPECT_EQ(r.frames, 2);
  EXPECT_NEAR(r.prediction.absrel, 0.5 * (0.1 + 0.5), 1e-5);
  // No scale makes the bent map right: its median-scaled absrel stays near 0.1.
  EXPECT_GT(r.prediction_median.absrel, 0.5 * 0.05);
  EXPECT_LT(r.prediction_median.absrel, 0.5 * 0.15);
  EXPECT_GT(r.prediction_median.scale, 0.5 * (1.0 + 2.0) - 0.3);  // mean of ~1.1 and 2
}

TEST(NetEval, EvaluatesANetworkOnFrames) {
  NetConfig c;
  c.fx = c.fy = 210; c.cx = 127.5; c.cy = 95.5;
  const DepthNet net = DepthNet::create(c, 5);
  TrainingFrame f;
  f.gray = ImageF(c.width, c.height, 0.5f);
  f.proximity = ImageF(c.width, c.height, 0.f);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      f.gray(x, y) = 0.5f + 0.3f * std::sin(0.2f * x) * std::cos(0.15f * y);
      f.proximity(x, y) = static_cast<float>(c.to_proximity(1.5 + x / 128.0));
    }
  const NetEvalResult r = evaluate_net(net, {f}, EvalOptions{});
  ASSERT_EQ(r.frames, 1);
  // The best code fits the true depth at least as well as the untrained prediction does.
  EXPECT_LE(r.code.absrel, r.prediction.absrel + 1e-6);
  EXPECT_GT(r.prediction_median.scale, 0);
  EXPECT_TRUE(std::isfinite(r.prediction_median.absrel));
}

}  // namespace
}  // namespace df::net
