#pragma once
// A Sequence that reads through another one and keeps the colour image of the frame read last,
// so that the live viewer can show the frame the system has just processed (the system keeps no
// frame images but its keyframes'). Used on one thread, the run loop's.
#include <optional>

#include "io/sequence.h"

namespace df::app {

class LastFrameSequence : public Sequence {
 public:
  explicit LastFrameSequence(Sequence& inner) : inner_(inner) {}

  DatasetKind kind() const override { return inner_.kind(); }
  const std::string& source() const override { return inner_.source(); }
  const Calibration& calibration() const override { return inner_.calibration(); }
  bool is_live() const override { return inner_.is_live(); }
  bool is_indexed() const override { return inner_.is_indexed(); }
  std::size_t size() const override { return inner_.size(); }
  const FrameInfo& info(std::size_t i) const override { return inner_.info(i); }
  Frame load(std::size_t i) const override {
    Frame f = inner_.load(i);
    last_ = f.colour;
    return f;
  }
  std::optional<Frame> next() override {
    std::optional<Frame> f = inner_.next();
    if (f) last_ = f->colour;
    return f;
  }

  /// The colour image of the frame read last (empty before the first).
  const ImageRgb8& last_colour() const { return last_; }

 private:
  Sequence& inner_;
  mutable ImageRgb8 last_;  ///< load() is const in the interface; this is a read-through cache
};

}  // namespace df::app
