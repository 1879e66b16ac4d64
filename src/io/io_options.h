#pragma once
// Options of the dataset readers (src/io). Defaults follow the datasets' own tools and
// documentation; each is explained where it is used.
#include <string>

#include "core/options.h"

namespace df {

struct IoOptions {
  /// [s] TUM: colour and depth frames are paired only when |t_colour − (t_depth + offset)| is
  /// strictly below this (associate.py --max_difference).
  double depth_max_time_difference = 0.02;
  /// [s] TUM: added to the depth timestamps before pairing (associate.py --offset).
  double depth_time_offset = 0.0;
  /// [s] A ground-truth pose is interpolated at a frame's time only when the samples just before
  /// and just after it are each at most this far from the frame (motion capture runs at 100 Hz or
  /// more, so a wider gap means the tracker lost the camera there).
  double groundtruth_max_gap = 0.05;
  /// [frames/s] Image folders whose file names are not all numbers are timed index / fps.
  double image_folder_fps = 30.0;
  /// [s per unit] Image folders whose file names are all numbers are timed stem × this
  /// (1 for names in seconds, 1e-9 for nanoseconds as EuRoC names its images).
  double image_folder_stem_unit = 1.0;
  /// [frames/s] ScanNet exports carry no timestamps; frame N is timed N / fps (the sensor's 30 Hz).
  double scannet_fps = 30.0;
  /// [frames/s] Video files that report no frame rate and no position are timed index / fps.
  double video_fps = 30.0;
  /// EuRoC: which camera folder of mav0 to read (cam0 is the left camera).
  std::string euroc_camera = "cam0";

  void visit(OptionsVisitor& v) {
    v.field("depth_max_time_difference", depth_max_time_difference,
            "[s] largest colour-depth time difference paired (TUM associate.py: 0.02)", Range::at_least(0));
    v.field("depth_time_offset", depth_time_offset,
            "[s] added to depth timestamps before pairing (TUM associate.py --offset: 0)");
    v.field("groundtruth_max_gap", groundtruth_max_gap,
            "[s] ground truth is interpolated only between samples at most this far from the frame", Range::at_least(0));
    v.field("image_folder_fps", image_folder_fps,
            "[frames/s] timing of image folders whose file names are not numbers", Range::above(0));
    v.field("image_folder_stem_unit", image_folder_stem_unit,
            "[s] time of one unit of numeric image file names (1e-9 for nanoseconds)", Range::above(0));
    v.field("scannet_fps", scannet_fps, "[frames/s] ScanNet frame N is at time N / fps", Range::above(0));
    v.field("video_fps", video_fps, "[frames/s] fallback for videos that report no frame rate", Range::above(0));
    v.field("euroc_camera", euroc_camera, "EuRoC camera folder under mav0 (cam0 = left)");
  }

  /// Throws UsageError naming the first option out of range.
  void validate() const;
};

}  // namespace df
