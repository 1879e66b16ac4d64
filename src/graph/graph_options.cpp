#include "graph/graph_options.h"

#include "core/error.h"
#include "graph/sparse_cholesky.h"

namespace df {

void GraphOptions::validate() const {
  auto fail = [](const std::string& name, const std::string& what) {
    throw UsageError("graph." + name + ": " + what);
  };
  if (algorithm != "levenberg_marquardt" && algorithm != "gauss_newton")
    fail("algorithm", "must be levenberg_marquardt or gauss_newton, not '" + algorithm + "'");
  try {
    parse_cholesky_backend(linear_solver);
  } catch (const std::invalid_argument& e) {
    fail("linear_solver", e.what());
  }
  if (max_iterations_per_update < 1) fail("max_iterations_per_update", "must be >= 1");
  if (relative_error_tolerance < 0) fail("relative_error_tolerance", "must be >= 0");
  if (step_tolerance < 0) fail("step_tolerance", "must be >= 0");
  if (relinearize_threshold_pose < 0) fail("relinearize_threshold_pose", "must be >= 0");
  if (relinearize_threshold_vector < 0) fail("relinearize_threshold_vector", "must be >= 0");
  if (threads < 1) fail("threads", "must be >= 1");
  if (!(lm_min_lambda > 0) || !(lm_max_lambda >= lm_min_lambda)) fail("lm_min_lambda", "need 0 < min <= max");
  if (!(lm_initial_lambda >= lm_min_lambda && lm_initial_lambda <= lm_max_lambda))
    fail("lm_initial_lambda", "must lie within [lm_min_lambda, lm_max_lambda]");
  if (!(lm_min_gain_ratio >= 0 && lm_min_gain_ratio < 1)) fail("lm_min_gain_ratio", "must be in [0, 1)");
  if (!(lm_min_diagonal > 0) || !(lm_max_diagonal >= lm_min_diagonal)) fail("lm_min_diagonal", "need 0 < min <= max");
}

}  // namespace df
