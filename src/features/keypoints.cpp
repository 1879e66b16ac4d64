#include "features/keypoints.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/error.h"
#include "core/image_cv.h"

namespace df {

void set_opencv_threads(int threads) { cv::setNumThreads(std::max(1, threads)); }

const FrameFeatures& features_for_pairs(const FrameFeatures& features, const KeypointOptions& options,
                                        FrameFeatures& subset) {
  if (!(options.min_threshold < options.threshold && options.pairs_at_threshold)) return features;
  subset = FrameFeatures();
  for (int k = 0; k < features.size(); ++k)
    if (features.keypoints[std::size_t(k)].response >= float(options.threshold)) {
      subset.keypoints.push_back(features.keypoints[std::size_t(k)]);
      subset.descriptors.push_back(features.descriptors.row(k));
    }
  return subset;
}

namespace {

void check_options(const KeypointOptions& o) {
  auto fail = [](const std::string& what) { throw UsageError("features.keypoints." + what); };
  if (o.threshold < 0) fail("threshold must be >= 0");
  if (o.min_threshold < 1) fail("min_threshold must be >= 1");
  if (o.min_candidates < 0) fail("min_candidates must be >= 0");
  if (o.octaves < 0) fail("octaves must be >= 0");
  if (!(o.pattern_scale > 0)) fail("pattern_scale must be > 0");
  if (o.grid_cols < 1 || o.grid_rows < 1) fail("grid_cols and grid_rows must be >= 1");
  if (o.max_keypoints < 1) fail("max_keypoints must be >= 1");
  if (!(o.min_separation >= 0)) fail("min_separation must be >= 0");
}

}  // namespace

std::vector<int> bucket_keypoints(const std::vector<Keypoint>& candidates, int width, int height,
                                  const KeypointOptions& o) {
  const int n = static_cast<int>(candidates.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return candidates[a].response > candidates[b].response; });
  if (n <= o.max_keypoints) return order;  // nothing to drop: bucketing only ever removes

  const int cells = o.grid_cols * o.grid_rows;
  const int per_cell = (o.max_keypoints + cells - 1) / cells;
  // Pixel p lies in [-0.5, size - 0.5); cell index = floor((p + 0.5) · cells / size), clamped.
  auto cell_of = [&](const Keypoint& kp) {
    const int cx =
        std::clamp(static_cast<int>(std::floor((kp.pixel.x() + 0.5f) * o.grid_cols / width)), 0, o.grid_cols - 1);
    const int cy =
        std::clamp(static_cast<int>(std::floor((kp.pixel.y() + 0.5f) * o.grid_rows / height)), 0, o.grid_rows - 1);
    return cy * o.grid_cols + cx;
  };
  std::vector<int> in_cell(static_cast<std::size_t>(cells), 0);
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  int kept = 0;
  for (int k : order) {
    if (kept == o.max_keypoints) break;
    int& count = in_cell[static_cast<std::size_t>(cell_of(candidates[k]))];
    if (count < per_cell) {
      ++count;
      taken[static_cast<std::size_t>(k)] = 1;
      ++kept;
    }
  }
  if (o.redistribute) {
    for (int k : order) {
      if (kept == o.max_keypoints) break;
      if (!taken[static_cast<std::size_t>(k)]) {
        taken[static_cast<std::size_t>(k)] = 1;
        ++kept;
      }
    }
  }
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(kept));
  for (int k : order)
    if (taken[static_cast<std::size_t>(k)]) out.push_back(k);
  return out;
}

namespace {

constexpr float kBriskBasicSize = 12;  // cv::BRISK's keypoint size at scale 1 (its pattern's reference scale)

/// Greedy non-maximum suppression across layers: strongest first, a candidate is dropped when a
/// kept one lies within min_separation × (the larger of their layer scales). Returns indices.
std::vector<int> separate(const std::vector<Keypoint>& c, const std::vector<float>& scales, double min_separation) {
  std::vector<int> order(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c[a].response > c[b].response; });
  if (!(min_separation > 0) || c.empty()) return order;
  const float max_scale = *std::max_element(scales.begin(), scales.end());
  const float cell = static_cast<float>(min_separation) * max_scale;  // any conflict is in the 3×3 cells around
  float max_x = 0, max_y = 0;
  for (const Keypoint& kp : c) {
    max_x = std::max(max_x, kp.pixel.x());
    max_y = std::max(max_y, kp.pixel.y());
  }
  const int gw = static_cast<int>(max_x / cell) + 1, gh = static_cast<int>(max_y / cell) + 1;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(gw) * gh);
  std::vector<int> kept;
  for (int k : order) {
    const Keypoint& p = c[static_cast<std::size_t>(k)];
    const int gx = static_cast<int>(std::max(0.0f, p.pixel.x()) / cell),
              gy = static_cast<int>(std::max(0.0f, p.pixel.y()) / cell);
    bool free = true;
    for (int y = std::max(0, gy - 1); free && y <= std::min(gh - 1, gy + 1); ++y)
      for (int x = std::max(0, gx - 1); free && x <= std::min(gw - 1, gx + 1); ++x)
        for (int q : grid[static_cast<std::size_t>(y * gw + x)]) {
          const Keypoint& other = c[static_cast<std::size_t>(q)];
          const float r = static_cast<float>(min_separation) * std::max(scales[static_cast<std::size_t>(p.octave)],
                                                                        scales[static_cast<std::size_t>(other.octave)]);
          if ((other.pixel - p.pixel).squaredNorm() < r * r) {
            free = false;
            break;
          }
        }
    if (!free) continue;
    grid[static_cast<std::size_t>(gy * gw + gx)].push_back(k);
    kept.push_back(k);
  }
  return kept;
}

/// Separation, then grid bucketing of what is left; indices into `c`.
std::vector<int> suppress_and_bucket(const std::vector<Keypoint>& c, int width, int height,
                                     const std::vector<float>& scales, const KeypointOptions& o) {
  const std::vector<int> separated = separate(c, scales, o.min_separation);
  std::vector<Keypoint> subset;
  subset.reserve(separated.size());
  for (int k : separated) subset.push_back(c[static_cast<std::size_t>(k)]);
  std::vector<int> out;
  for (int k : bucket_keypoints(subset, width, height, o)) out.push_back(separated[static_cast<std::size_t>(k)]);
  return out;
}

/// BRISK's scale space (Leutenegger et al., section 3.1): octaves c_k at scale 2^k and
/// intra-octaves d_k at 1.5·2^k; octaves = 0 is the single layer at scale 1.
std::vector<float> layer_scales(int octaves) {
  std::vector<float> s = {1.0f};
  for (int k = 0; k < octaves; ++k) {
    if (k > 0) s.push_back(static_cast<float>(1 << k));
    s.push_back(1.5f * static_cast<float>(1 << k));
  }
  return s;
}

}  // namespace

struct BriskDetector::Impl {
  KeypointOptions options;
  cv::Ptr<cv::BRISK> brisk;
  std::vector<float> scales;
  std::vector<int> borders;  // per layer [pixels at level 0]: cv::BRISK::compute drops keypoints closer to the edge
  cv::Mat gray8, layer;      // reused buffers
  std::vector<cv::KeyPoint> layer_points, candidates_cv, kept;
  cv::Mat descriptors;

  /// The border cv::BRISK::compute enforces for keypoints of `size`, found by asking it once: the
  /// rule depends on its pattern (and pattern_scale) and is not part of its interface.
  int probe_border(float size) {
    const int n = 128;
    cv::Mat blank(n, 2 * n, CV_8U, cv::Scalar(128));
    std::vector<cv::KeyPoint> row;
    for (int x = 0; x < n; ++x) row.emplace_back(static_cast<float>(x), n / 2.0f, size, -1.0f, 1.0f, 0);
    cv::Mat d;
    brisk->compute(blank, row, d);
    return row.empty() ? n : static_cast<int>(std::lround(row.front().pt.x));
  }

  /// AGAST corners at `threshold` on every layer of the scale space that a described keypoint fits
  /// in, into `candidates` (and candidates_cv, row for row), replacing what was there.
  void detect_candidates(const ImageF& gray, int threshold, std::vector<Keypoint>& candidates) {
    candidates.clear();
    candidates_cv.clear();
    for (std::size_t l = 0; l < scales.size(); ++l) {
      const float s = scales[l];
      const int border = borders[l];
      if (gray.width() <= 2 * border || gray.height() <= 2 * border) continue;  // no described keypoint fits
      if (l == 0) {
        layer = gray8;
      } else {
        cv::resize(
            gray8, layer,
            cv::Size(static_cast<int>(std::lround(gray.width() / s)), static_cast<int>(std::lround(gray.height() / s))),
            0, 0, cv::INTER_AREA);
      }
      layer_points.clear();
      cv::AGAST(layer, layer_points, threshold, true, cv::AgastFeatureDetector::OAST_9_16);
      for (const cv::KeyPoint& kp : layer_points) {
        // Layer pixel centres sit at level-0 positions (x + ½)·s − ½ (pixel (0, 0) is a pixel centre).
        const float x = (kp.pt.x + 0.5f) * s - 0.5f, y = (kp.pt.y + 0.5f) * s - 0.5f;
        if (x < border || y < border || x >= gray.width() - border || y >= gray.height() - border) continue;
        candidates.push_back({Eigen::Vector2f(x, y), kp.response, static_cast<int>(l)});
        candidates_cv.emplace_back(x, y, kBriskBasicSize * s, -1.0f, kp.response, static_cast<int>(l));
      }
    }
  }
};

BriskDetector::BriskDetector(const KeypointOptions& options) : impl_(std::make_unique<Impl>()) {
  check_options(options);
  Impl& m = *impl_;
  m.options = options;
  m.brisk = cv::BRISK::create(options.threshold, 0, static_cast<float>(options.pattern_scale));
  m.scales = layer_scales(options.octaves);
  for (float s : m.scales) m.borders.push_back(m.probe_border(kBriskBasicSize * s));
}

BriskDetector::~BriskDetector() = default;
BriskDetector::BriskDetector(BriskDetector&&) noexcept = default;
BriskDetector& BriskDetector::operator=(BriskDetector&&) noexcept = default;

const KeypointOptions& BriskDetector::options() const { return impl_->options; }

FrameFeatures BriskDetector::detect(const ImageF& gray) {
  Impl& m = *impl_;
  const KeypointOptions& o = m.options;
  FrameFeatures out;
  if (gray.empty()) return out;
  // [0, 1] → 8 bits, rounded and saturated (AGAST and BRISK work on 8-bit intensities).
  as_mat(gray).convertTo(m.gray8, CV_8U, 255.0);

  // Detection: BRISK's corner test (AGAST/OAST 9-16 with non-maximum suppression) on each layer of
  // its scale space. cv::BRISK::detect would also compute every candidate's orientation, which costs
  // as much per keypoint as a descriptor (≈ 4 ms for 700 candidates here), only for bucketing to
  // throw most of them away; so candidates are found here and only the kept ones are described.
  std::vector<Keypoint> candidates;
  // A low-contrast image is detected again at half the threshold, down to min_threshold.
  for (int threshold = o.threshold;; threshold = std::max(o.min_threshold, threshold / 2)) {
    m.detect_candidates(gray, threshold, candidates);
    if (int(candidates.size()) >= o.min_candidates || threshold <= o.min_threshold) break;
  }

  const std::vector<int> keep = suppress_and_bucket(candidates, gray.width(), gray.height(), m.scales, o);
  m.kept.clear();
  for (int k : keep) m.kept.push_back(m.candidates_cv[static_cast<std::size_t>(k)]);
  if (m.kept.empty()) return out;

  // Orientation and descriptor of the kept keypoints; compute() keeps the order of those it keeps.
  m.brisk->compute(m.gray8, m.kept, m.descriptors);
  if (m.descriptors.rows != static_cast<int>(m.kept.size()) ||
      (m.descriptors.rows > 0 &&
       (m.descriptors.cols != FrameFeatures::kBriskDescriptorBytes || m.descriptors.type() != CV_8U)))
    throw std::logic_error("BriskDetector: unexpected descriptor layout from OpenCV");
  out.keypoints.reserve(m.kept.size());
  out.descriptors.reserve(m.descriptors.rows);
  for (int r = 0; r < m.descriptors.rows; ++r) {
    const cv::KeyPoint& kp = m.kept[static_cast<std::size_t>(r)];
    out.keypoints.push_back({Eigen::Vector2f(kp.pt.x, kp.pt.y), kp.response, kp.octave});
    out.descriptors.push_back(m.descriptors.ptr<std::uint8_t>(r));
  }
  return out;
}

}  // namespace df
