#include <gtest/gtest.h>

#include "core/error.h"
#include "io/config_file.h"

namespace df {
namespace {

struct Inner {
  int levels = 4;
  double step = 0.25;
  void visit(OptionsVisitor& v) {
    v.field("levels", levels, "pyramid levels");
    v.field("step", step, "[m] a step");
  }
};
struct Outer {
  bool verbose = false;
  std::string name = "office";
  Inner inner;
  void visit(OptionsVisitor& v) {
    v.field("verbose", verbose, "talk more");
    v.field("name", name, "a name");
    v.section("inner", inner, "nested options");
  }
};

TEST(ConfigFile, DumpThenLoadRoundTrips) {
  Outer a;
  a.verbose = true;
  a.name = "tricky: \"quoted\" # not a comment";
  a.inner.levels = 7;
  a.inner.step = 0.1 + 0.2;  // needs all 17 digits
  const std::string yaml = dump_options_yaml(a);
  EXPECT_NE(yaml.find("# pyramid levels"), std::string::npos);  // docs are comments
  Outer b;
  load_options_yaml(yaml, "dump.yaml", b);
  EXPECT_EQ(b.verbose, true);
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.inner.levels, 7);
  EXPECT_EQ(b.inner.step, a.inner.step);
}

TEST(ConfigFile, MissingKeysKeepDefaults) {
  Outer o;
  load_options_yaml("inner:\n  step: 2\n", "partial.yaml", o);
  EXPECT_EQ(o.inner.step, 2.0);
  EXPECT_EQ(o.inner.levels, 4);
  EXPECT_EQ(o.name, "office");
  load_options_yaml("", "empty.yaml", o);  // an empty file is fine
}

std::string error_of(const std::string& yaml) {
  Outer o;
  try {
    load_options_yaml(yaml, "my.yaml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("verbose: true\ninner:\n  levles: 3\n"),
            "my.yaml:3: inner.levles: unknown option (`dfslam config --dump` lists every option)");
  EXPECT_EQ(error_of("inner:\n  levels: three\n"), "my.yaml:2: inner.levels: expected an integer, got 'three'");
  EXPECT_EQ(error_of("inner:\n  step: .nan\n"), "my.yaml:2: inner.step: expected a number");
  EXPECT_EQ(error_of("verbose: [1, 2]\n"), "my.yaml:1: verbose: expected true or false");
  EXPECT_EQ(error_of("inner: 5\n"), "my.yaml:1: inner: expected a mapping of options");
  EXPECT_NE(error_of("inner: {levels: 3\n").find("my.yaml:"), std::string::npos);  // malformed YAML
  EXPECT_EQ(error_of("- a\n- b\n"), "my.yaml:1: expected a mapping of option sections at the top");
}

TEST(ConfigFile, MissingFileIsAnInputError) {
  Outer o;
  EXPECT_THROW(load_options_file("/nonexistent/dfslam.yaml", o), InputError);
}

}  // namespace
}  // namespace df
