// The suite parser: good files give the entries, bad ones an InputError naming the file, the
// line and what is wrong.
#include <gtest/gtest.h>

#include "apps/bench/suite.h"
#include "core/error.h"

namespace df::bench {
namespace {

const char* kGood = R"(name: t
data_root: /data
tables: {depth: full, trajectory: fast}
sequences:
  - name: wall
    synth: {scene: textured_wall, motion: xyz, frames: 30, seed: 3}
  - name: desk
    dataset: tum/fr1_desk
    kind: tum
    paper: tum/fr1_desk
    hz: 30
    max_frames: 100
configurations:
  - name: fast
    factors: pho+rep
  - name: full
    factors: all
    connections: 2
    options: {slam: {mapping: {coarsest_level: 1}}}
bounds:
  - {metric: ate_rmse_m, max: 0.05}
  - metric: depth_pc110
    min: 0.5
    sequence: wall
    configuration: full
)";

TEST(SuiteParser, ReadsSequencesAndConfigurations) {
  const Suite s = parse_suite(kGood, "good.yaml");
  EXPECT_EQ(s.name, "t");
  ASSERT_EQ(s.sequences.size(), 2u);
  EXPECT_TRUE(s.sequences[0].generated);
  EXPECT_EQ(s.sequences[0].spec.scene, "textured_wall");
  EXPECT_EQ(s.sequences[0].spec.frames, 30);
  EXPECT_EQ(s.sequences[0].spec.size, "320x240") << "generated sequences default to the network camera's size";
  EXPECT_FALSE(s.sequences[1].generated);
  EXPECT_EQ(s.sequences[1].path, "/data/tum/fr1_desk");
  EXPECT_EQ(s.sequences[1].paper, "tum/fr1_desk");
  EXPECT_EQ(s.sequences[1].max_frames, 100);
  EXPECT_EQ(s.sequences[1].line, 7);
  ASSERT_EQ(s.configurations.size(), 2u);
  EXPECT_EQ(s.configurations[1].factors, "all");
  EXPECT_EQ(s.configurations[1].connections.value_or(0), 2);
  EXPECT_NE(s.configurations[1].options_yaml.find("coarsest_level"), std::string::npos);
  EXPECT_EQ(s.configurations[1].options_line, 19);
  EXPECT_EQ(s.depth_configuration, "full");
  EXPECT_EQ(s.trajectory_configuration, "fast");
  ASSERT_EQ(s.bounds.size(), 2u);
  EXPECT_EQ(s.bounds[0].metric, "ate_rmse_m");
  EXPECT_TRUE(s.bounds[0].is_max);
  EXPECT_DOUBLE_EQ(s.bounds[0].limit, 0.05);
  EXPECT_EQ(s.bounds[0].sequence, "") << "no sequence: every sequence";
  EXPECT_EQ(s.bounds[0].configuration, "");
  EXPECT_EQ(s.bounds[0].line, 21);
  EXPECT_FALSE(s.bounds[1].is_max);
  EXPECT_DOUBLE_EQ(s.bounds[1].limit, 0.5);
  EXPECT_EQ(s.bounds[1].sequence, "wall");
  EXPECT_EQ(s.bounds[1].configuration, "full");
  EXPECT_EQ(s.bounds[1].line, 22);
}

TEST(SuiteParser, DataRootOverrideWins) {
  EXPECT_EQ(parse_suite(kGood, "good.yaml", "/mnt").sequences[1].path, "/mnt/tum/fr1_desk");
}

/// The message of the InputError that parsing `yaml` throws, or "" when it does not throw.
std::string error_of(const std::string& yaml, int* line = nullptr) {
  try {
    parse_suite(yaml, "bad.yaml");
  } catch (const InputError& e) {
    if (line) *line = e.line();
    EXPECT_EQ(e.file(), "bad.yaml");
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(SuiteParser, UnknownKeyNamesItsLine) {
  int line = 0;
  const std::string msg = error_of(replace(kGood, "    hz: 30\n", "    hertz: 30\n"), &line);
  EXPECT_EQ(line, 11) << msg;
  EXPECT_NE(msg.find("hertz"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
}

TEST(SuiteParser, BadValuesNameTheirLines) {
  int line = 0;
  EXPECT_NE(error_of(replace(kGood, "factors: all", "factors: everything"), &line).find("everything"), std::string::npos);
  EXPECT_EQ(line, 17);
  EXPECT_NE(error_of(replace(kGood, "paper: tum/fr1_desk", "paper: tum/fr1_floor"), &line).find("fr1_floor"),
            std::string::npos);
  EXPECT_EQ(line, 10);
  EXPECT_NE(error_of(replace(kGood, "frames: 30", "frames: many"), &line).find("many"), std::string::npos);
  EXPECT_EQ(line, 6);
  EXPECT_NE(error_of(replace(kGood, "scene: textured_wall", "scene: castle"), &line), "");
  EXPECT_EQ(line, 6);
  EXPECT_NE(error_of(replace(kGood, "connections: 2", "connections: 0"), &line), "");
  EXPECT_EQ(line, 18);
  EXPECT_NE(error_of(replace(kGood, "trajectory: fast", "trajectory: slow"), &line).find("slow"), std::string::npos);
  EXPECT_EQ(line, 3);
}

TEST(SuiteParser, BadBoundsNameTheirLines) {
  int line = 0;
  std::string msg = error_of(replace(kGood, "    configuration: full\n", "    config: full\n"), &line);
  EXPECT_NE(msg.find("unknown key 'config'"), std::string::npos) << msg;
  EXPECT_EQ(line, 25);
  msg = error_of(replace(kGood, "metric: depth_pc110", "metric: depth_pc120"), &line);
  EXPECT_NE(msg.find("unknown metric 'depth_pc120'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("depth_pc110"), std::string::npos) << "the message lists the metrics: " << msg;
  EXPECT_EQ(line, 22);
  msg = error_of(replace(kGood, "sequence: wall", "sequence: floor"), &line);
  EXPECT_NE(msg.find("no sequence named 'floor'"), std::string::npos) << msg;
  EXPECT_EQ(line, 24);
  msg = error_of(replace(kGood, "configuration: full", "configuration: slow"), &line);
  EXPECT_NE(msg.find("no configuration named 'slow'"), std::string::npos) << msg;
  EXPECT_EQ(line, 25);
  msg = error_of(replace(kGood, "max: 0.05}", "max: 0.05, min: 0.01}"), &line);
  EXPECT_NE(msg.find("exactly one of 'max:' and 'min:'"), std::string::npos) << msg;
  EXPECT_EQ(line, 21);
  msg = error_of(replace(kGood, "    min: 0.5\n", ""), &line);
  EXPECT_NE(msg.find("exactly one of 'max:' and 'min:'"), std::string::npos) << msg;
  EXPECT_EQ(line, 22);
  msg = error_of(replace(kGood, "min: 0.5", "min: half"), &line);
  EXPECT_NE(msg.find("half"), std::string::npos) << msg;
  EXPECT_EQ(line, 23);
  msg = error_of(replace(kGood, "min: 0.5", "min: .nan"), &line);
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
  EXPECT_EQ(line, 23);
  msg = error_of(replace(kGood, "  - {metric: ate_rmse_m, max: 0.05}\n", "  - {max: 0.05}\n"), &line);
  EXPECT_NE(msg.find("needs a metric"), std::string::npos) << msg;
  EXPECT_EQ(line, 21);
  const std::string good = kGood;
  msg = error_of(good.substr(0, good.find("bounds:")) + "bounds: {metric: fps, min: 1}\n", &line);
  EXPECT_NE(msg.find("must be a list"), std::string::npos) << msg;
  EXPECT_EQ(line, 20);
}

TEST(SuiteParser, StructuralMistakes) {
  int line = 0;
  EXPECT_NE(error_of(replace(kGood, "name: desk", "name: wall"), &line).find("second sequence"), std::string::npos);
  EXPECT_EQ(line, 7);
  EXPECT_NE(error_of(replace(kGood, "    dataset: tum/fr1_desk\n", ""), &line).find("exactly one of"), std::string::npos);
  EXPECT_NE(error_of("name: x\nsequences: []\nconfigurations: [{name: a}]\n").find("non-empty"), std::string::npos);
  EXPECT_NE(error_of("name: x\nsequences:\n  - name: a b\n    dataset: d\nconfigurations: [{name: a}]\n", &line)
                .find("letters"),
            std::string::npos);
  EXPECT_EQ(line, 3);
  // Not YAML at all: the parser's own line.
  EXPECT_NE(error_of("name: x\nsequences: [\n\n", &line).find("not valid YAML"), std::string::npos);
  EXPECT_GT(line, 0);
}

}  // namespace
}  // namespace df::bench

namespace df::bench {
namespace {

// The suites shipped in bench/suites parse (a typo there would only show when someone runs them).
TEST(SuiteParser, ShippedSuitesParse) {
  for (const char* name : {"quick", "paper", "synthetic", "speed", "unseen"}) {
    const std::string path = std::string(DFSLAM_SOURCE_DIR) + "/bench/suites/" + name + ".yaml";
    Suite s;
    ASSERT_NO_THROW(s = read_suite_file(path)) << path;
    EXPECT_FALSE(s.sequences.empty()) << path;
  }
  EXPECT_EQ(read_suite_file(std::string(DFSLAM_SOURCE_DIR) + "/bench/suites/synthetic.yaml").sequences.size(), 42u);
  // Nine loops: three scene families, three seeds nobody tuned on (docs/slam.md, "Unseen seeds").
  EXPECT_EQ(read_suite_file(std::string(DFSLAM_SOURCE_DIR) + "/bench/suites/unseen.yaml").sequences.size(), 9u);
  // CI runs the quick suite with its bounds: every sequence's trajectory is bounded, so a system
  // that loses any of them fails CI.
  const Suite quick = read_suite_file(std::string(DFSLAM_SOURCE_DIR) + "/bench/suites/quick.yaml");
  for (const SuiteSequence& q : quick.sequences) {
    bool bounded = false;
    for (const SuiteBound& b : quick.bounds)
      bounded |= b.metric == "ate_rmse_m" && b.is_max && b.configuration.empty() &&
                 (b.sequence.empty() || b.sequence == q.name);
    EXPECT_TRUE(bounded) << q.name << " has no ATE bound in quick.yaml";
  }
}

}  // namespace
}  // namespace df::bench
