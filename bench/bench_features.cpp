// Sparse features at the network resolution (DESIGN.md section 7: BRISK detect + describe + match,
// one pair, ≤ 10 ms), on a procedurally textured pair: the benchmark links df::features alone, so it
// cannot read the TUM clip (df::io) or render with df::synth. The rectangle count sets the corner
// density; at 400 the pair's keypoint, match and inlier counts (300, ~120, ~95) are close to those
// of TUM fr1/xyz frames 0 and 20 (300, 70, 65); docs/features.md has timings of both.
//   build/bench/bench_features --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "features/geometric_verification.h"
#include "features/keypoints.h"
#include "features/matcher.h"
#include "features/pair_matching.h"

namespace df {
namespace {

struct BenchPair {
  ImageF image_i, image_j;
  PinholeCamera camera{210, 210, 127.5, 95.5, 256, 192};
};

/// Overlapping random grey rectangles with fine noise (corners everywhere, like a cluttered desk),
/// on a back wall 3 m away and a slanted panel 1.2–2 m away, seen from two poses 10 cm apart.
BenchPair make_pair() {
  constexpr int kTex = 512;         // texels per side, 1 texel = 5 mm
  constexpr int kRectangles = 400;  // sets the corner density (see the file comment)
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> tex(kTex * kTex, 0.5f);
  for (int r = 0; r < kRectangles; ++r) {
    const int w = 4 + static_cast<int>(u(rng) * 40), h = 4 + static_cast<int>(u(rng) * 40);
    const int x0 = static_cast<int>(u(rng) * kTex), y0 = static_cast<int>(u(rng) * kTex);
    const float v = 0.1f + 0.8f * u(rng);
    for (int y = y0; y < std::min(kTex, y0 + h); ++y)
      for (int x = x0; x < std::min(kTex, x0 + w); ++x) tex[static_cast<std::size_t>(y * kTex + x)] = v;
  }
  for (float& t : tex) t += 0.03f * (u(rng) - 0.5f);
  const auto texture = [&](double s, double t) {  // s, t in metres, wrapped
    const int x = ((static_cast<int>(std::floor(s / 0.005)) % kTex) + kTex) % kTex;
    const int y = ((static_cast<int>(std::floor(t / 0.005)) % kTex) + kTex) % kTex;
    return tex[static_cast<std::size_t>(y * kTex + x)];
  };
  BenchPair p;
  const auto render = [&](const Eigen::Isometry3d& T_wc) {
    ImageF img(p.camera.width, p.camera.height);
    const Eigen::Vector3d c = T_wc.translation();
    const Eigen::Vector3d n_panel = Eigen::Vector3d(0.5, 0, -1).normalized();  // panel through (0, 0, 1.6)
    for (int v = 0; v < img.height(); ++v)
      for (int x = 0; x < img.width(); ++x) {
        float sum = 0;
        for (int k = 0; k < 4; ++k) {  // 2×2 supersampling
          const Eigen::Vector2d px(x - 0.25 + 0.5 * (k % 2), v - 0.25 + 0.5 * (k / 2));
          const Eigen::Vector3d ray = T_wc.linear() * p.camera.unproject_ray(px);
          double best = (3.0 - c.z()) / ray.z();  // wall z = 3
          Eigen::Vector3d X = c + best * ray;
          float value = texture(X.x(), X.y());
          const double s = n_panel.dot(Eigen::Vector3d(0, 0, 1.6) - c) / n_panel.dot(ray);
          const Eigen::Vector3d Y = c + s * ray;
          if (s > 0 && s < best && std::abs(Y.x()) < 0.5 && std::abs(Y.y()) < 0.35) {
            best = s;
            value = texture(Y.x() * 1.3 + 0.7, Y.y() * 1.3 + 0.3);
          }
          sum += value;
        }
        img(x, v) = sum / 4;
      }
    return img;
  };
  Eigen::Isometry3d T_wi = Eigen::Isometry3d::Identity(), T_wj = Eigen::Isometry3d::Identity();
  T_wj.linear() = Eigen::AngleAxisd(0.04, Eigen::Vector3d(0.3, 1, 0.1).normalized()).toRotationMatrix();
  T_wj.translation() = Eigen::Vector3d(0.10, -0.02, 0.05);
  p.image_i = render(T_wi);
  p.image_j = render(T_wj);
  return p;
}

const BenchPair& bench_pair() {
  static const BenchPair p = make_pair();
  return p;
}

struct Prepared {
  FrameFeatures fi, fj;
  std::vector<Match> matches;
};
const Prepared& prepared() {
  static const Prepared p = [] {
    Prepared r;
    BriskDetector d;
    r.fi = d.detect(bench_pair().image_i);
    r.fj = d.detect(bench_pair().image_j);
    r.matches = match_descriptors(r.fi.descriptors, r.fj.descriptors, MatcherOptions());
    return r;
  }();
  return p;
}

void BM_DetectDescribe(benchmark::State& state) {
  const ImageF& img = bench_pair().image_i;
  BriskDetector detector;
  int n = 0;
  for (auto _ : state) {
    const FrameFeatures f = detector.detect(img);
    n = f.size();
    benchmark::DoNotOptimize(f.keypoints.data());
  }
  state.counters["keypoints"] = n;
}
BENCHMARK(BM_DetectDescribe)->Unit(benchmark::kMillisecond);

void BM_MatchOwnPopcount(benchmark::State& state) {
  const Prepared& p = prepared();
  const MatcherOptions o;
  std::size_t n = 0;
  for (auto _ : state) {
    const std::vector<Match> m = match_descriptors(p.fi.descriptors, p.fj.descriptors, o);
    n = m.size();
    benchmark::DoNotOptimize(m.data());
  }
  state.counters["matches"] = static_cast<double>(n);
  state.counters["descriptors"] = p.fi.size();
}
BENCHMARK(BM_MatchOwnPopcount)->Unit(benchmark::kMillisecond);

void BM_MatchOpenCvBf(benchmark::State& state) {
  const Prepared& p = prepared();
  const MatcherOptions o;
  std::size_t n = 0;
  for (auto _ : state) {
    const std::vector<Match> m = match_descriptors_opencv(p.fi.descriptors, p.fj.descriptors, o);
    n = m.size();
    benchmark::DoNotOptimize(m.data());
  }
  state.counters["matches"] = static_cast<double>(n);
}
BENCHMARK(BM_MatchOpenCvBf)->Unit(benchmark::kMillisecond);

void BM_Ransac(benchmark::State& state) {
  const Prepared& p = prepared();
  VerificationOptions o;
  if (state.range(0) == 1) o.method = "ransac";  // OpenCV's classic RANSAC, for comparison with the default
  state.SetLabel(o.method);
  std::size_t n = 0;
  for (auto _ : state) {
    const TwoViewGeometry g = verify_matches(p.fi.keypoints, p.fj.keypoints, p.matches, bench_pair().camera, o);
    n = g.inliers.size();
    benchmark::DoNotOptimize(g.R_ji.data());
  }
  state.counters["matches"] = static_cast<double>(p.matches.size());
  state.counters["inliers"] = static_cast<double>(n);
}
BENCHMARK(BM_Ransac)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_WholePair(benchmark::State& state) {
  const BenchPair& pair = bench_pair();
  BriskDetector detector;
  const FeatureOptions o;
  PairStats s;
  for (auto _ : state) {
    const PairMatches m = match_pair(pair.image_i, pair.image_j, pair.camera, detector, o);
    s = m.stats;
    benchmark::DoNotOptimize(m.pairs.data());
  }
  state.counters["keypoints_i"] = s.keypoints_i;
  state.counters["matches"] = s.matches;
  state.counters["inliers"] = s.inliers;
}
BENCHMARK(BM_WholePair)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace df
