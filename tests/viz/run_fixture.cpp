#include "run_fixture.h"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/image.h"
#include "core/trajectory.h"
#include "io/depth_png.h"
#include "io/image_file.h"
#include "io/ply_file.h"
#include "io/trajectory_file.h"

namespace df::test {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

RunFixture::RunFixture() {
  std::random_device device;
  root = std::filesystem::temp_directory_path() / ("dfslam_viz_" + std::to_string(device()));
  run_dir = root / "run";
  source = root / "seq";
  std::filesystem::create_directories(run_dir / "keyframes");
  std::filesystem::create_directories(source);

  Trajectory estimate, truth, keyframes;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * M_PI * i / 40, t = 0.1 * i;
    const Eigen::Vector3d p(std::cos(a), 0.1 * std::sin(3 * a), std::sin(a));
    truth.push_back({t, SE3d(Eigen::Quaterniond::Identity(), 2.0 * p + Eigen::Vector3d(1, 2, 3))});
    estimate.push_back({t, SE3d(Eigen::Quaterniond::Identity(), p)});
    if (i % 10 == 0) keyframes.push_back(estimate.back());
  }
  write_tum_trajectory(run_dir / "trajectory.txt", estimate);
  write_tum_trajectory(run_dir / "keyframes.txt", keyframes);
  write_tum_trajectory(source / "groundtruth.txt", truth);
  write_text(run_dir / "lost_frames.txt", "# frames that were not tracked: index timestamp reason\n");

  PointCloud cloud;
  for (int i = 0; i < 500; ++i) {
    cloud.positions.emplace_back(std::cos(i * 0.1f), 0.5f, std::sin(i * 0.1f));
    cloud.colours.push_back({static_cast<std::uint8_t>(i % 256), 100, 200});
    cloud.confidence.push_back(0.5f);
  }
  write_ply((run_dir / "map.ply").string(), cloud);
  for (int k = 0; k < 4; ++k) {
    char stem[16];
    std::snprintf(stem, sizeof stem, "%06d", k);
    ImageRgb8 rgb(64, 48, Rgb8{120, 130, 140});
    ImageF depth(64, 48, 1.5f), sigma(64, 48, 0.05f);
    depth(3, 3) = 0;  // one pixel without depth
    write_png((run_dir / "keyframes" / (std::string(stem) + "_rgb.png")).string(), rgb);
    write_depth_png((run_dir / "keyframes" / (std::string(stem) + "_depth.png")).string(), depth, 1000);
    write_depth_png((run_dir / "keyframes" / (std::string(stem) + "_sigma.png")).string(), sigma, 1000);
  }
  write_text(run_dir / "summary.json", R"({
  "frames": 40, "keyframes": 4, "one_way_frames": 7, "lost": 0, "relocalised": 1, "dropped": 0,
  "loops_local": 2, "wall_s": 8.0, "fps": 5.0, "mode": "offline", "factors": "pho+rep",
  "source": ")" + source.string() + R"(",
  "timing_ms": {"track": {"median": 8.2, "p95": 15.1, "count": 40},
                "network": {"median": 140.0, "p95": 350.0, "count": 4},
                "features": {"median": 0, "p95": 0, "count": 0}}
})");
}

RunFixture::~RunFixture() {
  std::error_code ignored;
  std::filesystem::remove_all(root, ignored);
}

}  // namespace df::test
