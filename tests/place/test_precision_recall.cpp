// Precision-recall curve points, recall at full precision, average precision, and the plot.
#include <gtest/gtest.h>

#include "place/precision_recall.h"

namespace df {
namespace {

TEST(PrecisionRecall, CurveOfKnownOutcomes) {
  // Scores 0.9 (right), 0.8 (wrong), 0.7 (right), 0.7 (right); 5 queries had a true place.
  const auto c = precision_recall_curve({{0.7, true}, {0.9, true}, {0.8, false}, {0.7, true}}, 5);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[0].threshold, 0.9);
  EXPECT_DOUBLE_EQ(c[0].precision, 1.0);
  EXPECT_DOUBLE_EQ(c[0].recall, 0.2);
  EXPECT_DOUBLE_EQ(c[1].precision, 0.5);
  EXPECT_DOUBLE_EQ(c[1].recall, 0.2);
  EXPECT_DOUBLE_EQ(c[2].threshold, 0.7);  // ties accepted together
  EXPECT_DOUBLE_EQ(c[2].precision, 0.75);
  EXPECT_DOUBLE_EQ(c[2].recall, 0.6);
  EXPECT_DOUBLE_EQ(recall_at_precision(c, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(recall_at_precision(c, 0.7), 0.6);
  // Trapezoids: 0.2·1 + 0 + 0.4·(0.5 + 0.75)/2.
  EXPECT_NEAR(average_precision(c), 0.2 + 0.25, 1e-12);
  EXPECT_TRUE(precision_recall_curve({}, 3).empty());
  EXPECT_DOUBLE_EQ(precision_recall_curve({{0.5, true}}, 0)[0].recall, 0.0);
}

TEST(PrecisionRecall, PlotIsAPng) {
  const std::string png = render_precision_recall_png(
      {{"tree", precision_recall_curve({{0.9, true}, {0.5, false}}, 2)}, {"hash", {}}}, "test", 320, 240);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace df
