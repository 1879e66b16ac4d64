#pragma once
// What `dfslam run` leaves in its output folder (the caller stages the folder and renames it into
// place, so a run that fails or is interrupted never leaves half of it):
//   trajectory.txt      every tracked frame, TUM format, T_wc (lost frames are left out …
//   lost_frames.txt     … and listed here, so a lost frame never looks tracked)
//   keyframes.txt       keyframe poses, TUM format
//   keyframes/NNNNNN_rgb.png    the keyframe's rectified colour image
//   keyframes/NNNNNN_depth.png  its decoded depth, 16-bit, millimetres (0 = none)
//   keyframes/NNNNNN_sigma.png  the depth's standard deviation from the code's marginal covariance, mm
//   map.ply             fused coloured point cloud of every keyframe, with a confidence per point
//   summary.json        counts, timings, evaluation
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "slam/run_evaluation.h"
#include "slam/sequence_runner.h"
#include "slam/system.h"

namespace df {

/// Median and 95th percentile [ms] of a stage's samples (0, 0 when there are none).
struct StageSummary {
  double median = 0, p95 = 0;
  int count = 0;
};
StageSummary summarize_stage(std::vector<double> samples_ms);

/// The summary.json contents.
nlohmann::json run_summary(System& system, const RunReport& report, const std::optional<RunEvaluation>& evaluation);

/// Writes every output into the existing, empty folder `dir`.
void write_run_outputs(const std::string& dir, System& system, const nlohmann::json& summary,
                       const OutputOptions& options);

}  // namespace df
