// Ground-truth view overlap on a fronto-parallel wall: identical views overlap fully, a view
// shifted by half its width half, a view turned away not at all; occlusion is detected.
#include <gtest/gtest.h>

#include "place/same_place.h"

namespace df {
namespace {

PlaceView wall_view(const SE3d& T_wc, double wall_z = 2.0) {
  PlaceView v;
  v.camera = PinholeCamera{100, 100, 63.5, 47.5, 128, 96};
  v.T_wc = T_wc;
  v.depth = ImageF(128, 96);
  // A wall at world z = wall_z seen by a camera looking along +z from z = T.z.
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x) v.depth(x, y) = static_cast<float>(wall_z - T_wc.translation().z());
  return v;
}

SamePlaceOptions opts() {
  SamePlaceOptions o;
  o.sample_step = 4;
  return o;
}

TEST(SamePlace, IdenticalViewsOverlapFully) {
  const PlaceView a = wall_view(SE3d());
  EXPECT_DOUBLE_EQ(view_overlap(a, a, opts()), 1.0);
  EXPECT_TRUE(same_place(a, a, opts()));
}

TEST(SamePlace, HalfAWidthSidewaysOverlapsHalf) {
  // At 2 m the image is 2·128/100 = 2.56 m wide: 1.28 m sideways leaves half in view.
  const PlaceView a = wall_view(SE3d()), b = wall_view(SE3d(SO3d(), Eigen::Vector3d(1.28, 0, 0)));
  EXPECT_NEAR(view_overlap(a, b, opts()), 0.5, 0.04);
  EXPECT_NEAR(view_overlap(b, a, opts()), 0.5, 0.04);
  SamePlaceOptions o = opts();
  o.min_overlap = 0.4;
  o.max_distance = 2.0;
  EXPECT_TRUE(same_place(a, b, o));
  o.max_distance = 1.0;
  EXPECT_FALSE(same_place(a, b, o)) << "1.28 m apart";
}

TEST(SamePlace, TurnedAwayOrOccludedIsNotSeen) {
  const PlaceView a = wall_view(SE3d());
  const PlaceView turned = wall_view(SE3d(SO3d::exp(Eigen::Vector3d(0, M_PI, 0)), Eigen::Vector3d::Zero()));
  EXPECT_DOUBLE_EQ(view_overlap(a, turned, opts()), 0.0);
  EXPECT_FALSE(same_place(a, turned, opts()));
  PlaceView blocked = a;  // something 0.5 m in front of the camera hides the wall
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x) blocked.depth(x, y) = 0.5f;
  EXPECT_DOUBLE_EQ(view_overlap(a, blocked, opts()), 0.0);
  PlaceView empty = a;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x) empty.depth(x, y) = 0;
  EXPECT_DOUBLE_EQ(view_overlap(empty, a, opts()), 0.0) << "no valid depth, nothing to see";
  EXPECT_DOUBLE_EQ(view_overlap(a, empty, opts()), 1.0) << "no depth in b: visibility assumed";
}

}  // namespace
}  // namespace df
