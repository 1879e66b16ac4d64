// Factor linearisation budgets (DESIGN.md section 7): the photometric factor at level 0 of a
// 256×192 keyframe (49k pixels, code size 32) in ≤ 5 ms on 2 threads; also levels 1 and 2, one and
// two threads, the sparse geometric factor with its default sample count and the reprojection factor
// with 200 matches. Data: smooth random images and a smooth random proximity model P0 + J·c (no
// network needed), frame j 2 cm and ~1° from i, so that nearly every pixel is used.
// Run: build/bench/bench_factors --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Time is wall time (UseRealTime); CPU counts the calling thread only, not OpenMP's workers.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "factors/geometric_factor.h"
#include "factors/keyframe.h"
#include "factors/photometric_factor.h"
#include "factors/reprojection_factor.h"

namespace {

using namespace df;

constexpr int kWidth = 256, kHeight = 192, kLevels = 3, kCode = 32;
constexpr double kAvgDepth = 2.0;

double field(std::mt19937& rng, double x, double y, int waves, double period, std::vector<double>* cache) {
  // Cached random sinusoids: cache holds (kx, ky, phase, amp) per wave.
  if (cache->empty()) {
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < waves; ++k) {
      const double p = period * (1 + u(rng)), a = 2 * M_PI * u(rng);
      cache->insert(cache->end(),
                    {2 * M_PI / p * std::cos(a), 2 * M_PI / p * std::sin(a), 2 * M_PI * u(rng), u(rng) - 0.5});
    }
  }
  double s = 0;
  for (std::size_t k = 0; k < cache->size(); k += 4)
    s += (*cache)[k + 3] * std::sin((*cache)[k] * x + (*cache)[k + 1] * y + (*cache)[k + 2]);
  return s;
}

std::shared_ptr<Keyframe> make_random_keyframe(unsigned seed) {
  std::mt19937 rng(seed);
  const PinholeCamera cam{200, 200, 127.5, 95.5, kWidth, kHeight};
  std::vector<double> tex, dep;
  std::vector<std::vector<double>> cols(kCode);
  ImageF img(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      img(x, y) = float(std::clamp(0.5 + 0.25 * field(rng, x, y, 12, 8, &tex), 0.0, 1.0));
  std::vector<ProximityLevel> depth(kLevels);
  for (int l = 0; l < kLevels; ++l) {
    const PinholeCamera c = cam.at_level(l);
    const double s = std::pow(2.0, l);
    ProximityLevel& pl = depth[l];
    pl.p0 = ImageF(c.width, c.height);
    pl.log_b = ImageF(c.width, c.height, -4.f);
    pl.J.resize(std::size_t(c.width) * c.height * kCode);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        const double d = 2.0 + 0.5 * std::tanh(field(rng, x * s, y * s, 4, 150, &dep));
        pl.p0(x, y) = float(kAvgDepth / (kAvgDepth + d));
        for (int k = 0; k < kCode; ++k)
          pl.J[(std::size_t(y) * c.width + x) * kCode + k] = float(0.005 * field(rng, x * s, y * s, 3, 100, &cols[k]));
      }
  }
  return std::make_shared<Keyframe>(make_keyframe(img, cam, std::move(depth), kAvgDepth, kCode));
}

struct Data {
  std::shared_ptr<Keyframe> i = make_random_keyframe(1), j = make_random_keyframe(2);
  Values values;
  Data() {
    Eigen::Matrix<double, 6, 1> xi;
    xi << 0.02, -0.01, 0.01, 0.01, -0.015, 0.005;
    values.insert(Key::keyframe_pose(0), SE3d());
    values.insert(Key::keyframe_pose(1), SE3d::exp(xi));
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0, 0.5);
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd c(kCode);
      for (int q = 0; q < kCode; ++q) c[q] = n(rng);
      values.insert(Key::keyframe_code(k), c);
    }
  }
};

const Data& data() {
  static const Data d;
  return d;
}

void BM_PhotometricLinearize(benchmark::State& state) {
  const Data& d = data();
  PhotometricOptions o;
  o.threads = int(state.range(1));
  o.min_pixels_per_thread = 1;  // exactly `threads` threads at every level (the default uses 1 below level 0)
  o.pixel_share = state.range(2) / 100.0;
  const PhotometricFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), d.i, d.j,
                            int(state.range(0)), o);
  const int used = f.valid_pixels(d.values);
  for (auto _ : state) benchmark::DoNotOptimize(f.linearize(d.values));
  state.counters["pixels"] = used;
}
BENCHMARK(BM_PhotometricLinearize)
    ->ArgsProduct({{0, 1, 2}, {1, 2}, {100, 35}})
    ->ArgNames({"level", "threads", "pixel_percent"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PhotometricError(benchmark::State& state) {
  const Data& d = data();
  PhotometricOptions o;
  o.threads = int(state.range(0));
  o.min_pixels_per_thread = 1;
  o.pixel_share = state.range(1) / 100.0;
  const PhotometricFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), d.i, d.j, 0, o);
  for (auto _ : state) benchmark::DoNotOptimize(f.error(d.values));
}
BENCHMARK(BM_PhotometricError)
    ->ArgsProduct({{1, 2}, {100, 35}})
    ->ArgNames({"threads", "pixel_percent"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_GeometricLinearize(benchmark::State& state) {
  const Data& d = data();
  const GeometricOptions o;  // default sample count
  const GeometricFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), Key::keyframe_code(1),
                          d.i, d.j, 0, o);
  for (auto _ : state) benchmark::DoNotOptimize(f.linearize(d.values));
  state.counters["samples"] = o.samples;
}
BENCHMARK(BM_GeometricLinearize)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReprojectionLinearize(benchmark::State& state) {
  const Data& d = data();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(0, kWidth - 1), uy(0, kHeight - 1), n(-1, 1);
  std::vector<Correspondence> matches;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d x(ux(rng), uy(rng));
    matches.push_back({x, x + Eigen::Vector2d(5 + n(rng), -3 + n(rng)), 1.0});
  }
  const ReprojectionFactor f(Key::keyframe_pose(0), Key::keyframe_code(0), Key::keyframe_pose(1), d.i,
                             d.j->level(0).camera, matches);
  for (auto _ : state) benchmark::DoNotOptimize(f.linearize(d.values));
}
BENCHMARK(BM_ReprojectionLinearize)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
