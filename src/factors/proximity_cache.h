#pragma once
// The decoded proximity p0 + J·c of a keyframe level at the last few codes asked for. The solver
// evaluates every factor that touches a moved variable at its candidate step, and each photometric
// factor from keyframe i decodes i's proximity at the same candidate code: one decode shared by
// them reads i's code Jacobian once instead of once per factor (it is 6 MB at level 0 and 256×192,
// so the factors' reads come from memory, not the CPU's cache). Each keyframe keeps up to kEntries
// decodes of width·height doubles (1.2 MB at 256×192 level 0, beside its 8 MB of J).
#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <vector>

namespace df {

struct KeyframeLevel;

class ProximityCache {
 public:
  /// Decodes kept at most (a few levels of one candidate step, a step or two back).
  static constexpr int kEntries = 3;

  ProximityCache() = default;
  // A copied keyframe starts with an empty cache: its levels may be changed before use.
  ProximityCache(const ProximityCache&) {}
  ProximityCache& operator=(const ProximityCache&);

  /// p0 + J·code at every pixel of `level` (row-major, in double as Keyframe::proximity) or, with
  /// `pixels`, at those pixel indices only (the others are NaN): a factor that uses the strongest
  /// third of the pixels reads a third of J. From the cache when the same level, code (bit for
  /// bit) and pixel set (the same object) were asked for recently. Thread-safe: a second caller of
  /// the same decode waits for the first one's.
  std::shared_ptr<const std::vector<double>> proximity(int level, const KeyframeLevel& l, const Eigen::VectorXd& code,
                                                      int code_size,
                                                      const std::shared_ptr<const std::vector<int>>& pixels = nullptr) const;

 private:
  struct Entry {
    int level;
    Eigen::VectorXd code;
    std::shared_ptr<const std::vector<int>> pixels;  ///< null: every pixel
    std::shared_ptr<const std::vector<double>> proximity;
  };
  mutable std::mutex mutex_;
  mutable std::vector<Entry> entries_;  ///< most recently used last
};

}  // namespace df
