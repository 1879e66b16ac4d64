#include "slam/tracking_worker.h"

#include <stdexcept>

#include "slam/stopwatch.h"

namespace df {

TrackingWorker::TrackingWorker(const TrackerOptions& options) : tracker_(options), thread_([this] { loop(); }) {}

TrackingWorker::~TrackingWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void TrackingWorker::start(std::vector<TrackingJob> jobs) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_) throw std::logic_error("TrackingWorker::start: a batch is still running");
    running_ = true;
    jobs_ = std::move(jobs);
  }
  cv_.notify_all();
}

bool TrackingWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

std::vector<TrackingOutcome> TrackingWorker::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!running_) return {};
  cv_.wait(lock, [&] { return done_.has_value() || failure_; });
  running_ = false;
  if (failure_) {
    std::exception_ptr f = failure_;
    failure_ = nullptr;
    done_.reset();
    std::rethrow_exception(f);
  }
  std::vector<TrackingOutcome> out = std::move(*done_);
  done_.reset();
  return out;
}

void TrackingWorker::loop() {
  for (;;) {
    std::vector<TrackingJob> jobs;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || jobs_.has_value(); });
      if (!jobs_) return;  // stopped with nothing to do
      jobs = std::move(*jobs_);
      jobs_.reset();
    }
    std::vector<TrackingOutcome> out(jobs.size());
    std::exception_ptr failure;
    try {
      for (std::size_t k = 0; k < jobs.size(); ++k) {
        const auto t0 = StageClock::now();
        out[k].result = tracker_.track(*jobs[k].snapshot->problem, jobs[k].frame->pyramid, jobs[k].T_wc_init);
        out[k].ms = ms_since(t0);
      }
    } catch (...) {
      failure = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (failure)
        failure_ = failure;
      else
        done_ = std::move(out);
    }
    cv_.notify_all();
  }
}

}  // namespace df
