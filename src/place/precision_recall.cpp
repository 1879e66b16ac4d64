#include "place/precision_recall.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace df {

std::vector<PrPoint> precision_recall_curve(std::vector<QueryOutcome> outcomes, int positives) {
  std::sort(outcomes.begin(), outcomes.end(), [](const QueryOutcome& a, const QueryOutcome& b) {
    return a.score > b.score;
  });
  std::vector<PrPoint> curve;
  int accepted = 0, correct = 0;
  for (std::size_t k = 0; k < outcomes.size();) {
    std::size_t e = k;
    while (e < outcomes.size() && outcomes[e].score == outcomes[k].score) {
      ++accepted;
      correct += outcomes[e].correct ? 1 : 0;
      ++e;
    }
    curve.push_back({outcomes[k].score, static_cast<double>(correct) / accepted,
                     positives > 0 ? static_cast<double>(correct) / positives : 0.0});
    k = e;
  }
  return curve;
}

double recall_at_precision(const std::vector<PrPoint>& curve, double min_precision) {
  double r = 0;
  for (const PrPoint& p : curve)
    if (p.precision >= min_precision) r = std::max(r, p.recall);
  return r;
}

double average_precision(const std::vector<PrPoint>& curve) {
  double area = 0, last_r = 0, last_p = curve.empty() ? 1.0 : curve.front().precision;
  for (const PrPoint& p : curve) {
    area += (p.recall - last_r) * 0.5 * (p.precision + last_p);
    last_r = p.recall;
    last_p = p.precision;
  }
  return area;
}

std::string render_precision_recall_png(const std::vector<PrCurve>& curves, const std::string& title, int width,
                                        int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 20, top = 40, bottom = 55;
  const int pw = width - left - right, ph = height - top - bottom;
  const auto to_px = [&](double r, double p) {
    return cv::Point(left + static_cast<int>(r * pw + 0.5), top + static_cast<int>((1 - p) * ph + 0.5));
  };
  const cv::Scalar grid(225, 225, 225), ink(40, 40, 40);
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    cv::line(img, to_px(v, 0), to_px(v, 1), grid, 1);
    cv::line(img, to_px(0, v), to_px(1, v), grid, 1);
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", v);
    if (k % 2 == 0) {
      cv::putText(img, label, to_px(v, 0) + cv::Point(-12, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
      cv::putText(img, label, to_px(0, v) + cv::Point(-35, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
    }
  }
  cv::rectangle(img, to_px(0, 1), to_px(1, 0), ink, 1);
  cv::putText(img, "recall", cv::Point(left + pw / 2 - 25, height - 12), cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1,
              cv::LINE_AA);
  cv::putText(img, "precision", cv::Point(5, top - 10), cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1, cv::LINE_AA);
  cv::putText(img, title, cv::Point(left + 80, top - 12), cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1, cv::LINE_AA);
  const cv::Scalar colours[] = {{200, 90, 30}, {40, 40, 210}, {40, 160, 40}, {160, 40, 160}, {30, 160, 200}};
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const cv::Scalar colour = colours[c % 5];
    std::vector<cv::Point> pts;
    if (!curves[c].points.empty()) pts.push_back(to_px(0, curves[c].points.front().precision));
    for (const PrPoint& p : curves[c].points) pts.push_back(to_px(p.recall, p.precision));
    if (pts.size() >= 2) cv::polylines(img, pts, false, colour, 2, cv::LINE_AA);
    const cv::Point at(left + 12, top + ph - 20 - 22 * static_cast<int>(curves.size() - 1 - c));
    cv::line(img, at + cv::Point(0, -5), at + cv::Point(25, -5), colour, 3, cv::LINE_AA);
    cv::putText(img, curves[c].label, at + cv::Point(32, 0), cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("render_precision_recall_png: PNG encoding failed");
  return std::string(png.begin(), png.end());
}

}  // namespace df
