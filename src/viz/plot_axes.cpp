#include "viz/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace df {
namespace {

// Presentation only: colours (BGR), fonts and margins in pixels.
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kGrid(228, 228, 228);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.6;
constexpr double kLabelScale = 0.5;
constexpr double kTickScale = 0.42;
constexpr int kMarginLeft = 78, kMarginRight = 18, kMarginTop = 52, kMarginBottom = 48;
constexpr int kTargetTicks = 6;
constexpr double kPadding = 0.05;

double nice_step(double span) {
  const double raw = span / kTargetTicks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10 * magnitude;
}

}  // namespace

std::string tick_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::abs(value) < 1e-12 ? 0.0 : value);
  return text;
}

PlotRange range_of(const std::vector<cv::Point2d>& points, double min_extent) {
  PlotRange r{0, min_extent, 0, min_extent};
  if (points.empty()) return r;
  r.x0 = r.x1 = points[0].x;
  r.y0 = r.y1 = points[0].y;
  for (const cv::Point2d& p : points) {
    r.x0 = std::min(r.x0, p.x), r.x1 = std::max(r.x1, p.x);
    r.y0 = std::min(r.y0, p.y), r.y1 = std::max(r.y1, p.y);
  }
  auto pad = [&](double& lo, double& hi) {
    const double span = std::max(hi - lo, min_extent);
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * span * (1 + 2 * kPadding);
    hi = mid + 0.5 * span * (1 + 2 * kPadding);
  };
  pad(r.x0, r.x1);
  pad(r.y0, r.y1);
  return r;
}

PlotAxes::PlotAxes(cv::Mat& image, cv::Rect area, PlotRange range, bool equal_scale, const std::string& title,
                   const std::string& x_label, const std::string& y_label, bool x_ticks)
    : image_(image),
      inner_(area.x + kMarginLeft, area.y + kMarginTop, area.width - kMarginLeft - kMarginRight,
             area.height - kMarginTop - kMarginBottom),
      range_(range) {
  if (equal_scale) {  // grow the shorter side so that both axes have the same metres per pixel
    const double mx = (range_.x1 - range_.x0) / inner_.width, my = (range_.y1 - range_.y0) / inner_.height;
    const double m = std::max(mx, my);
    const double cx = 0.5 * (range_.x0 + range_.x1), cy = 0.5 * (range_.y0 + range_.y1);
    range_ = {cx - 0.5 * m * inner_.width, cx + 0.5 * m * inner_.width, cy - 0.5 * m * inner_.height,
              cy + 0.5 * m * inner_.height};
  }
  const double sx = nice_step(range_.x1 - range_.x0), sy = nice_step(range_.y1 - range_.y0);
  for (double x = std::ceil(range_.x0 / sx) * sx; x_ticks && x <= range_.x1; x += sx) {
    const int px = static_cast<int>(std::lround(to_pixel(x, range_.y0).x));
    cv::line(image_, {px, inner_.y}, {px, inner_.y + inner_.height}, kGrid, 1);
    const std::string t = tick_text(x);
    const cv::Size size = cv::getTextSize(t, kFont, kTickScale, 1, nullptr);
    cv::putText(image_, t, {px - size.width / 2, inner_.y + inner_.height + 18}, kFont, kTickScale, kInk, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(range_.y0 / sy) * sy; y <= range_.y1; y += sy) {
    const int py = static_cast<int>(std::lround(to_pixel(range_.x0, y).y));
    cv::line(image_, {inner_.x, py}, {inner_.x + inner_.width, py}, kGrid, 1);
    const std::string t = tick_text(y);
    const cv::Size size = cv::getTextSize(t, kFont, kTickScale, 1, nullptr);
    cv::putText(image_, t, {inner_.x - size.width - 6, py + size.height / 2}, kFont, kTickScale, kInk, 1, cv::LINE_AA);
  }
  cv::rectangle(image_, inner_, kInk, 1);
  cv::putText(image_, title, {area.x + kMarginLeft, area.y + 22}, kFont, kTitleScale, kInk, 1, cv::LINE_AA);
  const cv::Size xs = cv::getTextSize(x_label, kFont, kLabelScale, 1, nullptr);
  cv::putText(image_, x_label, {inner_.x + (inner_.width - xs.width) / 2, area.y + area.height - 8}, kFont,
              kLabelScale, kInk, 1, cv::LINE_AA);
  cv::putText(image_, y_label, {area.x + 4, inner_.y - 8}, kFont, kLabelScale, kInk, 1, cv::LINE_AA);
}

cv::Point2d PlotAxes::to_pixel(double x, double y) const {
  return {inner_.x + (x - range_.x0) / (range_.x1 - range_.x0) * inner_.width,
          inner_.y + inner_.height - (y - range_.y0) / (range_.y1 - range_.y0) * inner_.height};
}

void PlotAxes::polyline(const std::vector<cv::Point2d>& points, const cv::Scalar& colour, int thickness) {
  std::vector<cv::Point> pixels;
  pixels.reserve(points.size());
  for (const cv::Point2d& p : points) {
    const cv::Point2d q = to_pixel(p.x, p.y);
    pixels.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  }
  if (pixels.empty()) return;
  // Ranges come from the data (range_of), so the line stays inside the panel.
  cv::polylines(image_, pixels, false, colour, thickness, cv::LINE_AA);
}

void PlotAxes::legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
  int y = inner_.y + 18;
  for (const auto& [text, colour] : entries) {
    cv::line(image_, {inner_.x + 10, y - 4}, {inner_.x + 34, y - 4}, colour, 3, cv::LINE_AA);
    cv::putText(image_, text, {inner_.x + 40, y}, kFont, kLabelScale, kInk, 1, cv::LINE_AA);
    y += 20;
  }
}

}  // namespace df
