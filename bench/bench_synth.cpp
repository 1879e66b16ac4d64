// Synthetic rendering throughput (src/synth): the budget is >= 100 frames/s at 256x192 and
// >= 20 frames/s at 640x480 on this 2-core machine. One office scene (default options: 1024²
// textures, baked lighting, 3 edge samples, lens blur and sensor noise) along its loop trajectory.
//   build/bench/bench_synth --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
//   RenderFrame     what a sequence frame costs before PNG encoding: ray casting, shading, edge
//                   anti-aliasing, camera effects (8-bit colour) and exact depth, on 2 threads
//   RenderRadiance  ray casting and shading only
//   EncodeFrame     PNG encoding of one colour and one depth image (the writer's other cost)
//   PrepareScene    textures, tessellation and lighting of one scene
#include <benchmark/benchmark.h>

#include <memory>

#include "io/depth_png.h"
#include "io/image_file.h"
#include "synth/generator.h"

namespace df::synth {
namespace {

constexpr int kThreads = 2;

struct Fixture {
  SynthOptions options;
  std::unique_ptr<SceneRenderer> renderer;
};

SequenceSpec spec_of(int width, int height) {
  SequenceSpec s;
  s.scene = "office";
  s.motion = "loop";
  s.frames = 120;
  s.seed = 7;
  s.size = std::to_string(width) + "x" + std::to_string(height);
  return s;
}

/// The office scene of seed 7; `furniture`: with Debian's sweethome3d-furniture models (the
/// procedural scene when the package is absent).
Fixture& fixture(bool furniture = false) {
  static Fixture* f[2] = {nullptr, nullptr};
  if (!f[furniture]) {
    auto* x = new Fixture;
    if (furniture) x->options.scene.furniture_folder = "auto";
    x->renderer = std::make_unique<SceneRenderer>(build_scene(SceneFamily::kOffice, 7, x->options.scene), x->options);
    f[furniture] = x;
  }
  return *f[furniture];
}

const SequenceRenderSetup& setup(int width, int height, bool furniture = false) {
  static std::unique_ptr<SequenceRenderSetup> s[2][2];
  auto& p = s[furniture][width <= 256 ? 0 : 1];
  if (!p)
    p = std::make_unique<SequenceRenderSetup>(
        setup_sequence(*fixture(furniture).renderer, spec_of(width, height), fixture(furniture).options));
  return *p;
}

void BM_RenderFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const bool furniture = state.range(2) != 0;
  const SequenceRenderSetup& s = setup(w, h, furniture);
  ImageRgb8 colour;
  ImageF depth;
  int i = 0;
  state.SetLabel(furniture ? "real furniture (if installed)" : "procedural");
  for (auto _ : state) {
    render_frame(*fixture(furniture).renderer, s, fixture(furniture).options, i, kThreads, &colour, &depth);
    benchmark::DoNotOptimize(colour.data());
    i = (i + 1) % static_cast<int>(s.trajectory.poses.size());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->Args({256, 192, 0})
    ->Args({640, 480, 0})
    ->Args({256, 192, 1})
    ->Args({640, 480, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderRadiance(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const SequenceRenderSetup& s = setup(w, h);
  RenderedView v;
  int i = 0;
  for (auto _ : state) {
    fixture().renderer->render(s.camera, s.trajectory.poses[static_cast<std::size_t>(i)].T_wc, kThreads, &v);
    benchmark::DoNotOptimize(v.depth.data());
    i = (i + 1) % static_cast<int>(s.trajectory.poses.size());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderRadiance)->Args({256, 192})->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodeFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  ImageRgb8 colour;
  ImageF depth;
  render_frame(*fixture().renderer, setup(w, h), fixture().options, 0, kThreads, &colour, &depth);
  for (auto _ : state) {
    benchmark::DoNotOptimize(encode_png(colour));
    benchmark::DoNotOptimize(encode_depth_png(depth));
  }
}
BENCHMARK(BM_EncodeFrame)->Args({256, 192})->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PrepareScene(benchmark::State& state) {
  SynthOptions o;
  o.scene.texture_size = static_cast<int>(state.range(0));
  if (state.range(1)) o.scene.furniture_folder = "auto";
  const Scene scene = build_scene(SceneFamily::kOffice, 7, o.scene);
  for (auto _ : state) {
    SceneRenderer r(scene, o);
    benchmark::DoNotOptimize(r.lightmap_texels());
  }
}
BENCHMARK(BM_PrepareScene)->Args({512, 0})->Args({1024, 0})->Args({512, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
}  // namespace df::synth
