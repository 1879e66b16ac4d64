#include "apps/bench/bar_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace df::bench {
namespace {
// Presentation only: layout in pixels, colours BGR.
constexpr int kBarWidth = 70, kGap = 30, kLeft = 80, kRight = 30, kTop = 60, kBottom = 130, kPlotHeight = 320;
const cv::Scalar kInk(30, 30, 30), kBarColour(200, 120, 40), kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
}  // namespace

std::string render_bar_plot_png(const std::vector<Bar>& bars, const std::string& title, const std::string& y_label) {
  const int n = std::max<int>(1, static_cast<int>(bars.size()));
  const int width = std::max(640, kLeft + kRight + n * (kBarWidth + kGap));
  cv::Mat img(kTop + kPlotHeight + kBottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double top = 0;
  for (const Bar& b : bars)
    if (std::isfinite(b.value)) top = std::max(top, b.value);
  if (top <= 0) top = 1;
  top *= 1.15;  // room for the value labels
  const int y0 = kTop + kPlotHeight;
  for (int k = 0; k <= 4; ++k) {
    const int y = y0 - k * kPlotHeight / 4;
    cv::line(img, {kLeft, y}, {width - kRight, y}, kGrid, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", top * k / 4);
    cv::putText(img, buf, {8, y + 5}, kFont, 0.42, kInk, 1, cv::LINE_AA);
  }
  cv::putText(img, title, {kLeft, 32}, kFont, 0.65, kInk, 1, cv::LINE_AA);
  cv::putText(img, y_label, {kLeft, 52}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int x = kLeft + kGap / 2 + static_cast<int>(i) * (kBarWidth + kGap);
    char buf[32];
    if (std::isfinite(bars[i].value)) {
      const int h = static_cast<int>(std::lround(kPlotHeight * bars[i].value / top));
      cv::rectangle(img, {x, y0 - h}, {x + kBarWidth, y0}, kBarColour, cv::FILLED);
      std::snprintf(buf, sizeof buf, "%.3f", bars[i].value);
      cv::putText(img, buf, {x + 6, y0 - h - 6}, kFont, 0.42, kInk, 1, cv::LINE_AA);
    } else {
      cv::putText(img, "n/a", {x + 20, y0 - 8}, kFont, 0.42, kInk, 1, cv::LINE_AA);
    }
    // Labels run downwards below the axis so that long sequence names fit.
    cv::Mat label(24, 200, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, bars[i].label.substr(0, 24), {2, 17}, kFont, 0.42, kInk, 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(label, rotated, cv::ROTATE_90_CLOCKWISE);  // 24 wide, 200 high, the text's start on top
    const int rows = std::min(rotated.rows, kBottom - 10);
    rotated(cv::Rect(0, 0, rotated.cols, rows))
        .copyTo(img(cv::Rect(x + kBarWidth / 2 - 12, y0 + 8, rotated.cols, rows)));
  }
  cv::line(img, {kLeft, y0}, {width - kRight, y0}, kInk, 1);
  std::vector<uchar> png;
  cv::imencode(".png", img, png);
  return std::string(png.begin(), png.end());
}

}  // namespace df::bench
