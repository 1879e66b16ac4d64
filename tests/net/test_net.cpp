// Tests of the depth-code network: exact linearity in the code, the predicted code's consistency,
// shapes, weight I/O, config errors and a tiny training run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "net/depth_net.h"
#include "net/net_config.h"
#include "net/trainer.h"

namespace df::net {
namespace {
namespace fs = std::filesystem;

NetConfig small_config() {
  NetConfig c;
  c.fx = c.fy = 210; c.cx = 127.5; c.cy = 95.5;
  return c;
}

ImageF textured(int w, int h, unsigned seed) {
  std::mt19937 r(seed);
  std::uniform_real_distribution<float> u(0, 1);
  const float fx = 0.05f + 0.2f * u(r), fy = 0.05f + 0.2f * u(r), ph = 6.f * u(r);
  ImageF img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img(x, y) = 0.5f + 0.3f * std::sin(fx * x + ph) * std::cos(fy * y) + 0.1f * u(r);
  return img;
}

/// A random plane in front of the camera, as proximity; a band of missing depth.
TrainingFrame plane_frame(const NetConfig& c, unsigned seed) {
  std::mt19937 r(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  TrainingFrame f;
  f.gray = textured(c.width, c.height, seed);
  f.proximity = ImageF(c.width, c.height, 0.f);
  const double gx = 0.3 * u(r), gy = 0.3 * u(r), d0 = 2.0 + u(r);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const double inv = 1.0 / d0 + gx * (x - c.cx) / c.fx / d0 + gy * (y - c.cy) / c.fy / d0;
      if (y < 10 || inv <= 0.05) continue;  // missing depth
      f.proximity(x, y) = static_cast<float>(c.to_proximity(1.0 / inv));
      // brightness follows depth a little so that the image predicts something
      f.gray(x, y) = 0.5f * f.gray(x, y) + 0.5f * f.proximity(x, y);
    }
  f.scene = static_cast<int>(seed);
  return f;
}

TEST(DepthNet, ShapesPerLevel) {
  const NetConfig c = small_config();
  const DepthNet net = DepthNet::create(c, 1);
  const Prediction p = net.predict(textured(c.width, c.height, 3));
  ASSERT_EQ(static_cast<int>(p.levels.size()), c.levels);
  EXPECT_EQ(p.code.size(), c.code_size);
  for (int l = 0; l < c.levels; ++l) {
    const LevelPrediction& L = p.levels[l];
    EXPECT_EQ(L.width, c.width >> l);
    EXPECT_EQ(L.height, c.height >> l);
    EXPECT_EQ(L.p0.width(), L.width);
    EXPECT_EQ(L.log_b.width(), L.width);
    EXPECT_EQ(L.log_b.height(), L.height);
    EXPECT_EQ(L.J.size(), static_cast<std::size_t>(L.width) * L.height * c.code_size);
  }
}

void expect_close(const ImageF& a, const ImageF& b, double rel) {
  ASSERT_EQ(a.size(), b.size());
  double scale = 0, worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    scale = std::max(scale, static_cast<double>(std::abs(a.data()[k])));
    worst = std::max(worst, static_cast<double>(std::abs(a.data()[k] - b.data()[k])));
  }
  EXPECT_LE(worst, rel * std::max(1.0, scale)) << "max |difference| " << worst << ", max |value| " << scale;
}

TEST(DepthNet, DecodeIsExactlyAffineInTheCode) {
  const NetConfig c = small_config();
  const DepthNet net = DepthNet::create(c, 2);
  const ImageF img = textured(c.width, c.height, 4);
  const Prediction p = net.predict(img);
  std::mt19937 r(5);
  std::normal_distribution<float> n(0, 1);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXf code(c.code_size);
    for (int i = 0; i < c.code_size; ++i) code[i] = n(r);
    const std::vector<ImageF> direct = net.decode(img, code);
    for (int l = 0; l < c.levels; ++l) expect_close(direct[l], p.decode(code, l), 1e-5);
  }
  // The zero code decodes to P0.
  const std::vector<ImageF> zero = net.decode(img, Eigen::VectorXf::Zero(c.code_size));
  for (int l = 0; l < c.levels; ++l) expect_close(zero[l], p.levels[l].p0, 1e-6);
}

TEST(DepthNet, PredictedCodeDecodesToThePredictionPath) {
  const NetConfig c = small_config();
  const DepthNet net = DepthNet::create(c, 3);
  const ImageF img = textured(c.width, c.height, 6);
  const Prediction p = net.predict(img);
  const std::vector<ImageF> direct = net.decode(img, p.code);
  for (int l = 0; l < c.levels; ++l) expect_close(direct[l], p.decode(p.code, l), 1e-5);
}

TEST(DepthNet, SaveLoadRoundTrip) {
  const NetConfig c = small_config();
  const DepthNet net = DepthNet::create(c, 4);
  const fs::path dir = fs::temp_directory_path() / "dfslam_test_net_roundtrip";
  fs::remove_all(dir);
  net.save(dir.string());
  const DepthNet back = DepthNet::load(dir.string());
  EXPECT_EQ(back.config().code_size, c.code_size);
  EXPECT_DOUBLE_EQ(back.config().avg_depth, c.avg_depth);
  const ImageF img = textured(c.width, c.height, 7);
  const Prediction a = net.predict(img), b = back.predict(img);
  for (int l = 0; l < c.levels; ++l) {
    expect_close(a.levels[l].p0, b.levels[l].p0, 1e-7);
    EXPECT_EQ(a.levels[l].J, b.levels[l].J);
  }
  fs::remove_all(dir);
}

TEST(DepthNet, LoadErrorsNameTheFile) {
  const fs::path dir = fs::temp_directory_path() / "dfslam_test_net_errors";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Missing config.
  try {
    DepthNet::load(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("config.json"), std::string::npos) << e.what();
  }
  // A config with a missing field.
  { std::ofstream(dir / "config.json") << "{\"width\": 256}"; }
  try {
    DepthNet::load(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("config.json"), std::string::npos) << e.what();
  }
  // Weights of another architecture: save with code size 8, claim 32.
  NetConfig c = small_config();
  c.code_size = 8;
  DepthNet::create(c, 1).save(dir.string());
  c.code_size = 32;
  save_net_config(c, (dir / "config.json").string());
  try {
    DepthNet::load(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("weights.pt"), std::string::npos) << e.what();
  }
  // A truncated weights file.
  fs::resize_file(dir / "weights.pt", 100);
  try {
    DepthNet::load(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("weights.pt"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(NetConfig, RejectsImpossibleSizes) {
  NetConfig c = small_config();
  c.width = 250;
  EXPECT_THROW(c.validate("x"), InputError);
  c = small_config();
  c.levels = 5;
  EXPECT_THROW(c.validate("x"), InputError);
  c = small_config();
  EXPECT_NO_THROW(c.validate("x"));
  EXPECT_NEAR(c.to_depth(c.to_proximity(3.0)), 3.0, 1e-12);
  EXPECT_EQ(c.to_depth(1.5), 0.0);
}

/// The tiny run's options (no augmentation, so that runs can be compared).
TrainOptions tiny_options() {
  TrainOptions o;
  o.batch_size = 2;
  o.quiet = true;
  o.validate_every = 1000;
  o.checkpoint_every = 1000;
  o.kl_warmup = 0;
  o.kl_weight = 1e-4;
  o.learning_rate = 1e-3;
  o.augment = AugmentOptions{};
  o.augment.brightness = o.augment.contrast = o.augment.gamma = o.augment.noise = 0;
  o.augment.flip_probability = 0;
  o.augment.blur_probability = 0;
  o.lr_decay_start = 1.0;  // the same rate whatever the iteration count, so that resuming is exact
  return o;
}

/// The largest difference between the predicted codes of two saved models on one image.
double code_difference(const fs::path& a, const fs::path& b, const ImageF& img) {
  const Eigen::VectorXf ca = DepthNet::load(a.string()).predict(img).code;
  const Eigen::VectorXf cb = DepthNet::load(b.string()).predict(img).code;
  return (ca - cb).cwiseAbs().maxCoeff();
}

TEST(Training, TinyRunDecreasesTheLossAndResumes) {
  // A small input keeps the run to seconds; the validation set is the training set (the check is
  // that optimisation works, not that it generalises).
  NetConfig c = small_config();
  c.width = 64; c.height = 64; c.cx = 31.5; c.cy = 31.5; c.fx = c.fy = 60;
  std::vector<TrainingFrame> train;
  for (unsigned s = 0; s < 4; ++s) train.push_back(plane_frame(c, 100 + s));
  const std::vector<TrainingFrame> val = train;
  const fs::path dir = fs::temp_directory_path() / "dfslam_test_net_train";
  fs::remove_all(dir);
  TrainOptions o = tiny_options();
  o.iterations = 1;
  const TrainStats first = train_on_frames(train, val, dir.string(), c, o);
  o.iterations = 40;  // resumes from the checkpoint written after iteration 1
  const TrainStats last = train_on_frames(train, val, dir.string(), c, o);
  EXPECT_EQ(last.iteration, 40);
  EXPECT_LT(last.recon_l1 + last.pred_l1, first.recon_l1 + first.pred_l1);
  EXPECT_TRUE(fs::exists(dir / "weights.pt"));
  EXPECT_NO_THROW(DepthNet::load(dir.string()));
  fs::remove_all(dir);
}

TEST(Training, TheWeightAverageIsSavedAndResumesExactly) {
  NetConfig c = small_config();
  c.width = 64; c.height = 64; c.cx = 31.5; c.cy = 31.5; c.fx = c.fy = 60;
  std::vector<TrainingFrame> train;
  for (unsigned s = 0; s < 4; ++s) train.push_back(plane_frame(c, 100 + s));
  const fs::path root = fs::temp_directory_path() / "dfslam_test_net_average";
  fs::remove_all(root);
  TrainOptions o = tiny_options();
  o.iterations = 30;
  train_on_frames(train, {}, (root / "plain").string(), c, o);  // the optimiser's own weights
  o.weight_average = 0.9;
  train_on_frames(train, {}, (root / "whole").string(), c, o);
  o.iterations = 20;  // interrupted after 20 steps, then resumed to 30
  train_on_frames(train, {}, (root / "resumed").string(), c, o);
  o.iterations = 30;
  train_on_frames(train, {}, (root / "resumed").string(), c, o);
  const ImageF img = train[0].gray;
  // The saved weights are the average, not the last step's weights...
  EXPECT_GT(code_difference(root / "plain", root / "whole", img), 1e-3);
  // ...and the average survives the checkpoint: a resumed run saves what an uninterrupted one does.
  EXPECT_LT(code_difference(root / "whole", root / "resumed", img), 1e-6);
  fs::remove_all(root);
}

TEST(Training, AugmentFlipMirrorsImageAndDepth) {
  const NetConfig c = small_config();
  const TrainingFrame f = plane_frame(c, 9);
  AugmentOptions o;
  o.flip_probability = 1;
  o.blur_probability = 0;
  o.brightness = o.contrast = o.gamma = o.noise = 0;
  std::mt19937_64 r(1);
  const TrainingFrame g = augment(f, o, r);
  EXPECT_FLOAT_EQ(g.proximity(0, 50), f.proximity(c.width - 1, 50));
  EXPECT_NEAR(g.gray(3, 60), f.gray(c.width - 4, 60), 1e-6);
}

}  // namespace
}  // namespace df::net
