#include "viz/report_plots.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "viz/plot_axes.h"

namespace df {
namespace {

// Presentation only (BGR).
const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kEstimate(30, 90, 235);
const cv::Scalar kGroundTruth(120, 120, 120);
const cv::Scalar kMedian(200, 130, 40);
const cv::Scalar kP95(120, 200, 250);
constexpr double kMinExtent = 0.05;  // [m] smallest range shown
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string png(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

// x–z (top) or x–up (side) projection of positions (3×N).
std::vector<cv::Point2d> project(const Eigen::Matrix3Xd& positions, bool top) {
  std::vector<cv::Point2d> points;
  for (Eigen::Index i = 0; i < positions.cols(); ++i)
    points.emplace_back(positions(0, i), top ? positions(2, i) : -positions(1, i));
  return points;
}

}  // namespace

std::string render_trajectory_views_png(const Trajectory& estimate, const AteResult* ate, const VizOptions& options) {
  Eigen::Matrix3Xd est(3, static_cast<Eigen::Index>(estimate.size()));
  for (std::size_t i = 0; i < estimate.size(); ++i) est.col(static_cast<Eigen::Index>(i)) = estimate[i].T_wc.translation();
  if (ate) est = ate->aligned_estimate_trajectory;
  const Eigen::Matrix3Xd gt = ate ? ate->gt_trajectory : Eigen::Matrix3Xd(3, 0);

  const int w = options.plot_width, h = options.plot_height;
  cv::Mat image(2 * h, w, CV_8UC3, kBackground);
  const char* frame = ate ? "ground-truth frame, Sim3-aligned estimate" : "estimate frame, no ground truth";
  for (int view = 0; view < 2; ++view) {
    const bool top = view == 0;
    std::vector<cv::Point2d> e = project(est, top), g = project(gt, top), all = e;
    all.insert(all.end(), g.begin(), g.end());
    char title[160];
    std::snprintf(title, sizeof title, "%s view (%s)", top ? "Top" : "Side", frame);
    PlotAxes axes(image, {0, view * h, w, h}, range_of(all, kMinExtent), true, title, "x [m]",
                  top ? "z [m]" : "up = -y [m]");
    if (!g.empty()) axes.polyline(g, kGroundTruth, 2);
    axes.polyline(e, kEstimate, 2);
    std::vector<std::pair<std::string, cv::Scalar>> legend{{"estimate", kEstimate}};
    if (!g.empty()) legend.push_back({"ground truth", kGroundTruth});
    axes.legend(legend);
  }
  return png(image);
}

std::string render_ate_over_time_png(const AteResult& ate, const VizOptions& options) {
  cv::Mat image(options.plot_height, options.plot_width, CV_8UC3, kBackground);
  std::vector<cv::Point2d> points;
  const double t0 = ate.gt_timestamps.empty() ? 0 : ate.gt_timestamps.front();
  for (std::size_t i = 0; i < ate.errors.size(); ++i) points.emplace_back(ate.gt_timestamps[i] - t0, ate.errors[i]);
  PlotRange range = range_of(points, 1e-3);
  range.y0 = 0;
  char title[160];
  std::snprintf(title, sizeof title, "ATE over time (Sim3, RMSE %.4g m, %zu pairs)", ate.error.rmse, ate.error.count);
  PlotAxes axes(image, {0, 0, options.plot_width, options.plot_height}, range, false, title, "time [s]", "error [m]");
  axes.polyline(points, kEstimate, 2);
  return png(image);
}

std::string render_rpe_over_time_png(const RpeResult& rpe, const VizOptions& options) {
  cv::Mat image(options.plot_height, options.plot_width, CV_8UC3, kBackground);
  const double t0 = rpe.estimate_timestamps_0.empty() ? 0 : rpe.estimate_timestamps_0.front();
  std::vector<cv::Point2d> trans, rot;
  for (std::size_t i = 0; i < rpe.translational_errors.size(); ++i) {
    trans.emplace_back(rpe.estimate_timestamps_0[i] - t0, rpe.translational_errors[i]);
    rot.emplace_back(rpe.estimate_timestamps_0[i] - t0, rpe.rotational_errors[i]);
  }
  const int half = options.plot_height / 2;
  char title[160];
  PlotRange range = range_of(trans, 1e-3);
  range.y0 = 0;
  std::snprintf(title, sizeof title, "RPE over time: translation (RMSE %.4g m, %zu pairs)", rpe.translational.rmse,
                rpe.translational.count);
  PlotAxes top(image, {0, 0, options.plot_width, half}, range, false, title, "time [s]", "error [m]");
  top.polyline(trans, kEstimate, 2);
  range = range_of(rot, 1e-2);
  range.y0 = 0;
  std::snprintf(title, sizeof title, "rotation (RMSE %.3g deg)", rpe.rotational.rmse);
  PlotAxes bottom(image, {0, half, options.plot_width, options.plot_height - half}, range, false, title, "time [s]",
                  "error [deg]");
  bottom.polyline(rot, kEstimate, 2);
  return png(image);
}

std::string render_stage_timings_png(const nlohmann::json& timing_ms, const VizOptions& options) {
  struct Stage {
    std::string name;
    double median, p95;
  };
  std::vector<Stage> stages;
  if (timing_ms.is_object())
    for (auto it = timing_ms.begin(); it != timing_ms.end(); ++it)
      if (it->is_object() && it->value("count", 0) > 0)
        stages.push_back({it.key(), it->value("median", 0.0), it->value("p95", 0.0)});

  cv::Mat image(options.plot_height, options.plot_width, CV_8UC3, kBackground);
  double top = 1;
  for (const Stage& s : stages) top = std::max({top, s.median, s.p95});
  const int n = std::max<int>(1, static_cast<int>(stages.size()));
  PlotAxes axes(image, {0, 0, options.plot_width, options.plot_height}, {0, static_cast<double>(n), 0, top * 1.1}, false,
                "Per-stage time per call: median (dark) and p95 (light)", "", "[ms]", false);
  for (int i = 0; i < static_cast<int>(stages.size()); ++i) {
    const Stage& s = stages[i];
    auto bar = [&](double x0, double x1, double value, const cv::Scalar& colour) {
      const cv::Point2d a = axes.to_pixel(x0, 0), b = axes.to_pixel(x1, value);
      cv::rectangle(image, cv::Point(static_cast<int>(a.x), static_cast<int>(a.y)),
                    cv::Point(static_cast<int>(b.x), static_cast<int>(b.y)), colour, cv::FILLED);
      char text[32];
      std::snprintf(text, sizeof text, "%.3g", value);
      cv::putText(image, text, {static_cast<int>(a.x), static_cast<int>(b.y) - 4}, kFont, 0.4, kInk, 1, cv::LINE_AA);
    };
    bar(i + 0.15, i + 0.48, s.median, kMedian);
    bar(i + 0.52, i + 0.85, s.p95, kP95);
    const cv::Point2d label = axes.to_pixel(i + 0.15, 0);
    cv::putText(image, s.name, {static_cast<int>(label.x), static_cast<int>(label.y) + 22}, kFont, 0.45, kInk, 1,
                cv::LINE_AA);
  }
  return png(image);
}

}  // namespace df
