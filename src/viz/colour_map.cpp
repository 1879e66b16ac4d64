#include "viz/colour_map.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace df {
namespace {

// Presentation only.
constexpr double kLowShare = 0.01, kHighShare = 0.99;  // robust against outliers
constexpr int kBarHeight = 12, kBarArea = 44;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTextScale = 0.35;

double share_of(std::vector<float>& values, double share) {
  auto nth = values.begin() + static_cast<std::ptrdiff_t>(share * double(values.size() - 1));
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

}  // namespace

std::string colour_map_png(const ImageF& values, ColourMap map, bool from_zero, const std::string& name,
                           int png_compression, ColourMapRange* range_out) {
  if (values.empty()) return {};
  std::vector<float> valid;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values.data()[i] > 0) valid.push_back(values.data()[i]);
  ColourMapRange range;
  if (!valid.empty()) {
    range.high = share_of(valid, kHighShare);
    range.low = from_zero ? 0.0 : share_of(valid, kLowShare);
  }
  if (!(range.high > range.low)) range.high = range.low + 1e-3;
  if (range_out) *range_out = range;

  const int cv_map = map == ColourMap::kTurbo ? cv::COLORMAP_TURBO : cv::COLORMAP_INFERNO;
  const int w = values.width(), h = values.height();
  const int width = std::max(w, 160);  // room for the bar's labels
  cv::Mat sheet(h + kBarArea, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Mat raw(h, w, CV_32F, const_cast<float*>(values.data()));
  cv::Mat scaled, coloured;
  const double gain = 255.0 / (range.high - range.low);
  raw.convertTo(scaled, CV_8U, gain, -range.low * gain);
  cv::applyColorMap(scaled, coloured, cv_map);
  coloured.setTo(cv::Scalar(0, 0, 0), raw <= 0);
  coloured.copyTo(sheet(cv::Rect(0, 0, w, h)));

  cv::Mat ramp(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
  cv::Mat bar_colours, bar;
  cv::applyColorMap(ramp, bar_colours, cv_map);
  const int bar_w = width - 8;
  cv::resize(bar_colours, bar, {bar_w, kBarHeight}, 0, 0, cv::INTER_LINEAR);
  bar.copyTo(sheet(cv::Rect(4, h + 2, bar_w, kBarHeight)));
  const cv::Scalar ink(30, 30, 30);
  for (int k = 0; k <= 2; ++k) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3g", range.low + (range.high - range.low) * k / 2);
    const cv::Size size = cv::getTextSize(text, kFont, kTextScale, 1, nullptr);
    const int x = std::clamp(4 + bar_w * k / 2 - size.width / 2, 0, width - size.width);
    cv::putText(sheet, text, {x, h + kBarHeight + 14}, kFont, kTextScale, ink, 1, cv::LINE_AA);
  }
  const cv::Size label = cv::getTextSize(name, kFont, kTextScale, 1, nullptr);
  cv::putText(sheet, name, {std::max(0, width / 4 - label.width / 2), h + kBarHeight + 28}, kFont, kTextScale, ink, 1,
              cv::LINE_AA);
  std::vector<unsigned char> bytes;
  cv::imencode(".png", sheet, bytes, {cv::IMWRITE_PNG_COMPRESSION, png_compression});
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace df
