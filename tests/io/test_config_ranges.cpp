// Ranges declared on options (core/options.h Range): enforced when a file loads, shown in dumps,
// and checked on current values.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/config_file.h"

namespace df {
namespace {

struct Ranged {
  int levels = 4;
  double probability = 0.5;
  double sigma = 1.0;
  int threads = 2;
  void visit(OptionsVisitor& v) {
    v.field("levels", levels, "pyramid levels", Range::between(1, 16));
    v.field("probability", probability, "a chance", Range::probability());
    v.field("sigma", sigma, "a scale", Range::above(0));
    v.field("threads", threads, "threads", Range::threads());
  }
};
struct Top {
  Ranged r;
  void visit(OptionsVisitor& v) { v.section("mod", r, "a module"); }
};

std::string load_error(const std::string& yaml) {
  Top t;
  try {
    load_options_yaml(yaml, "c.yaml", t);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigRanges, ValuesOutsideTheRangeNameFileLineKeyAndRange) {
  EXPECT_EQ(load_error("mod:\n  levels: 0\n"), "c.yaml:2: mod.levels: 0 is out of range; accepted: [1, 16]");
  EXPECT_NE(load_error("mod:\n  probability: 1.5\n").find("mod.probability: 1.5 is out of range; accepted: [0, 1]"),
            std::string::npos);
  EXPECT_NE(load_error("mod:\n  sigma: 0\n").find("accepted: > 0"), std::string::npos);
  EXPECT_NE(load_error("mod:\n  threads: 100000\n").find("accepted: [1, 256]"), std::string::npos);
  EXPECT_NE(load_error("mod:\n  levels: 99999999999\n").find("out of range"), std::string::npos);
  EXPECT_NE(load_error("mod:\n  levels: 2.5\n").find("expected an integer, got '2.5'"), std::string::npos);
}

TEST(ConfigRanges, ValuesAtTheBoundsLoad) {
  Top t;
  load_options_yaml("mod:\n  levels: 16\n  probability: 0\n  sigma: 1e-9\n  threads: 256\n", "c.yaml", t);
  EXPECT_EQ(t.r.levels, 16);
  EXPECT_EQ(t.r.threads, 256);
  EXPECT_DOUBLE_EQ(t.r.probability, 0);
}

TEST(ConfigRanges, DumpShowsTheRange) {
  Top t;
  const std::string yaml = dump_options_yaml(t);
  EXPECT_NE(yaml.find("# accepted: [1, 16]\n  levels: 4"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# accepted: > 0\n  sigma: 1.0"), std::string::npos) << yaml;
}

TEST(ConfigRanges, CheckOnCurrentValues) {
  Top t;
  EXPECT_NO_THROW(check_option_ranges(t));
  t.r.threads = 0;
  try {
    check_option_ranges(t);
    ADD_FAILURE() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("mod.threads: 0 is out of range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace df
