// GraphOptions: every field is listed once in visit() and the defaults validate.
#include <gtest/gtest.h>

#include <set>

#include "core/error.h"
#include "graph/graph_options.h"

namespace df {
namespace {

class NameCollector : public OptionsVisitor {
 public:
  std::set<std::string> names;
  int count = 0;
  void field(const char* name, bool&, const char*) override { add(name); }
  void field(const char* name, int&, const char*) override { add(name); }
  void field(const char* name, double&, const char*) override { add(name); }
  void field(const char* name, std::string&, const char*) override { add(name); }

 protected:
  void begin_section(const char*, const char*) override {}
  void end_section() override {}

 private:
  void add(const char* name) {
    names.insert(name);
    ++count;
  }
};

TEST(GraphOptions, VisitsEveryFieldOnce) {
  GraphOptions o;
  NameCollector c;
  o.visit(c);
  EXPECT_EQ(c.count, 14);
  EXPECT_EQ(c.names.size(), std::size_t(c.count));
  EXPECT_TRUE(c.names.count("relinearize_threshold_pose"));
}

TEST(GraphOptions, DefaultsAreValidAndRangesChecked) {
  EXPECT_NO_THROW(GraphOptions().validate());
  GraphOptions o;
  o.algorithm = "dogleg";
  EXPECT_THROW(o.validate(), UsageError);
  o = GraphOptions();
  o.relinearize_threshold_vector = -1;
  EXPECT_THROW(o.validate(), UsageError);
  o = GraphOptions();
  o.lm_initial_lambda = 1e20;
  EXPECT_THROW(o.validate(), UsageError);
  o = GraphOptions();
  o.threads = 0;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace df
