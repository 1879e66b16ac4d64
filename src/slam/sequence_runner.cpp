#include "slam/sequence_runner.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <thread>

#include "core/error.h"

namespace df {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A live source failing this many times in a row has ended.
constexpr int kMaxConsecutiveStreamFailures = 30;

}  // namespace

RunReport run_sequence(Sequence& seq, const FramePipeline& pipeline, System& system, const RunSettings& settings,
                       const std::function<void(const RunProgress&)>& progress) {
  RunReport report;
  const bool indexed = seq.is_indexed();
  const int total = indexed ? int(seq.size()) : 0;
  if (indexed && total == 0) throw InputError(seq.source(), "holds no frames");
  const auto t0 = Clock::now();
  std::optional<double> first_timestamp;
  double previous_timestamp = 0, interval = 1.0 / 30;
  int failures = 0;
  auto last_progress = Clock::now();

  for (int i = indexed ? std::max(0, settings.first_frame) : 0;; ++i) {
    if (settings.stop && settings.stop->load()) {
      report.interrupted = true;
      break;
    }
    if (settings.max_frames > 0 && report.read >= settings.max_frames) break;
    if (indexed && i >= total) break;
    std::optional<Frame> f;
    std::string what = indexed ? seq.info(std::size_t(i)).colour_path : seq.source();
    try {
      if (indexed)
        f = seq.load(std::size_t(i));
      else if (!(f = seq.next()))
        break;
      failures = 0;
    } catch (const InputError& e) {
      ++report.read;
      ++report.skipped;
      report.warnings.push_back(std::string("skipped frame ") + std::to_string(i) + ": " + e.what());
      spdlog::warn("skipped frame {}: {}", i, e.what());
      if (!indexed && ++failures >= kMaxConsecutiveStreamFailures) break;
      continue;
    }
    ++report.read;
    if (settings.realtime) {
      if (!first_timestamp) first_timestamp = f->timestamp;
      if (report.read > 1 && f->timestamp > previous_timestamp) interval = f->timestamp - previous_timestamp;
      previous_timestamp = f->timestamp;
      const double due = f->timestamp - *first_timestamp, now = seconds_since(t0);
      if (now < due) std::this_thread::sleep_for(std::chrono::duration<double>(due - now));
      else if (now > due + interval) {
        ++report.dropped;
        continue;
      }
    }
    const auto tr = Clock::now();
    std::shared_ptr<const SlamFrame> frame;
    try {
      frame = pipeline.process(f->index, f->timestamp, f->colour, what);
    } catch (const InputError& e) {
      ++report.skipped;
      report.warnings.push_back(e.what());
      spdlog::warn("skipped frame {}: {}", i, e.what());
      continue;
    }
    report.rectify_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - tr).count());
    system.add_frame(frame);
    ++report.processed;
    if (progress && (seconds_since(last_progress) > 0.5 || (indexed && i + 1 == total))) {
      last_progress = Clock::now();
      progress({report.read, total, report.processed / std::max(1e-9, seconds_since(t0)),
                int(system.keyframes().size()), system.lost(), report.dropped});
    }
  }
  if (report.processed == 0 && !report.interrupted)
    throw InputError(seq.source(), report.skipped > 0 ? "no frame could be read (" + std::to_string(report.skipped) +
                                                            " skipped; see the warnings above)"
                                                      : "holds no frames");
  system.finish();
  report.wall_s = seconds_since(t0);
  return report;
}

}  // namespace df
