#include "slam/frame.h"

#include "core/error.h"
#include "core/image_ops.h"
#include "core/pyramid.h"

namespace df {
namespace {

/// Share of a 32×24 grid of network pixels whose ray lands inside the input image.
double coverage(const CameraModel& input, const PinholeCamera& target) {
  int inside = 0, total = 0;
  for (int gy = 0; gy < 24; ++gy)
    for (int gx = 0; gx < 32; ++gx) {
      const Eigen::Vector2d px((gx + 0.5) * target.width / 32.0 - 0.5, (gy + 0.5) * target.height / 24.0 - 0.5);
      const Eigen::Vector3d ray = target.unproject_ray(px);
      const Eigen::Vector2d q = input.project(ray);
      ++total;
      inside += input.pinhole.in_image(q);
    }
  return double(inside) / total;
}

}  // namespace

FramePipeline::FramePipeline(const CameraModel& input, const PinholeCamera& network_camera, int levels,
                             const std::string& source)
    : rectifier_(input, network_camera), levels_(levels) {
  if (levels < 1) throw UsageError("frame pipeline: pyramid levels must be >= 1");
  const double share = coverage(input, network_camera);
  if (share < 0.5)
    throw InputError(source, "the camera (" + std::to_string(input.pinhole.width) + "x" +
                                 std::to_string(input.pinhole.height) + ", fx " + std::to_string(input.pinhole.fx) +
                                 ") covers only " + std::to_string(int(100 * share)) +
                                 "% of the network camera's view; the calibration does not match the images or the "
                                 "lens is far narrower than the network was trained for");
}

std::shared_ptr<const SlamFrame> FramePipeline::process(int id, double timestamp, const ImageRgb8& colour,
                                                        const std::string& what) const {
  const PinholeCamera& in = rectifier_.input().pinhole;
  if (colour.width() != in.width || colour.height() != in.height)
    throw InputError(what, "image is " + std::to_string(colour.width()) + "x" + std::to_string(colour.height()) +
                               " but the calibration says " + std::to_string(in.width) + "x" +
                               std::to_string(in.height));
  auto f = std::make_shared<SlamFrame>();
  f->id = id;
  f->timestamp = timestamp;
  f->colour = rectifier_.rectify(colour);
  f->pyramid = build_pyramid(to_gray_float(f->colour), levels_);
  return f;
}

ImageF FramePipeline::depth(const ImageF& sensor_depth, const CameraModel& depth_camera) const {
  return rectifier_.rectify_depth(sensor_depth, depth_camera);
}

}  // namespace df
