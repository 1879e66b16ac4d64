// `dfslam run --view` end to end: a port in use is refused before any work, with a message that
// names it; clients that vanish mid-run do not stop or break the run; a client that connects after
// the run gets the whole map (every keyframe's cloud and every frame); paths outside the viewer's
// resources are refused; SIGTERM ends the lingering viewer with exit status 0; a bind beyond
// loopback is announced loudly; the viewer's options come from the config file's `live` section;
// an offline run's outputs are the same with and without the viewer.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "cli/cli_test_util.h"
#include "viz/http_probe.h"

namespace df::test {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// A socket listening on a free loopback port (closed by the destructor).
struct Listener {
  int sock = -1, port = 0;
  Listener() {
    sock = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(bind(sock, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(listen(sock, 4), 0);
    socklen_t n = sizeof a;
    getsockname(sock, reinterpret_cast<sockaddr*>(&a), &n);
    port = ntohs(a.sin_port);
  }
  ~Listener() { close(sock); }
};

/// Asks for `target` and goes away with a reset once the answer has started.
void vanish(int port, const std::string& target) {
  const int sock = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(sock, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string request = "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    if (send(sock, request.data(), request.size(), 0) > 0) {
      char first[16];
      recv(sock, first, sizeof first, 0);
    }
    const linger reset{1, 0};
    setsockopt(sock, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
  }
  close(sock);
}

/// The port of "live viewer at http://127.0.0.1:PORT/" in the file, waiting for it (0: never came).
int port_in(const fs::path& stdout_file) {
  const std::regex url(R"(live viewer at http://127\.0\.0\.1:(\d+)/)");
  for (int i = 0; i < 1200; ++i) {
    std::smatch m;
    const std::string text = slurp(stdout_file);
    if (std::regex_search(text, m, url)) return std::stoi(m[1].str());
    std::this_thread::sleep_for(50ms);
  }
  return 0;
}

TEST(LiveView, APortInUseIsRefusedBeforeAnyWork) {
  TempDir scratch;
  const std::string seq = small_sequence();
  Listener taken;
  const fs::path out = scratch / "out";
  const RunResult r = run_dfslam({"run", seq, "--out", out.string(), "--quiet", "--view", "--port", std::to_string(taken.port)},
                                 scratch);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_NE(r.err.find(std::to_string(taken.port)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("in use"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(partial_folders(out).empty());
}

TEST(LiveView, PortAndBindNeedView) {
  TempDir scratch;
  const RunResult r = run_dfslam({"run", small_sequence(), "--out", scratch / "o", "--port", "8123"}, scratch);
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_NE(r.all().find("--view"), std::string::npos) << r.all();
}

TEST(LiveView, ABindBeyondLoopbackIsAnnouncedLoudlyAndLoopbackIsNot) {
  TempDir scratch;
  const std::string seq = small_sequence();
  const RunResult open = run_dfslam({"run", seq, "--out", scratch / "open", "--quiet", "--view", "--bind",
                                     "0.0.0.0", "--port", "0", "--view-linger", "0"},
                                    scratch);
  EXPECT_EQ(open.exit_code, 0) << open.all();
  EXPECT_NE(open.err.find("*** WARNING: dfslam run --view listens on 0.0.0.0"), std::string::npos) << open.err;
  EXPECT_NE(open.out.find("live viewer at http://0.0.0.0:"), std::string::npos) << open.out;
  const RunResult local = run_dfslam(
      {"run", seq, "--out", scratch / "local", "--quiet", "--view", "--port", "0", "--view-linger", "0"}, scratch);
  EXPECT_EQ(local.exit_code, 0) << local.all();
  EXPECT_EQ(local.err.find("WARNING"), std::string::npos) << local.err;
  EXPECT_NE(local.out.find("live viewer at http://127.0.0.1:"), std::string::npos) << local.out;
}

TEST(LiveView, AnOfflineRunGivesTheSameResultsWithAndWithoutTheViewer) {
  // The viewer reads the map between frames (the depth σ included, a covariance query on the
  // mapper's solver) and must change nothing.
  TempDir scratch;
  const std::string seq = small_sequence();
  const RunResult plain = run_dfslam({"run", seq, "--out", scratch / "plain", "--quiet"}, scratch);
  ASSERT_EQ(plain.exit_code, 0) << plain.all();
  const RunResult viewed = run_dfslam(
      {"run", seq, "--out", scratch / "viewed", "--quiet", "--view", "--port", "0", "--view-linger", "0"}, scratch);
  ASSERT_EQ(viewed.exit_code, 0) << viewed.all();
  EXPECT_TRUE(slurp(scratch / "plain/trajectory.txt") == slurp(scratch / "viewed/trajectory.txt"));
  EXPECT_TRUE(slurp(scratch / "plain/map.ply") == slurp(scratch / "viewed/map.ply"));
}

TEST(LiveView, LiveOptionsOutOfRangeInTheConfigFileAreRefused) {
  TempDir scratch;
  const fs::path config = scratch / "bad.yaml";
  std::ofstream(config) << "live:\n  poll_ms: 5\n";
  const RunResult r = run_dfslam({"--config", config.string(), "run", small_sequence(), "--out",
                                  scratch / "o", "--quiet", "--view", "--port", "0"},
                                 scratch);
  EXPECT_NE(r.exit_code, 0) << r.all();
  EXPECT_NE(r.err.find("live.poll_ms"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch / "o"));
}

TEST(LiveView, VanishingClientsDoNotStopTheRunAndALateClientGetsTheWholeMap) {
  TempDir scratch;
  const std::string seq = small_sequence();
  const fs::path out = scratch / "out";
  // The live viewer's options come from the configuration file (its `live` section).
  const fs::path config = scratch / "live.yaml";
  std::ofstream(config) << "live:\n  poll_ms: 1234\n  cloud_stride: 8\n";
  Process run({"--config", config.string(), "run", seq, "--out", out.string(), "--eval", "--quiet", "--view", "--port",
               "0", "--view-wait", "--view-linger", "120"},
              scratch.path());
  // Process names its output files itself: find the one that gets the URL.
  int port = 0;
  for (int i = 0; i < 1200 && port == 0; ++i) {
    for (const auto& e : fs::directory_iterator(scratch.path()))
      if (e.path().filename().string().rfind("stdout.", 0) == 0) port = port_in(e.path());
    if (port == 0) std::this_thread::sleep_for(50ms);
  }
  ASSERT_GT(port, 0) << "no URL printed";
  // The first poll starts the run (--view-wait); then clients come and go while it runs.
  if (http_get(port, "/api/version?since=0").status != 200) {
    run.signal(SIGTERM);
    const RunResult r = run.wait();
    FAIL() << "the first poll of port " << port << " got no answer; the run said: " << r.all();
  }
  int vanished = 0;
  while (!fs::exists(out / "summary.json") && vanished < 400) {
    for (const char* target : {"/three.min.js", "/live/state.json", "/live/frame.jpg", "/api/version?since=0"})
      vanish(port, target), ++vanished;
    std::this_thread::sleep_for(20ms);
  }
  for (int i = 0; i < 1200 && !fs::exists(out / "summary.json"); ++i) std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["frames"], 8);  // every frame processed: the run was not stopped
  EXPECT_EQ(summary["interrupted"], false);
  // The finished state was published before summary.json was written (apps/run_job.cpp).

  // A client that comes now asks for everything.
  const nlohmann::json version = nlohmann::json::parse(http_get(port, "/api/version?since=0").body);
  std::set<int> clouds, frames;
  for (const auto& p : version["changed"]) {
    const std::string path = p.get<std::string>();
    const HttpAnswer a = http_get(port, path);
    EXPECT_EQ(a.status, 200) << path;
    if (path.rfind("/live/clouds/", 0) == 0) {
      clouds.insert(std::stoi(path.substr(13)));
      EXPECT_GT(a.body.size(), 4u) << path;
    }
    if (path.rfind("/live/frames/", 0) == 0)
      for (const auto& row : nlohmann::json::parse(a.body)) frames.insert(row[0].get<int>());
  }
  const int keyframes = summary["keyframes"].get<int>();
  EXPECT_EQ(int(clouds.size()), keyframes);
  EXPECT_EQ(int(frames.size()), 8);
  const nlohmann::json state = nlohmann::json::parse(http_get(port, "/live/state.json").body);
  EXPECT_EQ(state["phase"], "finished");
  EXPECT_EQ(int(state["keyframes"].size()), keyframes);
  EXPECT_EQ(state["numbers"]["keyframes"], keyframes);
  EXPECT_TRUE(state["numbers"]["ate_sim3_rmse_m"].is_number()) << state["numbers"].dump();
  EXPECT_TRUE(state["edges"].is_array());
  EXPECT_EQ(state["poll_ms"], 1234);
  // --eval: the aligned ground truth of every frame, x, y, z each.
  EXPECT_EQ(state["groundtruth"].size(), 3u * 8u);
  EXPECT_EQ(http_get(port, "/live/sigma.png").status, 200);
  // Only the viewer's own resources, never files (summary.json lies beside nothing it serves).
  for (const char* target : {"/../summary.json", "/%2e%2e/%2e%2e/etc/passwd", "/live/../../out/summary.json", "//etc/passwd"})
    EXPECT_EQ(http_get(port, target).status, 403) << target;
  for (const char* target : {"/summary.json", "/etc/passwd", "/live/clouds/999.bin"})
    EXPECT_EQ(http_get(port, target).status, 404) << target;

  run.signal(SIGTERM);
  const RunResult r = run.wait();
  EXPECT_EQ(r.exit_code, 0) << r.all();
  EXPECT_NE(r.out.find("live viewer:"), std::string::npos) << r.out;  // the traffic line
  EXPECT_GT(vanished, 0);
}

}  // namespace
}  // namespace df::test
