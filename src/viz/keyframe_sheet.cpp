#include "viz/keyframe_sheet.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace df {
namespace {

// Presentation only.
const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kInk(30, 30, 30);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kTileW = 256, kTileH = 192, kGap = 6, kLabelH = 22, kBarH = 16, kBarArea = 70;
constexpr double kRangeLow = 0.01, kRangeHigh = 0.99;  // colour scale ends: robust against outliers
constexpr double kMmPerMetre = 1000.0;    // run folders store depth and σ in millimetres

cv::Mat read_image(const std::filesystem::path& path, int flags) {
  if (path.empty()) return {};
  cv::Mat image = cv::imread(path.string(), flags);
  if (image.empty()) throw InputError(path.string(), "cannot be read as an image");
  return image;
}

cv::Mat read_millimetres(const std::filesystem::path& path) {
  cv::Mat raw = read_image(path, cv::IMREAD_UNCHANGED);
  if (raw.empty()) return raw;
  if (raw.type() != CV_16UC1) throw InputError(path.string(), "not a 16-bit single-channel PNG");
  return raw;
}

double percentile_of_valid(const std::vector<cv::Mat>& images, double share) {
  std::vector<std::uint16_t> values;
  for (const cv::Mat& m : images)
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x)
        if (m.at<std::uint16_t>(y, x) > 0) values.push_back(m.at<std::uint16_t>(y, x));
  if (values.empty()) return 1;
  auto nth = values.begin() + static_cast<std::ptrdiff_t>(share * (values.size() - 1));
  std::nth_element(values.begin(), nth, values.end());
  return std::max<double>(*nth, 1);
}

cv::Mat colourise(const cv::Mat& mm, double low_mm, double high_mm, int map) {
  cv::Mat tile(kTileH, kTileW, CV_8UC3, cv::Scalar(0, 0, 0));
  if (mm.empty()) return tile;
  cv::Mat scaled, coloured;
  const double gain = 255.0 / std::max(high_mm - low_mm, 1.0);
  mm.convertTo(scaled, CV_8U, gain, -low_mm * gain);
  cv::applyColorMap(scaled, coloured, map);
  coloured.setTo(cv::Scalar(0, 0, 0), mm == 0);
  cv::resize(coloured, tile, tile.size(), 0, 0, cv::INTER_NEAREST);
  return tile;
}

void scale_bar(cv::Mat& sheet, cv::Rect area, int map, double low_mm, double high_mm, const std::string& name) {
  cv::Mat ramp(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
  cv::Mat coloured, bar;
  cv::applyColorMap(ramp, coloured, map);
  cv::resize(coloured, bar, {area.width, kBarH}, 0, 0, cv::INTER_LINEAR);
  bar.copyTo(sheet(cv::Rect(area.x, area.y + 20, area.width, kBarH)));
  char text[96];
  std::snprintf(text, sizeof text, "%s [m]", name.c_str());
  cv::putText(sheet, text, {area.x, area.y + 14}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  for (int k = 0; k <= 4; ++k) {
    std::snprintf(text, sizeof text, "%.3g", (low_mm + (high_mm - low_mm) * k / 4) / kMmPerMetre);
    const int x = area.x + area.width * k / 4;
    cv::line(sheet, {x, area.y + 20 + kBarH}, {x, area.y + 24 + kBarH}, kInk, 1);
    cv::putText(sheet, text, {std::min(x, area.x + area.width - 30), area.y + 40 + kBarH}, kFont, 0.4, kInk, 1,
                cv::LINE_AA);
  }
}

}  // namespace

std::string render_keyframe_sheet_png(const std::vector<KeyframeImageFiles>& keyframes, const VizOptions& options) {
  if (keyframes.empty()) return {};
  const std::size_t shown = std::min<std::size_t>(keyframes.size(), std::max(options.sheet_max_keyframes, 1));
  std::vector<const KeyframeImageFiles*> chosen;
  for (std::size_t k = 0; k < shown; ++k) chosen.push_back(&keyframes[k * keyframes.size() / shown]);

  std::vector<cv::Mat> rgb, depth, sigma;
  for (const KeyframeImageFiles* files : chosen) {
    rgb.push_back(read_image(files->rgb, cv::IMREAD_COLOR));
    depth.push_back(read_millimetres(files->depth));
    sigma.push_back(read_millimetres(files->sigma));
  }
  const double depth_low = percentile_of_valid(depth, kRangeLow), depth_high = percentile_of_valid(depth, kRangeHigh);
  const double sigma_high = percentile_of_valid(sigma, kRangeHigh);

  const int columns = std::max(1, options.sheet_columns);
  const int rows = static_cast<int>((chosen.size() + columns - 1) / columns);
  const int cell_w = 3 * kTileW + 2 * kGap, cell_h = kTileH + kLabelH;
  const int width = columns * cell_w + (columns + 1) * 2 * kGap;
  const int height = rows * (cell_h + kGap) + kGap + kBarArea;
  cv::Mat sheet(height, width, CV_8UC3, kBackground);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const int x0 = 2 * kGap + static_cast<int>(i % columns) * (cell_w + 2 * kGap);
    const int y0 = kGap + static_cast<int>(i / columns) * (cell_h + kGap);
    char label[64];
    std::snprintf(label, sizeof label, "keyframe %d: colour, depth, sigma", chosen[i]->index);
    cv::putText(sheet, label, {x0, y0 + 15}, kFont, 0.45, kInk, 1, cv::LINE_AA);
    cv::Mat tiles[3] = {cv::Mat(kTileH, kTileW, CV_8UC3, cv::Scalar(0, 0, 0)),
                        colourise(depth[i], depth_low, depth_high, cv::COLORMAP_TURBO),
                        colourise(sigma[i], 0, sigma_high, cv::COLORMAP_INFERNO)};
    if (!rgb[i].empty()) cv::resize(rgb[i], tiles[0], tiles[0].size(), 0, 0, cv::INTER_AREA);
    for (int t = 0; t < 3; ++t) tiles[t].copyTo(sheet(cv::Rect(x0 + t * (kTileW + kGap), y0 + kLabelH, kTileW, kTileH)));
  }
  const int bar_w = std::min(width / 2 - 4 * kGap, 2 * kTileW);
  scale_bar(sheet, {2 * kGap, height - kBarArea, bar_w, kBarArea}, cv::COLORMAP_TURBO, depth_low, depth_high, "depth");
  scale_bar(sheet, {width / 2 + 2 * kGap, height - kBarArea, bar_w, kBarArea}, cv::COLORMAP_INFERNO, 0, sigma_high,
            "depth sigma");
  std::vector<unsigned char> bytes;
  cv::imencode(".png", sheet, bytes);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace df
