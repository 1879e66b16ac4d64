#include "viz/live_publisher.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "viz/colour_map.h"

namespace df {
namespace {

double rounded(double value, double unit) { return std::round(value / unit) * unit; }

std::string frame_jpeg(const ImageRgb8& colour, int max_width, int quality) {
  const cv::Mat rgb(colour.height(), colour.width(), CV_8UC3, const_cast<Rgb8*>(colour.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  if (colour.width() > max_width) {
    const int height = std::max(1, colour.height() * max_width / colour.width());
    cv::resize(bgr, bgr, {max_width, height}, 0, 0, cv::INTER_AREA);
  }
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

const char* to_string(LiveFrameState state) {
  switch (state) {
    case LiveFrameState::kTracked: return "tracked";
    case LiveFrameState::kLost: return "lost";
    case LiveFrameState::kRelocalised: return "relocalised";
    case LiveFrameState::kKeyframe: return "keyframe";
    case LiveFrameState::kOneWay: return "one_way";
  }
  return "?";
}

std::string encode_live_cloud(const LiveCloud& cloud) {
  static_assert(sizeof(float) == 4, "float32 points");
  const std::uint32_t n = static_cast<std::uint32_t>(cloud.size());
  std::string body(4 + std::size_t(n) * 15, '\0');
  // x86 and ARM Linux are little-endian, as the page's DataView reads it.
  std::memcpy(body.data(), &n, 4);
  std::memcpy(body.data() + 4, cloud.xyz.data(), std::size_t(n) * 12);
  std::memcpy(body.data() + 4 + std::size_t(n) * 12, cloud.rgb.data(), std::size_t(n) * 3);
  return body;
}

LivePublisher::LivePublisher(ResourceStore& store, const LiveViewOptions& options) : store_(store), options_(options) {}

void LivePublisher::publish(const LiveUpdate& u) {
  LivePublishStats sent;
  const double unit = std::pow(10.0, -options_.position_decimals);

  if (!u.new_frames.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const LiveFrame& f : u.new_frames) {
      nlohmann::json row = {f.id, f.timestamp, f.keyframe};
      for (int k = 0; k < 3; ++k) row.push_back(rounded(f.t_kc[k], unit));
      row.push_back(to_string(f.state));
      rows.push_back(std::move(row));
    }
    char path[48];
    std::snprintf(path, sizeof path, "/live/frames/%06d.json", frame_chunks_++);
    std::string body = rows.dump();
    sent.frames += body.size();
    store_.put(path, "application/json", std::move(body));
  }

  for (const auto& [id, cloud] : u.clouds) {
    std::string body = encode_live_cloud(cloud);
    sent.clouds += body.size();
    ++sent.clouds_sent;
    store_.put("/live/clouds/" + std::to_string(id) + ".bin", "application/octet-stream", std::move(body));
  }

  nlohmann::json images = nlohmann::json::object();
  if (u.current_frame) {
    std::string body = frame_jpeg(*u.current_frame, options_.frame_width, options_.frame_jpeg_quality);
    sent.images += body.size();
    store_.put("/live/frame.jpg", "image/jpeg", std::move(body));
  }
  if (u.depth) {
    ColourMapRange range;
    std::string body = colour_map_png(*u.depth, ColourMap::kTurbo, false, "depth [m]", options_.png_compression, &range);
    sent.images += body.size();
    store_.put("/live/depth.png", "image/png", std::move(body));
    images["depth"] = {{"keyframe", u.depth_keyframe}, {"low_m", range.low}, {"high_m", range.high}};
  }
  if (u.sigma) {
    ColourMapRange range;
    std::string body =
        colour_map_png(*u.sigma, ColourMap::kInferno, true, "depth sigma [m]", options_.png_compression, &range);
    sent.images += body.size();
    store_.put("/live/sigma.png", "image/png", std::move(body));
    images["sigma"] = {{"keyframe", u.depth_keyframe}, {"low_m", range.low}, {"high_m", range.high}};
  }

  nlohmann::json keyframes = nlohmann::json::array();
  for (const LiveKeyframe& k : u.keyframes) {
    const Eigen::Vector3d p = k.T_wk.translation();
    const Eigen::Quaterniond q = k.T_wk.quaternion();
    keyframes.push_back({k.id, k.version, rounded(p.x(), unit), rounded(p.y(), unit), rounded(p.z(), unit),
                         rounded(q.x(), 1e-6), rounded(q.y(), 1e-6), rounded(q.z(), 1e-6), rounded(q.w(), 1e-6)});
  }
  nlohmann::json edges = nullptr;
  if (u.edges) {
    edges = nlohmann::json::array();
    for (const LiveEdge& e : *u.edges) edges.push_back({e.i, e.j, e.kind});
  }
  nlohmann::json groundtruth = nlohmann::json::array();
  for (const Eigen::Vector3d& p : u.groundtruth)
    for (int k = 0; k < 3; ++k) groundtruth.push_back(rounded(p[k], unit));
  const PinholeCamera& c = u.camera;
  nlohmann::json state = {
      {"update", updates_ + 1},
      {"phase", u.phase},
      {"camera", {{"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}, {"width", c.width}, {"height", c.height}}},
      {"numbers", u.numbers.is_null() ? nlohmann::json::object() : u.numbers},
      {"stages", u.stages.is_null() ? nlohmann::json::object() : u.stages},
      {"keyframes", keyframes},
      {"edges", edges},
      {"groundtruth", groundtruth},
      {"frame_chunks", frame_chunks_},
      {"current", {{"frame", u.current_frame_id}, {"state", to_string(u.current_state)}}},
      {"images", images},
      {"poll_ms", options_.poll_ms},
      {"frustum_size", options_.frustum_size},
  };
  std::string body = state.dump();
  sent.state = body.size();
  // Last: a client that sees this state's version also sees every resource it refers to.
  store_.put("/live/state.json", "application/json", std::move(body));

  last_ = sent;
  total_.state += sent.state;
  total_.frames += sent.frames;
  total_.clouds += sent.clouds;
  total_.images += sent.images;
  total_.clouds_sent += sent.clouds_sent;
  bytes_total_ += sent.total();
  ++updates_;
}

}  // namespace df
