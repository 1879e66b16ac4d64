// The factor options are all reachable through one visit (one YAML section per factor).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "factors/factor_options.h"

namespace df {
namespace {

class ListingVisitor : public OptionsVisitor {
 public:
  std::set<std::string> names;
  void field(const char* name, bool&, const char*) override { add(name); }
  void field(const char* name, int&, const char*) override { add(name); }
  void field(const char* name, double&, const char*) override { add(name); }
  void field(const char* name, std::string&, const char*) override { add(name); }

 protected:
  void begin_section(const char* name, const char*) override { prefix_ = std::string(name) + "."; }
  void end_section() override { prefix_.clear(); }

 private:
  void add(const char* name) { EXPECT_TRUE(names.insert(prefix_ + name).second) << name; }
  std::string prefix_;
};

TEST(FactorOptions, EveryFieldIsVisitedOnce) {
  FactorOptions o;
  ListingVisitor v;
  o.visit(v);
  for (const char* name : {"photometric.huber_delta", "photometric.threads", "photometric.uncertainty_power", "photometric.pixel_share",
                           "geometric.samples", "geometric.resample", "geometric.seed", "reprojection.cauchy_scale",
                           "code_prior.sigma", "code_prior.scale_sigma", "pose_prior.sigma_rotation", "photometric.mask_occlusions",
                           "photometric.occlusion_tolerance"})
    EXPECT_EQ(v.names.count(name), 1u) << name;
  EXPECT_EQ(v.names.size(), 24u);
}

TEST(FactorOptions, DefaultsAreTheDocumentedOnes) {
  const FactorOptions o;
  EXPECT_EQ(o.photometric.threads, 2);
  EXPECT_EQ(o.photometric.uncertainty_power, 0);
  EXPECT_DOUBLE_EQ(o.photometric.huber_delta, 0.1);
  EXPECT_DOUBLE_EQ(o.photometric.pixel_share, 0.35);
  EXPECT_FALSE(o.photometric.mask_occlusions);
  EXPECT_DOUBLE_EQ(o.photometric.occlusion_tolerance, 0.1);
  EXPECT_EQ(o.geometric.samples, 1000);
  EXPECT_FALSE(o.geometric.resample);
  EXPECT_DOUBLE_EQ(o.code_prior.sigma, 2.0);
  EXPECT_DOUBLE_EQ(o.code_prior.scale_sigma, 0.003);
  // Level 0 (256×192) on both threads, coarser levels on one.
  EXPECT_EQ(o.photometric.threads_for(256 * 192), 2);
  EXPECT_EQ(o.photometric.threads_for(128 * 96), 1);
}

}  // namespace
}  // namespace df
