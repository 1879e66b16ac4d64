#include "apps/bench/published.h"

namespace df::bench {

// Copied from paper/deepfactors-paper.tex. Table I's "combined" is our factor set "all".
const std::vector<PublishedAblation>& published_ablation() {
  static const std::vector<PublishedAblation> t = {
      {"scannet/scene0565_00", "pho", 0.128, 0.108, 57.56},  {"scannet/scene0565_00", "pho+rep", 0.112, 0.104, 59.80},
      {"scannet/scene0565_00", "pho+geo", 0.115, 0.103, 59.75}, {"scannet/scene0565_00", "all", 0.114, 0.102, 60.13},
      {"scannet/scene0084_00", "pho", 0.131, 0.085, 69.14},  {"scannet/scene0084_00", "pho+rep", 0.074, 0.082, 71.05},
      {"scannet/scene0084_00", "pho+geo", 0.120, 0.081, 71.81}, {"scannet/scene0084_00", "all", 0.061, 0.077, 73.66},
      {"scannet/scene0606_02", "pho", 0.089, 0.214, 37.22},  {"scannet/scene0606_02", "pho+rep", 0.071, 0.201, 39.39},
      {"scannet/scene0606_02", "pho+geo", 0.067, 0.168, 44.45}, {"scannet/scene0606_02", "all", 0.066, 0.162, 46.16},
  };
  return t;
}

const std::vector<PublishedDepth>& published_depth() {
  // tum/seq1..3 of the paper: fr3 long_office_household, nostructure_texture_near_withloop,
  // structure_texture_far.
  static const std::vector<PublishedDepth> t = {
      {"icl/office0", 30.17, 19.41},
      {"icl/office1", 20.16, 29.15},
      {"icl/living0", 20.44, 12.84},
      {"icl/living1", 20.86, 13.04},
      {"tum/fr3_long_office_household", 29.33, 12.48},
      {"tum/fr3_nostructure_texture_near_withloop", 16.92, 24.08},
      {"tum/fr3_structure_texture_far", 51.85, 27.40},
  };
  return t;
}

const std::vector<PublishedTrajectory>& published_trajectory() {
  static const std::vector<PublishedTrajectory> t = {
      {"tum/fr1_360", 0.142, 0.500, 0.116, 0.165},  {"tum/fr1_desk", 0.119, 0.095, 0.078, 0.654},
      {"tum/fr1_desk2", 0.091, 0.115, 0.055, 0.181}, {"tum/fr1_rpy", 0.047, 0.261, 0.052, 0.078},
      {"tum/fr1_xyz", 0.064, 0.206, 0.054, 0.170},
  };
  return t;
}

bool is_published_id(const std::string& id) {
  for (const auto& r : published_ablation())
    if (r.id == id) return true;
  return find_published_depth(id).has_value() || find_published_trajectory(id).has_value();
}

std::string published_ids() {
  std::string s;
  auto add = [&](const std::string& id) {
    if (s.find(id) == std::string::npos) s += (s.empty() ? "" : ", ") + id;
  };
  for (const auto& r : published_ablation()) add(r.id);
  for (const auto& r : published_depth()) add(r.id);
  for (const auto& r : published_trajectory()) add(r.id);
  return s;
}

std::optional<PublishedDepth> find_published_depth(const std::string& id) {
  for (const auto& r : published_depth())
    if (r.id == id) return r;
  return std::nullopt;
}
std::optional<PublishedTrajectory> find_published_trajectory(const std::string& id) {
  for (const auto& r : published_trajectory())
    if (r.id == id) return r;
  return std::nullopt;
}
std::optional<PublishedAblation> find_published_ablation(const std::string& id, const std::string& factors) {
  for (const auto& r : published_ablation())
    if (r.id == id && r.factors == factors) return r;
  return std::nullopt;
}

}  // namespace df::bench
