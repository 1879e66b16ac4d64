#pragma once
// Options of the factor-graph back end (src/graph). Defaults are chosen for the incremental keyframe
// map of DESIGN.md section 5; the tests and benchmarks override the few they need.
#include <string>

#include "core/options.h"

namespace df {

struct GraphOptions {
  /// "levenberg_marquardt" (steps accepted by gain ratio, damping adapted) or "gauss_newton"
  /// (every step accepted, as iSAM2 does; reuses the factorisation while nothing is relinearised).
  std::string algorithm = "levenberg_marquardt";
  /// Sparse Cholesky back end (graph/sparse_cholesky.h): block_supernodal (the variables are the
  /// supernodes) is 2–3× faster than CHOLMOD or Eigen on this system's graphs in
  /// bench/bench_graph.cpp (docs/graph.md); the others remain for comparison and other shapes.
  std::string linear_solver = "block_supernodal";
  /// Iterations run by each update() at most (more with optimize()).
  int max_iterations_per_update = 5;
  /// Stop when the error decreases by less than this fraction in one iteration.
  double relative_error_tolerance = 1e-6;
  /// Stop when the step's norm (tangent units: m, rad, code units) is below this.
  double step_tolerance = 1e-8;

  /// [m, rad combined as the norm of (υ, ω)] a pose is relinearised once its estimate has moved
  /// this far (tangent norm) from its linearisation point; 0 relinearises on any move (batch LM).
  /// 5e-3 and 5e-2 rather than 1e-3 and 1e-2: on a generated 150-frame loop `dfslam run` spent a
  /// third of the linearisation time at the same ATE and depth error (docs/slam.md).
  double relinearize_threshold_pose = 5e-3;
  /// [vector units, e.g. code units] the same for real vectors (codes, points). 0.2 rather than
  /// 0.1 (2026-12-21): a generated living room whose map never settles (seed 202) relinearised ~120
  /// factors per iteration and ran at 6.6 frames/s; at 0.2 it runs at 19.9, the seed-11 living room
  /// 20.8 → 25.2, the office 38.4 → 40.8, the corridor 30.7 → 35.7. It costs some accuracy: ATE up on
  /// 9 of 16 sequences (+4 to +25 %, that living room +49 %), down on 6 (docs/slam.md,
  /// "Relinearising codes less often"). 0.05 → 0.1 before had bought 20–26 % on the office loop.
  double relinearize_threshold_vector = 0.2;

  /// Worker threads that linearise and evaluate factors in parallel, one factor per thread at a
  /// time (factors are immutable, graph/factor.h). A factor's own pixel loop then runs on one
  /// thread; with a single factor to do, it may use its own threads. Results do not depend on
  /// this count: every factor's model and error is summed in factor order.
  int threads = 2;

  /// Levenberg–Marquardt: initial damping λ (H + λ·diag(H)) of a changed problem (factors or
  /// variables added or removed); on an unchanged one a call goes on with the λ the last one left.
  double lm_initial_lambda = 1e-5;
  /// Levenberg–Marquardt: λ is kept within [min, max]; past max the iteration gives up.
  double lm_min_lambda = 1e-12;
  double lm_max_lambda = 1e10;
  /// Levenberg–Marquardt: a step is accepted when (actual decrease)/(predicted decrease) exceeds this.
  double lm_min_gain_ratio = 1e-3;
  /// Levenberg–Marquardt: diag(H) is clamped to [min, max] before scaling by λ, so that directions
  /// with no information still get damped.
  double lm_min_diagonal = 1e-6;
  double lm_max_diagonal = 1e32;

  void visit(OptionsVisitor& v) {
    v.field("algorithm", algorithm, "levenberg_marquardt or gauss_newton");
    v.field("linear_solver", linear_solver, "cholmod_supernodal, cholmod_simplicial, eigen_ldlt or block_supernodal");
    v.field("max_iterations_per_update", max_iterations_per_update, "iterations of one update() at most, >= 1", Range::between(1, 100000));
    v.field("relative_error_tolerance", relative_error_tolerance, "stop when the error drops by less than this fraction", Range::at_least(0));
    v.field("step_tolerance", step_tolerance, "stop when the step norm is below this (tangent units)", Range::at_least(0));
    v.field("relinearize_threshold_pose", relinearize_threshold_pose,
            "relinearise a pose once it moved this far (tangent norm, m and rad); 0 = always", Range::at_least(0));
    v.field("relinearize_threshold_vector", relinearize_threshold_vector,
            "relinearise a vector (code, point) once it moved this far (norm); 0 = always", Range::at_least(0));
    v.field("threads", threads, "worker threads linearising and evaluating factors, >= 1", Range::threads());
    v.field("lm_initial_lambda", lm_initial_lambda, "initial Levenberg-Marquardt damping of a changed problem (kept while it is unchanged)", Range::at_least(0));
    v.field("lm_min_lambda", lm_min_lambda, "smallest damping", Range::at_least(0));
    v.field("lm_max_lambda", lm_max_lambda, "largest damping; the iteration gives up beyond it", Range::above(0));
    v.field("lm_min_gain_ratio", lm_min_gain_ratio, "accept a step when actual/predicted decrease exceeds this", Range{0, 1, false, true});
    v.field("lm_min_diagonal", lm_min_diagonal, "diag(H) is clamped to at least this before damping", Range::at_least(0));
    v.field("lm_max_diagonal", lm_max_diagonal, "diag(H) is clamped to at most this before damping", Range::above(0));
  }

  /// Throws UsageError naming the first option out of range.
  void validate() const;
};

}  // namespace df
