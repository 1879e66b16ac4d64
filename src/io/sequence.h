#pragma once
// One interface over every input the system reads: datasets on disk (TUM RGB-D, ICL-NUIM,
// EuRoC MAV, ScanNet exports, image folders), video files and live cameras. Datasets are
// indexed (size, per-frame metadata without loading images, random access); videos and cameras
// are streams. Every kind supports next(), so a consumer can treat all of them alike.
//
// Conventions (DESIGN.md section 3): timestamps in seconds; ground truth is T_wc (camera to world)
// in metres, of the colour camera; depth in metres with 0 = no measurement; pixel (0, 0) is the
// centre of the top-left pixel.
#include <cstddef>
#include <optional>
#include <string>

#include "core/camera_model.h"
#include "core/image.h"
#include "core/se3.h"

namespace df {

enum class DatasetKind { kTum, kIclNuim, kEuroc, kScanNet, kImageFolder, kVideo, kCamera };

/// "tum", "icl", "euroc", "scannet", "images", "video", "camera" (the names --kind accepts).
std::string to_string(DatasetKind kind);
/// Inverse of to_string (also accepts "icl-nuim" and "image-folder"); throws UsageError listing
/// the valid names.
DatasetKind dataset_kind_from_string(const std::string& name);

/// The cameras of a sequence.
struct Calibration {
  CameraModel colour;  ///< the colour (or grayscale) camera; its size is the frames' size
  /// The depth sensor's camera when depth images are not registered to the colour camera
  /// (ScanNet); empty when depth pixel (x, y) matches colour pixel (x, y).
  std::optional<CameraModel> depth;
  std::string source;  ///< where the calibration came from (a file, or a named preset), for reports

  const CameraModel& depth_camera() const { return depth ? *depth : colour; }
};

/// What is known about an indexed frame without loading its images.
struct FrameInfo {
  int index = 0;             ///< 0-based position in the sequence
  double timestamp = 0;      ///< [s] (ICL-NUIM: the release's frame number, see icl_nuim_dataset.h)
  std::string colour_path;   ///< the colour image file
  std::string depth_path;    ///< the depth image file; empty when the frame has no depth
  std::optional<SE3d> T_wc;  ///< ground-truth pose of the colour camera, camera to world [m]

  bool has_depth() const { return !depth_path.empty(); }
  bool has_ground_truth() const { return T_wc.has_value(); }
};

/// A loaded frame.
struct Frame {
  int index = 0;
  double timestamp = 0;         ///< [s]
  ImageRgb8 colour;             ///< grayscale sources are replicated to R = G = B
  std::optional<ImageF> depth;  ///< [m], 0 = invalid, in calibration().depth_camera()
  std::optional<SE3d> T_wc;     ///< ground truth, camera to world [m]
};

class Sequence {
 public:
  virtual ~Sequence() = default;

  virtual DatasetKind kind() const = 0;
  /// The path (or "camera:N") it was opened from.
  virtual const std::string& source() const = 0;
  virtual const Calibration& calibration() const = 0;
  /// True for live cameras: frames arrive in real time and are lost if not taken.
  virtual bool is_live() const = 0;
  /// True when size(), info() and load() are available (datasets on disk).
  virtual bool is_indexed() const = 0;

  /// Number of frames. Indexed sequences only (std::logic_error otherwise).
  virtual std::size_t size() const;
  /// Metadata of frame i < size(). Indexed sequences only; std::out_of_range for a bad i.
  virtual const FrameInfo& info(std::size_t i) const;
  /// Loads frame i < size(); throws InputError naming the file when an image is missing,
  /// unreadable or not of the calibration's size. Indexed sequences only.
  virtual Frame load(std::size_t i) const;
  /// load(i) without the depth image (what a monocular run reads); by default load(i).
  virtual Frame load_colour(std::size_t i) const { return load(i); }

  /// The next frame in order, or nullopt at the end (a camera ends only when it fails).
  /// Indexed sequences start at frame 0 and load() each frame in turn.
  virtual std::optional<Frame> next() = 0;
};

}  // namespace df
