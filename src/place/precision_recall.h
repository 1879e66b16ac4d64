#pragma once
// Precision and recall of place recognition as the score threshold varies: each query's best
// candidate is accepted when its score reaches the threshold; precision is the share of accepted
// candidates that are the same place, recall the share of the queries that had a same-place
// keyframe in the database whose accepted candidate is one. And a plot of the curves (PNG).
#include <string>
#include <vector>

namespace df {

/// A query's best candidate.
struct QueryOutcome {
  double score = 0;      ///< its score
  bool correct = false;  ///< it is the same place as the query
};

struct PrPoint {
  double threshold = 0;  ///< accepted: score >= threshold
  double precision = 1;
  double recall = 0;
};

/// One point per distinct score, thresholds decreasing (recall increasing). `positives` (>= 0) is
/// the number of queries with a same-place keyframe in the database (recall's denominator; 0 gives
/// recall 0).
std::vector<PrPoint> precision_recall_curve(std::vector<QueryOutcome> outcomes, int positives);

/// The largest recall at which precision is at least `min_precision` (0 if none).
double recall_at_precision(const std::vector<PrPoint>& curve, double min_precision);

/// Area under the curve (average precision, trapezoids over recall from 0).
double average_precision(const std::vector<PrPoint>& curve);

struct PrCurve {
  std::string label;  ///< legend entry (ASCII)
  std::vector<PrPoint> points;
};

/// The curves on recall (x) × precision (y) axes in [0, 1], with grid, legend and `title` (ASCII);
/// PNG bytes of width × height pixels.
std::string render_precision_recall_png(const std::vector<PrCurve>& curves, const std::string& title, int width = 640,
                                        int height = 480);

}  // namespace df
