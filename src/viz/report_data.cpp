#include "viz/report_data.h"

#include <algorithm>
#include <cmath>

namespace df {
namespace {

double rounded(double value, double unit) { return std::round(value / unit) * unit; }

void append_position(nlohmann::json& flat, const Eigen::Vector3d& p, double unit) {
  for (int i = 0; i < 3; ++i) flat.push_back(rounded(p[i], unit));
}

double trajectory_extent(const Trajectory& trajectory) {
  if (trajectory.empty()) return 1;
  Eigen::Vector3d lo = trajectory.front().T_wc.translation(), hi = lo;
  for (const StampedPose& pose : trajectory) {
    lo = lo.cwiseMin(pose.T_wc.translation());
    hi = hi.cwiseMax(pose.T_wc.translation());
  }
  return std::max((hi - lo).maxCoeff(), 0.1);  // a still camera still gets visible frustums
}

}  // namespace

nlohmann::json report_data(const RunFolder& run, const std::optional<AteResult>& ate, const VizOptions& options) {
  const double unit = std::pow(10.0, -options.position_decimals);
  nlohmann::json data;
  data["summary"] = run.summary;
  nlohmann::json counts;
  for (const char* key : {"frames", "keyframes", "one_way_frames", "lost", "relocalised", "loops_local"})
    counts[key] = summary_count(run, key);
  data["counts"] = counts;

  nlohmann::json trajectory = nlohmann::json::array();
  for (const StampedPose& pose : run.trajectory) append_position(trajectory, pose.T_wc.translation(), unit);
  data["trajectory"] = trajectory;

  nlohmann::json keyframes = nlohmann::json::array();
  for (std::size_t i = 0; i < run.keyframes.size(); ++i) {
    const SE3d& T = run.keyframes[i].T_wc;
    const Eigen::Quaterniond& q = T.quaternion();
    nlohmann::json p = nlohmann::json::array();
    append_position(p, T.translation(), unit);
    keyframes.push_back({{"index", i}, {"t", run.keyframes[i].timestamp}, {"p", p}, {"q", {q.x(), q.y(), q.z(), q.w()}}});
  }
  data["keyframes"] = keyframes;

  nlohmann::json groundtruth = nlohmann::json::array();
  if (ate) {
    const Sim3d to_estimate = ate->transform.inverse();
    for (Eigen::Index i = 0; i < ate->gt_trajectory.cols(); ++i)
      append_position(groundtruth, to_estimate * Eigen::Vector3d(ate->gt_trajectory.col(i)), unit);
    data["ate"] = {{"rmse_m", ate->error.rmse}, {"scale", ate->scale}, {"pairs", ate->error.count}};
  } else {
    data["ate"] = nullptr;
  }
  data["groundtruth"] = groundtruth;

  const std::size_t total = run.map.size();
  const std::size_t wanted = std::min<std::size_t>(total, static_cast<std::size_t>(std::max(options.max_points, 0)));
  nlohmann::json positions = nlohmann::json::array(), colours = nlohmann::json::array();
  for (std::size_t k = 0; k < wanted; ++k) {
    const std::size_t i = k * total / wanted;  // even spread over the whole cloud
    append_position(positions, run.map.positions[i].cast<double>(), unit);
    const Rgb8 c = run.map.has_colours() ? run.map.colours[i] : Rgb8{180, 180, 180};
    colours.push_back(c.r);
    colours.push_back(c.g);
    colours.push_back(c.b);
  }
  data["points"] = {{"count_total", total}, {"positions", positions}, {"colours", colours}};
  data["frustum"] = {{"size_m", options.frustum_size * trajectory_extent(run.trajectory)},
                     {"fov_deg", options.frustum_fov_deg}, {"camera", nullptr}};
  // The system's camera (summary.json's "camera", written by `dfslam run` since the live viewer):
  // the frustums then have the run's field of view; older run folders fall back to fov_deg.
  const auto camera = run.summary.find("camera");
  if (camera != run.summary.end() && camera->is_object()) {
    bool complete = true;
    for (const char* key : {"fx", "fy", "cx", "cy", "width", "height"})
      complete = complete && camera->contains(key) && (*camera)[key].is_number();
    complete = complete && (*camera)["fx"].get<double>() > 0 && (*camera)["fy"].get<double>() > 0;
    if (complete) data["frustum"]["camera"] = *camera;
  }
  return data;
}

}  // namespace df
