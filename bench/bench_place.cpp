// Place recognition query time per keyframe (DESIGN.md section 7) at 100 and 1,000 keyframes in
// the database, with the vocabulary tree (branching 10, depth 3: the shipped shape; and depth 4)
// and with hash words (the default 2 tables of 14 bits). The benchmark links df::place alone, so its images are synthetic:
// each keyframe holds 300 BRISK-sized descriptors, noisy copies (20 of 512 bits flipped) of
// "landmark" descriptors of a 30,000-landmark world, consecutive keyframes sharing most landmarks as
// a camera moving through a scene does; the query is a new noisy view of one keyframe's landmarks.
// Random landmarks spread over the words more evenly than real corners do, so inverted lists are
// shorter than on real images: docs/place.md also gives the times `dfslam place-eval` measures.
//   build/bench/bench_place --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "place/hash_vocabulary.h"
#include "place/keyframe_database.h"
#include "place/vocabulary_tree.h"

namespace df {
namespace {

constexpr int kLandmarks = 30000, kPerKeyframe = 300, kFlips = 20;

struct World {
  std::vector<std::vector<std::uint8_t>> landmarks;
  std::mt19937 rng{7};

  World() {
    for (int k = 0; k < kLandmarks; ++k) {
      std::vector<std::uint8_t> d(64);
      for (auto& b : d) b = static_cast<std::uint8_t>(rng() & 0xff);
      landmarks.push_back(std::move(d));
    }
  }
  /// Keyframe i sees landmarks from a window that slides 30 landmarks per keyframe (wrapping).
  Descriptors view(int i) {
    Descriptors d(64);
    for (int k = 0; k < kPerKeyframe; ++k) {
      const int m = (i * 30 + static_cast<int>(rng() % 600)) % kLandmarks;
      std::vector<std::uint8_t> x = landmarks[static_cast<std::size_t>(m)];
      for (int f = 0; f < kFlips; ++f) {
        const unsigned bit = rng() % 512;
        x[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      }
      d.push_back(x.data());
    }
    return d;
  }
};

World& world() {
  static World w;
  return w;
}

std::shared_ptr<const Vocabulary> train_tree(int depth) {
  std::vector<Descriptors> training;
  for (int i = 0; i < 200; ++i) training.push_back(world().view(i * 5));
  VocabularyTreeOptions o;
  o.depth = depth;
  return std::make_shared<VocabularyTree>(VocabularyTree::train(training, o));
}

std::shared_ptr<const Vocabulary> tree() {  // the default shape: 10^3 words
  static const std::shared_ptr<const Vocabulary> v = train_tree(VocabularyTreeOptions().depth);
  return v;
}

std::shared_ptr<const Vocabulary> tree4() {  // 10^4 words
  static const std::shared_ptr<const Vocabulary> v = train_tree(4);
  return v;
}

std::shared_ptr<const Vocabulary> hash() {
  static const std::shared_ptr<const Vocabulary> v = [] {
    std::vector<Descriptors> training;
    for (int i = 0; i < 200; ++i) training.push_back(world().view(i * 5));
    return std::make_shared<HashVocabulary>(HashVocabulary::train(training, HashVocabularyOptions()));
  }();
  return v;
}

void run_query(benchmark::State& state, const std::shared_ptr<const Vocabulary>& v) {
  const int n = static_cast<int>(state.range(0));
  KeyframeDatabase db(v);
  for (int i = 0; i < n; ++i) db.add(i, world().view(i));
  std::vector<Descriptors> queries;
  for (int q = 0; q < 16; ++q) queries.push_back(world().view((q * 37) % n));
  int k = 0, right = 0, total = 0;
  for (auto _ : state) {
    const int q = k++ % 16;
    const auto c = db.query(queries[static_cast<std::size_t>(q)], 5);
    benchmark::DoNotOptimize(c.data());
    right += !c.empty() && std::abs(c[0].keyframe_id - (q * 37) % n) <= 5;  // views ≥ 75% the same landmarks
    ++total;
  }
  state.counters["top1_within_5"] = total ? static_cast<double>(right) / total : 0;
}

void BM_QueryTree(benchmark::State& state) { run_query(state, tree()); }
void BM_QueryTreeDepth4(benchmark::State& state) { run_query(state, tree4()); }
void BM_QueryHash(benchmark::State& state) { run_query(state, hash()); }
BENCHMARK(BM_QueryTree)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QueryTreeDepth4)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QueryHash)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// Words of one 300-feature image (part of every query and add).
void BM_TransformTree(benchmark::State& state) {
  const Descriptors d = world().view(3);
  for (auto _ : state) benchmark::DoNotOptimize(tree()->transform(d, 2).bow.data());
}
void BM_TransformHash(benchmark::State& state) {
  const Descriptors d = world().view(3);
  for (auto _ : state) benchmark::DoNotOptimize(hash()->transform(d, 2).bow.data());
}
BENCHMARK(BM_TransformTree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TransformHash)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace df
