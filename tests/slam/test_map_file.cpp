// Saved maps (slam/map_file.h, System::export_map / load_map): the format round-trips and refuses
// truncated, corrupted, other-version and inconsistent files with a message naming the file and
// the fault; a map saved from a run and loaded into a new system reproduces its keyframes' depth
// exactly and its trajectory to the rounding of one renormalisation; localisation in a loaded map
// adds nothing to it; mapping continues from it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/open_sequence.h"
#include "io/ply_file.h"
#include "slam/keyframe_cloud.h"
#include "slam/map_file.h"
#include "slam/map_state.h"
#include "slam/run_outputs.h"
#include "slam/sequence_runner.h"
#include "slam_test_data.h"

namespace df {
namespace {
namespace fs = std::filesystem;
using test::TempDir;
using test::write_text;

/// A map small enough for exhaustive fault tests and fuzz seeds: 2 keyframes of 8×6 pixels, code
/// size 2, 2 network levels, 3 pyramid levels, 3 frames, one pair and one prior.
MapState tiny_map() {
  MapState m;
  m.model_hash = 0x0123456789abcdefull;
  m.camera = {6.0, 6.5, 3.5, 2.5, 8, 6};
  m.avg_depth = 2.0;
  m.code_size = 2;
  m.network_levels = 2;
  m.factors = "pho+rep";
  m.gauge_pose = SE3d();
  for (int k = 0; k < 2; ++k) {
    SavedKeyframe s;
    s.id = k;
    s.frame_id = 10 * k;
    s.timestamp = 1.5 + k;
    s.colour = ImageRgb8(8, 6, Rgb8{std::uint8_t(10 * k), 20, 30});
    int w = 8, h = 6;
    for (int l = 0; l < 3; ++l) {
      ImageF im(w, h);
      for (int i = 0; i < w * h; ++i) im.data()[i] = float(i % 7) / 7.f + 0.01f * float(k);
      s.pyramid.push_back(im);
      if (l < 2) {
        ProximityLevel L;
        L.p0 = ImageF(w, h, 0.4f + 0.1f * float(l));
        L.J.assign(std::size_t(w) * h * 2, 0.01f * float(k + 1));
        L.log_b = ImageF(w, h, -2.f);
        s.network.push_back(L);
      }
      w = (w + 1) / 2, h = (h + 1) / 2;
    }
    s.predicted_code = Eigen::Vector2d(0.1, -0.2 * k);
    s.T_wk = SE3d::exp((SE3d::Tangent() << 0.1 * k, 0.02, -0.03, 0.01 * k, 0.2, -0.1).finished());
    s.code = Eigen::Vector2d(0.3, 0.05 * k);
    s.code_covariance = Eigen::Matrix2d::Identity() * (0.5 + k);
    Keypoint p;
    p.pixel = {3.f, 2.f};
    p.response = 7.f;
    p.octave = 1;
    s.features.keypoints = {p};
    std::uint8_t d[FrameFeatures::kBriskDescriptorBytes];
    for (int b = 0; b < FrameFeatures::kBriskDescriptorBytes; ++b) d[b] = std::uint8_t(b * (k + 3));
    s.features.descriptors.push_back(d);
    m.keyframes.push_back(s);
  }
  for (int f = 0; f < 3; ++f) {
    FrameRecord r;
    r.id = f;
    r.timestamp = 1.5 + 0.5 * f;
    r.keyframe = f == 2 ? 1 : 0;
    r.T_kc = SE3d::exp((SE3d::Tangent() << 0.01 * f, 0, 0, 0, 0.01, 0).finished());
    r.new_keyframe = f == 0;
    r.initial = f == 0;
    r.inlier_ratio = 0.9;
    r.error = 0.01;
    m.records.push_back(r);
  }
  FrameRecord lost;
  lost.id = 3;
  lost.lost = lost.textureless = true;
  m.records.push_back(lost);
  m.pairs.push_back({0, 1, true, false, false});
  SavedPrior prior;
  prior.linear = LinearFactor({Key::keyframe_pose(1), Key::keyframe_code(1)}, {6, 2});
  prior.linear.H = Eigen::MatrixXd::Identity(8, 8) * 3;
  prior.linear.g = Eigen::VectorXd::Constant(8, 0.25);
  prior.linear.error = 1.5;
  prior.linearization_points.insert(Key::keyframe_pose(1), m.keyframes[1].T_wk);
  prior.linearization_points.insert(Key::keyframe_code(1), Eigen::VectorXd(m.keyframes[1].code));
  m.priors.push_back(prior);
  return m;
}

double pose_difference(const SE3d& a, const SE3d& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

/// A saved pose comes back within the rounding of one renormalisation of its quaternion.
constexpr double kPoseRounding = 1e-14;

std::string error_of(std::string_view bytes) {
  try {
    decode_map(bytes, "maps/m.dfmap");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MapFile, RoundTripsEveryField) {
  const MapState m = tiny_map();
  const std::string bytes = encode_map(m);
  const MapState r = decode_map(bytes, "m.dfmap");
  EXPECT_EQ(r.model_hash, m.model_hash);
  EXPECT_EQ(r.camera.fx, m.camera.fx);
  EXPECT_EQ(r.camera.width, 8);
  EXPECT_EQ(r.factors, "pho+rep");
  ASSERT_EQ(r.keyframes.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const SavedKeyframe &a = m.keyframes[k], &b = r.keyframes[k];
    EXPECT_EQ(b.frame_id, a.frame_id);
    EXPECT_EQ(b.timestamp, a.timestamp);
    EXPECT_EQ(b.colour(3, 2), a.colour(3, 2));
    ASSERT_EQ(b.pyramid.size(), 3u);
    for (int l = 0; l < 3; ++l)
      EXPECT_EQ(0, std::memcmp(b.pyramid[l].data(), a.pyramid[l].data(), sizeof(float) * a.pyramid[l].width() *
                                                                                a.pyramid[l].height()));
    ASSERT_EQ(b.network.size(), 2u);
    EXPECT_EQ(b.network[1].J, a.network[1].J);
    EXPECT_EQ(b.network[0].p0(1, 1), a.network[0].p0(1, 1));
    EXPECT_EQ(b.code, a.code);  // bit for bit
    EXPECT_EQ(b.predicted_code, a.predicted_code);
    EXPECT_EQ(b.code_covariance, a.code_covariance);
    EXPECT_LE(pose_difference(b.T_wk, a.T_wk), kPoseRounding);
    ASSERT_EQ(b.features.size(), 1);
    EXPECT_EQ(b.features.keypoints[0].pixel, a.features.keypoints[0].pixel);
    EXPECT_EQ(0, std::memcmp(b.features.descriptors.row(0), a.features.descriptors.row(0), 64));
  }
  ASSERT_EQ(r.records.size(), 4u);
  EXPECT_TRUE(r.records[3].lost && r.records[3].textureless);
  EXPECT_TRUE(r.records[0].initial && !r.records[1].initial);
  EXPECT_EQ(r.records[2].keyframe, 1);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_TRUE(r.pairs[0].reprojection);
  ASSERT_EQ(r.priors.size(), 1u);
  EXPECT_EQ(r.priors[0].linear.H, m.priors[0].linear.H);
  EXPECT_EQ(r.priors[0].linear.keys, m.priors[0].linear.keys);
  const MapInfo i = map_info(r);
  EXPECT_EQ(i.keyframes, 2);
  EXPECT_EQ(i.tracked, 3);
  EXPECT_EQ(i.reprojection_pairs, 1);
}

TEST(MapFile, RefusesTruncatedCorruptedAndOtherVersionFiles) {
  const std::string bytes = encode_map(tiny_map());
  EXPECT_NE(error_of("hello").find("not a dfslam map"), std::string::npos);
  // Every prefix is refused, and names the file.
  for (std::size_t n = 0; n < bytes.size(); n += 1 + n / 16) {
    const std::string e = error_of(std::string_view(bytes).substr(0, n));
    EXPECT_NE(e.find("maps/m.dfmap"), std::string::npos) << n;
    if (n >= kMapHeaderBytes) {
      EXPECT_NE(e.find("truncated"), std::string::npos) << n << ": " << e;
    }
  }
  EXPECT_NE(error_of(bytes + "x").find("trailing"), std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_NE(error_of(flipped).find("checksum"), std::string::npos);
  std::string v2 = bytes;
  v2[8] = 2;
  EXPECT_NE(error_of(v2).find("version 2"), std::string::npos);
  // A valid checksum around a payload whose contents are inconsistent.
  const std::string payload = bytes.substr(kMapHeaderBytes);
  std::string bad = payload;
  bad[8 + 32 + 8 + 8] = 0x7f;  // the code size, after the model hash, camera and a: 127, not J's
  EXPECT_NE(error_of(pack_map_payload(bad)).find("corrupted map file"), std::string::npos);
  EXPECT_NE(error_of(pack_map_payload(payload + "zz")).find("left after"), std::string::npos);
  EXPECT_NE(error_of(pack_map_payload(payload.substr(0, payload.size() - 3))).find("truncated payload"),
            std::string::npos);
}

TEST(MapFile, IdentityChecksNameWhatDiffers) {
  const MapState m = tiny_map();
  MapIdentity same{m.model_hash, m.camera, m.avg_depth, m.code_size, m.network_levels};
  EXPECT_NO_THROW(check_map_identity(m, same, "m.dfmap"));
  MapIdentity other = same;
  other.model_hash = 42;
  other.camera.fx = 7;
  try {
    check_map_identity(m, other, "m.dfmap");
    ADD_FAILURE() << "accepted another network";
  } catch (const InputError& e) {
    const std::string s = e.what();
    EXPECT_NE(s.find("m.dfmap"), std::string::npos) << s;
    EXPECT_NE(s.find("network weights"), std::string::npos) << s;
    EXPECT_NE(s.find("camera"), std::string::npos) << s;
    EXPECT_EQ(s.find("code size"), std::string::npos) << s;
  }
}

TEST(MapFile, SaveNeverOverwritesUnlessAsked) {
  TempDir t;
  const fs::path p = t / "m.dfmap";
  write_text(p.string(), "mine");
  EXPECT_THROW(save_map_file(p, tiny_map()), InputError);
  std::ifstream in(p);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "mine");
  save_map_file(p, tiny_map(), Overwrite::kYes);
  EXPECT_EQ(load_map_file(p).keyframes.size(), 2u);
}

// The fuzz target's seeds (fuzz/corpus/map_file) are this tiny map, its payload, and faulty copies:
// they must load, or be refused, as their names say. DFSLAM_WRITE_MAP_SEEDS=DIR writes them anew.
TEST(MapFile, SeedCorpus) {
  const std::string bytes = encode_map(tiny_map());
  const std::string payload = bytes.substr(kMapHeaderBytes);
  const std::map<std::string, std::string> seeds = {
      {"tiny.dfmap", bytes},
      {"payload.bin", "m" + payload},
      {"truncated.dfmap", bytes.substr(0, bytes.size() - 100)},
      {"version2.dfmap", bytes.substr(0, 8) + '\2' + bytes.substr(9)},
      {"checksum.dfmap", bytes.substr(0, bytes.size() - 1) + char(bytes.back() ^ 1)}};
  if (const char* dir = std::getenv("DFSLAM_WRITE_MAP_SEEDS")) {
    fs::create_directories(dir);
    for (const auto& [name, b] : seeds) std::ofstream(fs::path(dir) / name, std::ios::binary) << b;
  }
  const fs::path corpus = fs::path(DFSLAM_SOURCE_DIR) / "fuzz/corpus/map_file";
  if (!fs::exists(corpus)) GTEST_SKIP() << corpus << " is absent";
  for (const auto& [name, b] : seeds) {
    std::ifstream in(corpus / name, std::ios::binary);
    const std::string seed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(seed, b) << name << " is stale: rewrite the seeds";
  }
  EXPECT_NO_THROW(decode_map(bytes, "tiny.dfmap"));
  EXPECT_NO_THROW(decode_map(pack_map_payload(payload), "payload.bin"));
}

// --- the system ------------------------------------------------------------------------------

struct SystemRun {
  std::unique_ptr<Sequence> seq;
  std::unique_ptr<FramePipeline> pipeline;
  std::unique_ptr<System> system;
  RunReport report;
};

SystemRun run_on(const std::string& folder, const SystemConfig& c, const MapState* map = nullptr, bool localize = false,
           int first = 0, int frames = 0, RunMode mode = RunMode::kOffline) {
  SystemRun r;
  r.seq = open_sequence(folder, IoOptions());
  r.system = std::make_unique<System>(c, test::shipped_network(), mode);
  if (map) r.system->load_map(*map, localize);
  r.pipeline = std::make_unique<FramePipeline>(r.seq->calibration().colour, r.system->camera(), r.system->frame_levels());
  RunSettings s;
  s.first_frame = first;
  s.max_frames = frames;
  r.report = run_sequence(*r.seq, *r.pipeline, *r.system, s);
  return r;
}

constexpr int kFrames = 30;

class MapReload : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new std::string(test::generated_sequence("office", "loop", kFrames, 11));
    saved_ = new SystemRun(run_on(*seq_, test::test_config()));
    file_ = new TempDir;
    MapState m = saved_->system->export_map();
    save_map_file(*file_ / "m.dfmap", m);
  }
  static void TearDownTestSuite() {
    delete saved_;
    delete file_;
    delete seq_;
  }
  static MapState load() { return load_map_file(*file_ / "m.dfmap"); }
  static std::string* seq_;
  static SystemRun* saved_;
  static TempDir* file_;
};
std::string* MapReload::seq_ = nullptr;
SystemRun* MapReload::saved_ = nullptr;
TempDir* MapReload::file_ = nullptr;

TEST_F(MapReload, AReloadedMapReproducesDepthExactlyAndTheTrajectory) {
  System& a = *saved_->system;
  const MapState m = load();
  ASSERT_EQ(m.keyframes.size(), a.keyframes().size());
  ASSERT_GE(m.keyframes.size(), 2u);
  EXPECT_EQ(m.records.size(), std::size_t(kFrames));
  EXPECT_FALSE(m.priors.empty());  // the one-way frames' information survives as priors

  System b(test::test_config(), test::shipped_network(), RunMode::kOffline);
  b.load_map(m, /*localize=*/true);
  b.finish();
  const MapEstimate ea = a.estimate(), eb = b.estimate();
  ASSERT_EQ(eb.codes.size(), ea.codes.size());
  int depth_pixels = 0;
  for (std::size_t k = 0; k < ea.codes.size(); ++k) {
    EXPECT_EQ(eb.codes[k], ea.codes[k]) << k;  // bit for bit
    EXPECT_LE(pose_difference(eb.T_wk[k], ea.T_wk[k]), kPoseRounding) << k;
    const ImageF da = a.keyframes()[k]->network()->depth_image(0, ea.codes[k]);
    const ImageF db = b.keyframes()[k]->network()->depth_image(0, eb.codes[k]);
    ASSERT_EQ(da.width(), db.width());
    EXPECT_EQ(0, std::memcmp(da.data(), db.data(), sizeof(float) * da.width() * da.height())) << k;
    const ImageF sa = a.depth_sigma(int(k)), sb = b.depth_sigma(int(k));
    EXPECT_EQ(0, std::memcmp(sa.data(), sb.data(), sizeof(float) * sa.width() * sa.height())) << k;
    for (int i = 0; i < da.width() * da.height(); ++i) depth_pixels += da.data()[i] > 0;
  }
  EXPECT_GT(depth_pixels, 1000);
  const Trajectory ta = a.trajectory(), tb = map_trajectory(m);
  ASSERT_EQ(tb.size(), ta.size());
  double worst = 0;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(tb[i].timestamp, ta[i].timestamp);
    worst = std::max(worst, pose_difference(tb[i].T_wc, ta[i].T_wc));
  }
  EXPECT_LE(worst, kPoseRounding);
  // The fused cloud of the saved map is the run's, point for point.
  TempDir out;
  write_run_outputs(out.str(), a, nlohmann::json::object(), OutputOptions());
  const PointCloud run_cloud = read_ply(out / "map.ply");
  const PointCloud map_cloud = map_point_cloud(m, OutputOptions());
  ASSERT_EQ(map_cloud.size(), run_cloud.size());
  float worst_point = 0;
  for (std::size_t i = 0; i < map_cloud.size(); ++i)
    worst_point = std::max(worst_point, (map_cloud.positions[i] - run_cloud.positions[i]).cwiseAbs().maxCoeff());
  EXPECT_EQ(worst_point, 0.f);
}

TEST_F(MapReload, LocalisationTracksInTheMapWithoutChangingIt) {
  const MapState m = load();
  SystemRun b = run_on(*seq_, test::test_config(), &m, /*localize=*/true, 5, 15);
  EXPECT_EQ(b.system->keyframes().size(), m.keyframes.size());  // nothing added
  EXPECT_EQ(b.system->mapper_stats().steps, 0);
  EXPECT_EQ(b.system->mapper_stats().one_way_frames, 0);
  EXPECT_GE(b.system->relocalised(), 1);  // the first frame, against the map
  const Trajectory t = b.system->trajectory();
  EXPECT_GE(t.size(), 13u);
  // The same frames as the saving run, on the same map: the same poses to tracking's accuracy.
  // The same frames as the saving run, on the same map: the same poses to tracking's accuracy,
  // and a frame that became a keyframe lands on its keyframe.
  const Trajectory saved = map_trajectory(m);
  double worst = 0, worst_keyframe = 0;
  std::string log;
  for (const StampedPose& p : t)
    for (std::size_t i = 0; i < saved.size(); ++i)
      if (saved[i].timestamp == p.timestamp) {
        const double e = (saved[i].T_wc.translation() - p.T_wc.translation()).norm();
        worst = std::max(worst, e);
        if (m.records[i].new_keyframe) worst_keyframe = std::max(worst_keyframe, e);
        char line[96];
        std::snprintf(line, sizeof line, "frame %.3f: %.4f m from the saved pose%s\n", p.timestamp, e,
                      m.records[i].new_keyframe ? " (keyframe)" : "");
        log += line;
      }
  EXPECT_LT(worst, 0.05) << log;  // measured: 2.7 cm at most, drifting from the last keyframe
  EXPECT_LT(worst_keyframe, 0.005) << log;
  for (std::size_t k = 0; k < m.keyframes.size(); ++k)
    EXPECT_EQ(b.system->estimate().codes[k], m.keyframes[k].code);
  EXPECT_THROW(b.system->export_map(), std::logic_error);
}

TEST_F(MapReload, MappingContinuesFromALoadedMap) {
  const MapState m = load();
  SystemRun c = run_on(*seq_, test::test_config(), &m, /*localize=*/false, 10, 20);
  EXPECT_FALSE(c.system->mapper_stats().failed);
  EXPECT_EQ(c.system->lost(), 0);
  const MapState again = c.system->export_map();
  EXPECT_GE(again.keyframes.size(), m.keyframes.size());
  EXPECT_EQ(again.records.size(), m.records.size() + 20);
  EXPECT_GE(again.pairs.size(), m.pairs.size());
  EXPECT_GE(again.priors.size(), m.priors.size());
  // The map stays where it was: keyframe 0 is held by the gauge prior.
  EXPECT_LT((again.keyframes[0].T_wk.translation() - m.keyframes[0].T_wk.translation()).norm(), 0.01);
}

TEST_F(MapReload, AMappingThreadTakesOverALoadedMap) {
  const MapState m = load();
  SystemRun c = run_on(*seq_, test::test_config(), &m, /*localize=*/false, 12, 12, RunMode::kRealtime);
  EXPECT_FALSE(c.system->mapper_stats().failed);
  EXPECT_EQ(c.system->trajectory().size(), 12u);
  EXPECT_EQ(c.system->export_map().records.size(), m.records.size() + 12);
}

TEST_F(MapReload, AMapOfAnotherCameraOrFactorSetIsRefused) {
  MapState m = load();
  {
    MapState other = m;
    other.camera.fx += 1;
    System s(test::test_config(), test::shipped_network(), RunMode::kOffline);
    try {
      s.load_map(other, true);
      ADD_FAILURE() << "accepted another camera";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
    }
  }
  System s(test::test_config("pho"), test::shipped_network(), RunMode::kOffline);
  try {
    s.load_map(m, false);
    ADD_FAILURE() << "accepted another factor set";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pho+rep"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace df
