#include "slam/sequence_runner.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/error.h"

namespace df {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A live source failing this many times in a row has ended.
constexpr int kMaxConsecutiveStreamFailures = 30;

/// One frame as read from the source, in source order.
struct SourceFrame {
  enum class Kind { kFrame, kSkipped, kEnd };
  Kind kind = Kind::kEnd;
  int index = 0;               ///< position in the source
  std::optional<Frame> raw;    ///< kFrame: as loaded
  std::string what;            ///< the image path (indexed) or the source
  std::string warning;         ///< kSkipped: why
  std::shared_ptr<const SlamFrame> frame;  ///< prepared (rectified) by prepare()
  double rectify_ms = 0;
};

/// Reads a sequence frame by frame with the runner's rules: from settings.first_frame, at most
/// settings.max_frames, until the end of an indexed sequence or of a stream (or
/// kMaxConsecutiveStreamFailures unreadable frames of a stream in a row). The stop flag is the
/// runner's to check, between frames.
class SourceReader {
 public:
  SourceReader(Sequence& seq, const RunSettings& settings)
      : seq_(seq),
        settings_(settings),
        indexed_(seq.is_indexed()),
        total_(indexed_ ? int(seq.size()) : 0),
        next_(indexed_ ? std::max(0, settings.first_frame) : 0) {}

  SourceFrame next() {
    SourceFrame f;
    if (failures_ >= kMaxConsecutiveStreamFailures) return f;
    if (settings_.max_frames > 0 && read_ >= settings_.max_frames) return f;
    if (indexed_ && next_ >= total_) return f;
    f.index = next_++;
    f.what = indexed_ ? seq_.info(std::size_t(f.index)).colour_path : seq_.source();
    try {
      if (indexed_)
        f.raw = seq_.load_colour(std::size_t(f.index));
      else if (!(f.raw = seq_.next()))
        return SourceFrame{};
      failures_ = 0;
      f.kind = SourceFrame::Kind::kFrame;
    } catch (const InputError& e) {
      f.kind = SourceFrame::Kind::kSkipped;
      f.warning = std::string("skipped frame ") + std::to_string(f.index) + ": " + e.what();
      if (!indexed_) ++failures_;
    }
    ++read_;
    return f;
  }

 private:
  Sequence& seq_;
  const RunSettings& settings_;
  bool indexed_;
  int total_;
  int next_;
  int read_ = 0;
  int failures_ = 0;
};

/// Rectifies a read frame for the system; an image the pipeline refuses makes it skipped.
void prepare(const FramePipeline& pipeline, SourceFrame& f) {
  if (f.kind != SourceFrame::Kind::kFrame) return;
  const auto t0 = Clock::now();
  try {
    f.frame = pipeline.process(f.raw->index, f.raw->timestamp, f.raw->colour, f.what);
  } catch (const InputError& e) {
    f.kind = SourceFrame::Kind::kSkipped;
    f.warning = std::string("skipped frame ") + std::to_string(f.index) + ": " + e.what();
  }
  f.rectify_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Reads and prepares up to `capacity` frames ahead on a thread of its own; take() hands them
/// over in source order. The thread owns the reader and the pipeline's use; an exception other
/// than a skipped frame's is passed on to take()'s caller.
class ReadAhead {
 public:
  ReadAhead(SourceReader& reader, const FramePipeline& pipeline, int capacity)
      : capacity_(std::max(1, capacity)), thread_([this, &reader, &pipeline] { run(reader, pipeline); }) {}
  ~ReadAhead() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  SourceFrame take() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return !ready_.empty() || failure_; });
    if (ready_.empty()) std::rethrow_exception(failure_);
    SourceFrame f = std::move(ready_.front());
    ready_.pop_front();
    cv_.notify_all();
    return f;
  }

 private:
  void run(SourceReader& reader, const FramePipeline& pipeline) {
    try {
      for (;;) {
        {
          std::unique_lock<std::mutex> lock(mutex_);
          cv_.wait(lock, [&] { return quit_ || int(ready_.size()) < capacity_; });
          if (quit_) return;
        }
        SourceFrame f = reader.next();
        prepare(pipeline, f);
        const bool end = f.kind == SourceFrame::Kind::kEnd;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ready_.push_back(std::move(f));
        }
        cv_.notify_all();
        if (end) return;
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      failure_ = std::current_exception();
      cv_.notify_all();
    }
  }

  const int capacity_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<SourceFrame> ready_;
  std::exception_ptr failure_;
  bool quit_ = false;
  std::thread thread_;  ///< last: started once the members above exist
};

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
  auto last_progress = Clock::now();

  SourceReader reader(seq, settings);
  std::optional<ReadAhead> ahead;
  if (!settings.realtime && settings.read_ahead > 0) ahead.emplace(reader, pipeline, settings.read_ahead);
  for (;;) {
    if (settings.stop && settings.stop->load()) {
      report.interrupted = true;
      break;
    }
    SourceFrame f = ahead ? ahead->take() : reader.next();
    if (f.kind == SourceFrame::Kind::kEnd) break;
    ++report.read;
    if (f.kind == SourceFrame::Kind::kFrame && settings.realtime) {
      if (!first_timestamp) first_timestamp = f.raw->timestamp;
      if (report.read > 1 && f.raw->timestamp > previous_timestamp) interval = f.raw->timestamp - previous_timestamp;
      previous_timestamp = f.raw->timestamp;
      const double due = f.raw->timestamp - *first_timestamp, now = seconds_since(t0);
      if (now < due) std::this_thread::sleep_for(std::chrono::duration<double>(due - now));
      else if (now > due + interval) {
        ++report.dropped;
        continue;
      }
    }
    if (!ahead) prepare(pipeline, f);  // after the realtime check: a dropped frame is not rectified
    if (f.kind == SourceFrame::Kind::kSkipped) {
      ++report.skipped;
      report.warnings.push_back(f.warning);
      spdlog::warn("{}", f.warning);
      continue;
    }
    report.rectify_ms.push_back(f.rectify_ms);
    system.add_frame(f.frame);
    ++report.processed;
    report.last_colour = std::move(f.raw->colour);
    if (progress && (seconds_since(last_progress) > 0.5 || (indexed && f.index + 1 == total))) {
      last_progress = Clock::now();
      RunProgress p{report.read, total, report.processed / std::max(1e-9, seconds_since(t0)),
                    int(system.keyframes().size()), system.lost(), report.dropped};
      p.colour = &report.last_colour;
      progress(p);
    }
  }
  ahead.reset();  // the reader thread ends before the source is used again
  if (report.processed == 0 && !report.interrupted)
    throw InputError(seq.source(), report.skipped > 0 ? "no frame could be read (" + std::to_string(report.skipped) +
                                                            " skipped; see the warnings above)"
                                                      : "holds no frames");
  system.finish();
  report.wall_s = seconds_since(t0);
  return report;
}

}  // namespace df
