#pragma once
// Options of trajectory and depth evaluation (src/eval). Defaults are the TUM benchmark scripts'
// (associate.py, evaluate_ate.py, evaluate_rpe.py), so that our numbers and theirs agree.
#include <string>

#include "core/options.h"

namespace df {

struct EvalOptions {
  // Association of estimate and ground-truth stamps (associate.py).
  double max_time_difference = 0.02;  ///< [s] pairs need |t_gt − (t_est + offset)| < this
  double time_offset = 0;             ///< [s] added to the estimate's timestamps
  double estimate_scale = 1;          ///< multiplies the estimate's positions before alignment

  // Absolute trajectory error.
  std::string alignment = "se3";  ///< se3 (Horn, rigid) | sim3 (Umeyama with scale) | none

  // Relative pose error (evaluate_rpe.py --fixed_delta).
  double rpe_delta = 1;              ///< pose pair spacing, in rpe_delta_unit
  std::string rpe_delta_unit = "s";  ///< s (seconds) | f (frames)

  // Depth maps.
  double depth_scale = 1;                      ///< factor on estimated depths, e.g. ATE's Sim3 scale
  std::string depth_scale_alignment = "none";  ///< none | lsq | median (see eval/depth_metrics.h)
  double depth_min = 0;                        ///< [m] ground truth below is ignored
  double depth_max = 0;                        ///< [m] ground truth above is ignored; 0: no limit
  double depth_units_per_metre = 5000;         ///< 16-bit depth PNG units (TUM: 5000 per metre)

  // Trajectory plot.
  int plot_width = 900;    ///< [px]
  int plot_height = 1100;  ///< [px]

  void visit(OptionsVisitor& v) {
    v.field("max_time_difference", max_time_difference,
            "[s] largest estimate-ground truth time difference paired (TUM: 0.02)", Range::above(0));
    v.field("time_offset", time_offset, "[s] added to the estimate's timestamps before pairing (TUM: 0)");
    v.field("estimate_scale", estimate_scale,
            "factor on the estimate's positions before alignment, > 0 (TUM --scale: 1)", Range::above(0));
    v.field("alignment", alignment,
            "ATE alignment of the estimate onto the ground truth: se3 (Horn, as TUM), sim3 (Umeyama with "
            "scale, for monocular estimates) or none");
    v.field("rpe_delta", rpe_delta, "RPE pose pair spacing, > 0, in rpe_delta_unit (TUM: 1)", Range::above(0));
    v.field("rpe_delta_unit", rpe_delta_unit, "RPE spacing unit: s (seconds, TUM) or f (frames)");
    v.field("depth_scale", depth_scale,
            "factor on estimated depths before any scale alignment, > 0 (e.g. the Sim3 scale of `eval ate`, "
            "as the paper scales depth maps by the trajectory's scale)", Range::above(0));
    v.field("depth_scale_alignment", depth_scale_alignment,
            "scale of each estimated depth map before its metrics: none (metric estimates, or a scale "
            "given on the command line), lsq (least squares) or median (ratio of medians)");
    v.field("depth_min", depth_min, "[m] pixels whose ground truth is below this are ignored, >= 0", Range::at_least(0));
    v.field("depth_max", depth_max, "[m] pixels whose ground truth is above this are ignored; 0: no limit", Range::at_least(0));
    v.field("depth_units_per_metre", depth_units_per_metre, "units per metre of 16-bit depth PNGs (TUM: 5000)", Range::above(0));
    v.field("plot_width", plot_width, "[px] width of the trajectory plot, >= 400", Range::between(400, 20000));
    v.field("plot_height", plot_height, "[px] height of the trajectory plot, >= 500", Range::between(500, 20000));
  }
};

/// Throws UsageError naming the option (`eval.KEY`) when a value is out of its range or not one
/// of its choices.
void validate(const EvalOptions& options);

}  // namespace df
