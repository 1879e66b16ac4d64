#pragma once
// The numbers the DeepFactors paper publishes (paper/deepfactors-paper.tex, Tables I–III), keyed
// by a sequence id that suite files give as `paper:`. They are facts from the paper, shown beside
// ours; nothing here is measured.
#include <optional>
#include <string>
#include <vector>

namespace df::bench {

/// Table I (factor ablation on ScanNet): ATE RMSE [m], absrel, pc110 [%] per factor set.
struct PublishedAblation {
  std::string id, factors;
  double ate_m, absrel, pc110_percent;
};
/// Table II: percentage of keyframe pixels whose depth is within 10 % of the truth.
struct PublishedDepth {
  std::string id;
  double deepfactors, cnn_slam;  ///< [%]
};
/// Table III: ATE RMSE [m] on TUM fr1.
struct PublishedTrajectory {
  std::string id;
  double deepfactors, cnn_slam, deeptam, codeslam;  ///< [m]
};

const std::vector<PublishedAblation>& published_ablation();
const std::vector<PublishedDepth>& published_depth();
const std::vector<PublishedTrajectory>& published_trajectory();

/// Whether `id` appears in any table (suite files may name only these).
bool is_published_id(const std::string& id);
/// Every id, comma-separated (for error messages).
std::string published_ids();

std::optional<PublishedDepth> find_published_depth(const std::string& id);
std::optional<PublishedTrajectory> find_published_trajectory(const std::string& id);
std::optional<PublishedAblation> find_published_ablation(const std::string& id, const std::string& factors);

}  // namespace df::bench
