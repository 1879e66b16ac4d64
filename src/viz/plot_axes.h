#pragma once
// A 2-D plot panel on an OpenCV image (internal to src/viz): a data range mapped into a pixel
// rectangle, with a frame, ticks, tick labels, axis labels and a title. Presentation only.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace df {

struct PlotRange {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
};

/// The range of the points, padded by 5 % (and at least `min_extent` wide on each axis).
PlotRange range_of(const std::vector<cv::Point2d>& points, double min_extent);

class PlotAxes {
 public:
  /// Draws the panel's frame, ticks and labels into `image` within `area` (the labels' margins are
  /// taken inside it). With `equal_scale`, one metre is as long on both axes (the range grows).
  /// Without `x_ticks` the horizontal axis has no numbers (for categories labelled by the caller).
  PlotAxes(cv::Mat& image, cv::Rect area, PlotRange range, bool equal_scale, const std::string& title,
           const std::string& x_label, const std::string& y_label, bool x_ticks = true);

  cv::Point2d to_pixel(double x, double y) const;
  void polyline(const std::vector<cv::Point2d>& points, const cv::Scalar& colour, int thickness = 2);
  /// Legend entries, top-left inside the panel.
  void legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries);
  const cv::Rect& inner() const { return inner_; }
  const PlotRange& range() const { return range_; }

 private:
  cv::Mat& image_;
  cv::Rect inner_;
  PlotRange range_;
};

/// The text "%.*g" of a number for tick labels.
std::string tick_text(double value);

}  // namespace df
