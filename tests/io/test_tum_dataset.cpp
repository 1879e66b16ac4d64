#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "io/calibration_file.h"
#include "io/depth_png.h"
#include "io/image_file.h"
#include "io/open_sequence.h"
#include "io/tum_dataset.h"
#include "io_test_util.h"

namespace df {
namespace {
constexpr int kW = 8, kH = 6;

CameraModel tiny_camera() {
  CameraModel c;
  c.pinhole = {10, 10, 3.5, 2.5, kW, kH};
  return c;
}

/// A TUM folder: 4 colour frames at 1.0, 1.1, 1.2, 1.3; depth at 1.005, 1.19, 1.31 (1.1 has
/// none within 0.02); ground truth every 0.05 s from 0.95 to 1.25 (so 1.3 has none).
void make_tum(const std::string& dir, bool with_calibration = true) {
  std::string rgb = "# color images\n# timestamp filename\n", depth = "# depth maps\n";
  const double rgb_t[] = {1.0, 1.1, 1.2, 1.3};
  const double depth_t[] = {1.005, 1.19, 1.31};
  for (int i = 0; i < 4; ++i) {
    const std::string name = "rgb/" + std::to_string(i) + ".png";
    test::write_text(dir + "/" + name, "");
    write_png(dir + "/" + name, test::pattern_image(kW, kH, i), Overwrite::kYes);
    rgb += std::to_string(rgb_t[i]) + " " + name + "\n";
  }
  for (int i = 0; i < 3; ++i) {
    const std::string name = "depth/" + std::to_string(i) + ".png";
    std::filesystem::create_directories(dir + "/depth");
    write_depth_png(dir + "/" + name, test::pattern_depth(kW, kH, 1.0f + i));
    depth += std::to_string(depth_t[i]) + "\t" + name + "\n";
  }
  std::string gt = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  for (int k = 0; k <= 6; ++k) {
    const double t = 0.95 + 0.05 * k;
    gt += std::to_string(t) + " " + std::to_string(0.1 * k) + " 0 0 0 0 0 1\n";
  }
  test::write_text(dir + "/rgb.txt", rgb);
  test::write_text(dir + "/depth.txt", depth);
  test::write_text(dir + "/groundtruth.txt", gt);
  if (with_calibration) write_calibration_file(dir + "/calibration.yaml", tiny_camera());
}

TEST(TumDataset, ParsesListsLikeAssociatePy) {
  const auto list = parse_tum_file_list("# c\n1.5 rgb/a.png\n\n1.6,rgb/b.png\r\n", "rgb.txt");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].path, "rgb/b.png");
  EXPECT_EQ(list[1].line, 4);
}

TEST(TumDataset, OpensAssociatesAndInterpolates) {
  test::TempDir dir;
  make_tum(dir.str());
  const auto seq = open_sequence(dir.str(), IoOptions{});
  EXPECT_EQ(seq->kind(), DatasetKind::kTum);
  ASSERT_TRUE(seq->is_indexed());
  EXPECT_FALSE(seq->is_live());
  ASSERT_EQ(seq->size(), 4u);
  EXPECT_TRUE(seq->info(0).has_depth());
  EXPECT_FALSE(seq->info(1).has_depth());
  EXPECT_TRUE(seq->info(2).has_depth());
  EXPECT_TRUE(seq->info(3).has_depth());
  EXPECT_NE(seq->info(3).depth_path.find("depth/2.png"), std::string::npos);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(seq->info(i).has_ground_truth()) << i;
  EXPECT_FALSE(seq->info(3).has_ground_truth());
  // x = 2 (t − 0.95) along the straight ground-truth path.
  EXPECT_NEAR(seq->info(1).T_wc->translation().x(), 0.3, 1e-9);
  EXPECT_EQ(seq->calibration().source, dir / "calibration.yaml");
  EXPECT_FALSE(seq->calibration().depth);

  const Frame f = seq->load(2);
  EXPECT_EQ(f.index, 2);
  EXPECT_DOUBLE_EQ(f.timestamp, 1.2);
  EXPECT_EQ(f.colour(1, 1), test::pattern_image(kW, kH, 2)(1, 1));
  ASSERT_TRUE(f.depth);
  EXPECT_NEAR((*f.depth)(3, 2), 2.0f + 0.01f * (3 + kW * 2), 1e-4);
  EXPECT_EQ((*f.depth)(0, 0), 0.0f);
  // load_colour: the same frame without its depth image (what a monocular run reads).
  const Frame c = seq->load_colour(2);
  EXPECT_EQ(c.index, 2);
  EXPECT_DOUBLE_EQ(c.timestamp, 1.2);
  EXPECT_EQ(c.colour(1, 1), f.colour(1, 1));
  EXPECT_FALSE(c.depth);
  ASSERT_TRUE(c.T_wc);
  EXPECT_EQ(c.T_wc->translation(), f.T_wc->translation());

  // next() walks the same frames.
  auto s2 = open_sequence(dir.str(), IoOptions{});
  int n = 0;
  while (auto fr = s2->next()) EXPECT_EQ(fr->index, n++);
  EXPECT_EQ(n, 4);
  EXPECT_THROW(seq->info(4), std::out_of_range);
}

TEST(TumDataset, OptionsChangeAssociationAndCoverage) {
  test::TempDir dir;
  make_tum(dir.str());
  IoOptions wide;
  wide.depth_max_time_difference = 0.1;
  wide.groundtruth_max_gap = 0.001;  // only frames exactly on a sample
  const auto seq = open_tum(dir.str(), wide);
  // 1.1 is now within 0.1 of 1.005 and 1.19, but both go to closer colour frames first.
  EXPECT_FALSE(seq->info(1).has_depth());
  EXPECT_TRUE(seq->info(2).has_depth());
  // Frames exactly on a sample keep their pose whatever the gap.
  EXPECT_TRUE(seq->info(1).has_ground_truth());
  EXPECT_FALSE(seq->info(3).has_ground_truth());
  wide.depth_max_time_difference = 0.0;
  EXPECT_THROW(open_tum(dir.str(), wide), UsageError);
}

TEST(TumDataset, CalibrationFromFolderNameOrHeader) {
  test::TempDir root;
  const std::string named = root / "rgbd_dataset_freiburg2_desk";
  make_tum(named, false);
  const auto s = open_tum(named, IoOptions{});
  EXPECT_DOUBLE_EQ(s->calibration().colour.pinhole.fx, 520.9);
  EXPECT_EQ(s->calibration().colour.distortion.model, DistortionModel::kRadTan);
  EXPECT_NE(s->calibration().source.find("freiburg2"), std::string::npos);

  const std::string plain = root / "plain";
  make_tum(plain, false);
  EXPECT_INPUT_ERROR(open_tum(plain, IoOptions{}), "missing calibration");
  const std::string rgb = read_file(plain + "/rgb.txt");
  test::write_text(plain + "/rgb.txt", "# file: 'rgbd_dataset_freiburg3_long_office.bag'\n" + rgb);
  const auto h = open_tum(plain, IoOptions{});
  EXPECT_DOUBLE_EQ(h->calibration().colour.pinhole.fy, 539.2);
  EXPECT_EQ(h->calibration().colour.distortion.model, DistortionModel::kNone);

  // An explicit file wins over everything.
  write_calibration_file(root / "cam.yaml", tiny_camera());
  EXPECT_DOUBLE_EQ(open_tum(named, IoOptions{}, root / "cam.yaml")->calibration().colour.pinhole.fx, 10.0);
}

TEST(TumDataset, FreiburgNames) {
  EXPECT_EQ(tum_freiburg_from_name("rgbd_dataset_freiburg1_xyz", "x"), 1);
  EXPECT_EQ(tum_freiburg_from_name("tum_fr3_office", "x"), 3);
  EXPECT_EQ(tum_freiburg_from_name("frame12", "x"), 0);
  EXPECT_EQ(tum_freiburg_from_name("fr12", "x"), 0);
  EXPECT_INPUT_ERROR(tum_freiburg_from_name("freiburg1_vs_fr2", "x"), "several");
  EXPECT_DOUBLE_EQ(tum_freiburg_camera(1).distortion.k[4], 1.1633);
}

TEST(TumDataset, MalformedListsNameFileLineAndField) {
  EXPECT_INPUT_ERROR(parse_tum_file_list("# c\n1.0 a.png\n1.1\n", "rgb.txt"), "rgb.txt:3");
  EXPECT_INPUT_ERROR(parse_tum_file_list("1.0x a.png\n", "rgb.txt"), "rgb.txt:1: timestamp");
  EXPECT_INPUT_ERROR(parse_tum_file_list("1.0 a.png\n0.9 b.png\n", "depth.txt"),
                     "depth.txt:2: timestamp: out of order");
  EXPECT_INPUT_ERROR(parse_tum_file_list("1.0 a.png\n1.0 b.png\n", "depth.txt"), "out of order");
}

TEST(TumDataset, BadFoldersAreInputErrorsNamingTheFile) {
  test::TempDir dir;
  make_tum(dir.str());
  // A listed image that does not exist: reported at open, with the list's line.
  test::write_text(dir / "rgb.txt", "1.0 rgb/0.png\n1.1 rgb/missing.png\n");
  EXPECT_INPUT_ERROR(open_tum(dir.str(), IoOptions{}), "rgb.txt:2: filename: no such file");
  std::filesystem::remove(dir / "rgb.txt");
  EXPECT_INPUT_ERROR(open_tum(dir.str(), IoOptions{}), "rgb.txt");
  EXPECT_INPUT_ERROR(open_tum(dir / "nope", IoOptions{}), "nope");
}

TEST(TumDataset, ImagesOfTheWrongSizeOrTypeFailOnLoad) {
  test::TempDir dir;
  make_tum(dir.str());
  write_png(dir / "rgb/1.png", test::pattern_image(kW + 1, kH), Overwrite::kYes);
  cv::imwrite(dir / "depth/0.png", cv::Mat(kH, kW, CV_8UC1, cv::Scalar(3)));
  const auto seq = open_tum(dir.str(), IoOptions{});
  EXPECT_INPUT_ERROR(seq->load(1), "rgb/1.png: colour image is 9x6 but the calibration is for 8x6");
  EXPECT_INPUT_ERROR(seq->load(0), "depth/0.png: depth image must be 16-bit");
  EXPECT_INPUT_ERROR(seq->load_colour(1), "rgb/1.png: colour image is 9x6 but the calibration is for 8x6");
  EXPECT_NO_THROW(seq->load_colour(0));  // its depth image is not read
  write_depth_png(dir / "depth/1.png", test::pattern_depth(4, 4), kTumDepthUnitsPerMetre, Overwrite::kYes);
  EXPECT_INPUT_ERROR(seq->load(2), "depth/1.png: depth image is 4x4");
}

TEST(TumDataset, RealFreiburg1Clip) {
  const std::string dir = std::string(DFSLAM_SHARED_DATA) + "/tum_fr1_xyz_head";
  if (!std::filesystem::is_directory(dir))
    GTEST_SKIP() << "shared data not found at " << dir << " (a clone without ../shared)";
  const auto seq = open_sequence(dir, IoOptions{});
  EXPECT_EQ(seq->kind(), DatasetKind::kTum);
  ASSERT_EQ(seq->size(), 37u);
  int depth = 0, gt = 0;
  for (std::size_t i = 0; i < seq->size(); ++i) {
    depth += seq->info(i).has_depth();
    gt += seq->info(i).has_ground_truth();
  }
  EXPECT_EQ(depth, 32);
  EXPECT_EQ(gt, 37);
  const CameraModel& c = seq->calibration().colour;
  EXPECT_DOUBLE_EQ(c.pinhole.fx, 517.3);
  EXPECT_DOUBLE_EQ(c.pinhole.fy, 516.5);
  EXPECT_DOUBLE_EQ(c.pinhole.cx, 318.6);
  EXPECT_DOUBLE_EQ(c.pinhole.cy, 255.3);
  EXPECT_EQ(c.pinhole.width, 640);
  EXPECT_EQ(c.pinhole.height, 480);
  EXPECT_EQ(c.distortion.model, DistortionModel::kRadTan);
  EXPECT_DOUBLE_EQ(c.distortion.k[0], 0.2624);
  EXPECT_DOUBLE_EQ(c.distortion.k[4], 1.1633);
  const Frame f = seq->load(0);
  EXPECT_EQ(f.colour.width(), 640);
  ASSERT_TRUE(f.depth);
  // fr1/xyz looks at a desk about 0.5 to 3 m away.
  int valid = 0;
  for (std::size_t k = 0; k < f.depth->size(); ++k) {
    const float d = f.depth->data()[k];
    if (d > 0) {
      ++valid;
      EXPECT_LT(d, 10.0f);
    }
  }
  EXPECT_GT(valid, 640 * 480 / 2);
}

}  // namespace
}  // namespace df
