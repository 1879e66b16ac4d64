// Budget (DESIGN.md section 7): network forward + exact Jacobian at 256×192, code size 32,
// ≤ 30 ms on 2 cores. Uses the shipped weights when present (timing does not depend on the
// weights, only on the architecture), else a fresh network of the default architecture.
//   build-net/bench/bench_net --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "net/depth_net.h"

namespace {
df::net::DepthNet make_net(int threads) {
  df::net::NetOptions o;
  o.threads = threads;
  if (std::filesystem::exists(df::net::default_model_path() + "/weights.pt"))
    return df::net::DepthNet::load(df::net::default_model_path(), o);
  df::net::NetConfig c;
  c.fx = c.fy = 210; c.cx = 127.5; c.cy = 95.5;
  return df::net::DepthNet::create(c, 0, o);
}

void BM_NetPredictWithJacobian(benchmark::State& state) {
  const df::net::DepthNet net = make_net(static_cast<int>(state.range(0)));
  df::ImageF img(net.config().width, net.config().height);
  std::mt19937 r(1);
  std::uniform_real_distribution<float> u(0, 1);
  for (std::size_t k = 0; k < img.size(); ++k) img.data()[k] = u(r);
  net.predict(img);  // warm-up (allocations, oneDNN kernel selection)
  df::net::PredictTiming sum;
  int n = 0;
  for (auto _ : state) {
    df::net::PredictTiming t;
    auto p = net.predict(img, &t);
    benchmark::DoNotOptimize(p.levels[0].J.data());
    sum.features += t.features; sum.code += t.code; sum.p0 += t.p0; sum.jacobian += t.jacobian; sum.upsample += t.upsample; sum.copy += t.copy;
    ++n;
  }
  state.counters["features_ms"] = sum.features / n;
  state.counters["code_ms"] = sum.code / n;
  state.counters["p0_ms"] = sum.p0 / n;
  state.counters["jacobian_ms"] = sum.jacobian / n;
  state.counters["upsample_ms"] = sum.upsample / n;
  state.counters["copy_ms"] = sum.copy / n;
}
BENCHMARK(BM_NetPredictWithJacobian)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
}  // namespace
