// The live viewer's server side (`dfslam run --view`): LivePublisher puts a running system into the
// store, ViewerServer serves it. A late client gets the whole map, only what changed is put again,
// clients that vanish or never read do not hold up publishing, and paths outside the store are refused.
#include "viz/live_publisher.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <set>

#include "http_probe.h"
#include "viz/live_page.h"
#include "viz/viewer_server.h"

namespace df {
namespace {

LiveCloud cloud_of(int points, float z) {
  LiveCloud c;
  for (int i = 0; i < points; ++i) {
    c.xyz.insert(c.xyz.end(), {0.01f * i, -0.02f * i, z});
    c.rgb.insert(c.rgb.end(), {std::uint8_t(i), 7, 9});
  }
  return c;
}

/// Update `n` of a small run: frames 3n..3n+2 (the first a keyframe), keyframe n new with a cloud.
LiveUpdate update_number(int n) {
  LiveUpdate u;
  u.camera = {200, 200, 127.5, 95.5, 256, 192};
  u.numbers = {{"frames", 3 * n + 3}};
  for (int k = 0; k <= n; ++k) u.keyframes.push_back({k, std::uint64_t(1), SE3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(k, 0, 0))});
  u.clouds[n] = cloud_of(100 + n, 1.0f + n);
  for (int f = 3 * n; f < 3 * n + 3; ++f)
    u.new_frames.push_back({f, 0.1 * f, n, Eigen::Vector3d(0.01 * f, 0, 0),
                            f == 3 * n ? LiveFrameState::kKeyframe : LiveFrameState::kTracked});
  u.current_frame = ImageRgb8(64, 48, Rgb8{10, 20, 30});
  u.current_frame_id = 3 * n + 2;
  return u;
}

std::set<std::string> changed(const ResourceStore& store, std::uint64_t since) {
  const auto paths = store.changed_since(since);
  return {paths.begin(), paths.end()};
}

void send_get(int sock, const std::string& target) {
  const std::string request = "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ASSERT_EQ(send(sock, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
}

class LivePublisherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    put_live_page(store, "test run", ThreeSources{});
    server.start("127.0.0.1", 0);
  }
  ResourceStore store;
  LiveViewOptions options;
  LivePublisher publisher{store, options};
  ViewerServer server{store};
};

TEST_F(LivePublisherTest, ALateClientGetsTheWholeMap) {
  for (int n = 0; n < 3; ++n) publisher.publish(update_number(n));
  // A browser opened now asks for everything since 0.
  const nlohmann::json answer = nlohmann::json::parse(test::http_get(server.port(), "/api/version?since=0").body);
  std::set<int> frames, keyframes;
  for (const auto& path : answer["changed"]) {
    const std::string p = path.get<std::string>();
    const test::HttpAnswer body = test::http_get(server.port(), p);
    ASSERT_EQ(body.status, 200) << p;
    if (p.rfind("/live/frames/", 0) == 0)
      for (const auto& row : nlohmann::json::parse(body.body)) frames.insert(row[0].get<int>());
    if (p.rfind("/live/clouds/", 0) == 0) {
      const int id = std::stoi(p.substr(std::strlen("/live/clouds/")));
      std::uint32_t count = 0;
      ASSERT_GE(body.body.size(), 4u);
      std::memcpy(&count, body.body.data(), 4);
      EXPECT_EQ(count, 100u + id);
      EXPECT_EQ(body.body.size(), 4 + 15 * std::size_t(count));
      float z = 0;
      std::memcpy(&z, body.body.data() + 4 + 8, 4);  // point 0's z
      EXPECT_FLOAT_EQ(z, 1.0f + id);
      keyframes.insert(id);
    }
  }
  EXPECT_EQ(frames, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(keyframes, (std::set<int>{0, 1, 2}));
  const nlohmann::json state = nlohmann::json::parse(test::http_get(server.port(), "/live/state.json").body);
  EXPECT_EQ(state["keyframes"].size(), 3u);
  EXPECT_EQ(state["frame_chunks"], 3);
  EXPECT_EQ(state["camera"]["fx"], 200.0);
  EXPECT_EQ(state["numbers"]["frames"], 9);
  EXPECT_EQ(test::http_get(server.port(), "/").status, 200);
  EXPECT_NE(test::http_get(server.port(), "/").body.find("/live.js"), std::string::npos);
}

TEST_F(LivePublisherTest, OnlyWhatChangedIsPutAgain) {
  publisher.publish(update_number(0));
  publisher.publish(update_number(1));
  const std::uint64_t seen = store.version();
  // Keyframe 0's pose moves (state only), one new frame, no depth changed.
  LiveUpdate u;
  u.keyframes = {{0, 2, SE3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0))},
                 {1, 1, SE3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0))}};
  u.new_frames.push_back({6, 0.6, 1, Eigen::Vector3d::Zero(), LiveFrameState::kTracked});
  publisher.publish(u);
  EXPECT_EQ(changed(store, seen), (std::set<std::string>{"/live/frames/000002.json", "/live/state.json"}));
  EXPECT_EQ(publisher.last().clouds, 0u);
  EXPECT_GT(publisher.last().state, 0u);
  // Keyframe 1's depth moved: only its cloud is put again.
  const std::uint64_t seen2 = store.version();
  LiveUpdate v = u;
  v.new_frames.clear();
  v.clouds[1] = cloud_of(50, 3.0f);
  publisher.publish(v);
  EXPECT_EQ(changed(store, seen2), (std::set<std::string>{"/live/clouds/1.bin", "/live/state.json"}));
  EXPECT_EQ(publisher.last().clouds_sent, 1);
}

TEST_F(LivePublisherTest, TheAlignedGroundTruthIsSentWholeWithEveryState) {
  LiveUpdate u = update_number(0);
  publisher.publish(u);
  nlohmann::json state = nlohmann::json::parse(test::http_get(server.port(), "/live/state.json").body);
  EXPECT_TRUE(state["groundtruth"].empty());  // no ground truth: nothing drawn
  u = update_number(1);
  u.groundtruth = {Eigen::Vector3d(0.1234, -2, 3), Eigen::Vector3d(1, 2, 3.5)};
  publisher.publish(u);
  state = nlohmann::json::parse(test::http_get(server.port(), "/live/state.json").body);
  ASSERT_EQ(state["groundtruth"].size(), 6u);  // x, y, z per position, rounded like the poses
  EXPECT_NEAR(state["groundtruth"][0].get<double>(), 0.1234, 1e-3);
  EXPECT_EQ(state["groundtruth"][1].get<double>(), -2.0);
  EXPECT_EQ(state["groundtruth"][5].get<double>(), 3.5);
}

TEST_F(LivePublisherTest, ClientsThatVanishOrNeverReadDoNotHoldUpPublishing) {
  // A resource far larger than the socket buffers, so that the server is still writing when the
  // client goes away. (The server also ignores SIGPIPE; this test passes without that guard too,
  // cpp-httplib stopping at the first failed send, so it does not prove the guard needed.)
  LiveUpdate big = update_number(0);
  big.clouds[0] = cloud_of(1 << 20, 1.0f);  // 15 MB
  publisher.publish(big);
  // A client that asks and never reads: the server's thread stays blocked writing to it.
  const int stalled = test::connect_loopback(server.port());
  ASSERT_GE(stalled, 0);
  send_get(stalled, "/live/clouds/0.bin");
  for (int i = 0; i < 20; ++i) {
    // Clients that ask and then vanish with a reset.
    const int sock = test::connect_loopback(server.port());
    ASSERT_GE(sock, 0);
    send_get(sock, "/live/clouds/0.bin");
    char first[64];
    ASSERT_GT(recv(sock, first, sizeof first, 0), 0);  // the answer has started
    const linger reset{1, 0};
    setsockopt(sock, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
    close(sock);
    // The system keeps publishing meanwhile (a hang here fails by the test's timeout).
    publisher.publish(update_number(1 + i % 3));
  }
  EXPECT_EQ(publisher.updates(), 21);
  const test::HttpAnswer state = test::http_get(server.port(), "/live/state.json");
  EXPECT_EQ(state.status, 200);
  EXPECT_EQ(nlohmann::json::parse(state.body)["update"], 21);
  close(stalled);
}

TEST_F(LivePublisherTest, RefusesPathsOutsideItsResources) {
  publisher.publish(update_number(0));
  for (const char* target : {"/../live/state.json", "/live/../index.html", "/live/clouds/../../../etc/passwd",
                             "/%2e%2e/live/state.json", "/live/%2e%2e/live.js", "//live/state.json", "/live\\state.json"})
    EXPECT_EQ(test::http_get(server.port(), target).status, 403) << target;
  for (const char* target : {"/live/clouds/7.bin", "/live/frames/999999.json", "/etc/passwd", "/live/"})
    EXPECT_EQ(test::http_get(server.port(), target).status, 404) << target;
}

TEST(LiveCloud, Encoding) {
  const LiveCloud c = cloud_of(3, 2.0f);
  const std::string body = encode_live_cloud(c);
  ASSERT_EQ(body.size(), 4u + 3 * 15);
  std::uint32_t n = 0;
  std::memcpy(&n, body.data(), 4);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(static_cast<std::uint8_t>(body[4 + 36 + 3]), 1);  // point 1's red
  EXPECT_EQ(encode_live_cloud(LiveCloud{}).size(), 4u);
}

}  // namespace
}  // namespace df
