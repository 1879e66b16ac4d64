#include "viz/viewer_server.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "http_probe.h"
#include "run_fixture.h"
#include "viz/request_path.h"
#include "viz/run_resources.h"

namespace df {
namespace {

class ViewerServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    store.put("/index.html", "text/html", "<html>page</html>");
    store.put("/data.json", "application/json", R"({"counts":{"keyframes":4}})");
    server.start("127.0.0.1", 0);
    ASSERT_GT(server.port(), 0);
  }
  ResourceStore store;
  ViewerServer server{store};
};

TEST_F(ViewerServerTest, ServesItsResources) {
  const test::HttpAnswer page = test::http_get(server.port(), "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.body, "<html>page</html>");
  EXPECT_EQ(test::http_get(server.port(), "/data.json").body, R"({"counts":{"keyframes":4}})");
  EXPECT_EQ(test::http_get(server.port(), "/nothing_here.png").status, 404);
}

TEST_F(ViewerServerTest, RefusesPathsOutsideItsResources) {
  // A file that exists on every machine, reachable only if the server looked paths up on disk.
  for (const char* target : {"/../data.json", "/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/%2E%2E/data.json",
                             "/plots/..%2f..%2fetc/passwd", "//etc/passwd", "/etc/passwd", "/..", "/a/..",
                             "/%5c..%5cdata.json", "/data.json%00.png"}) {
    const test::HttpAnswer answer = test::http_get(server.port(), target);
    EXPECT_TRUE(answer.status == 403 || answer.status == 404 || answer.status == 400) << target << ": " << answer.status;
    EXPECT_EQ(answer.body.find("root:"), std::string::npos) << target;
    EXPECT_EQ(answer.body.find("keyframes"), std::string::npos) << target;
  }
  EXPECT_EQ(test::http_get(server.port(), "/%2e%2e/data.json").status, 403);
  EXPECT_EQ(test::http_get(server.port(), "/../data.json").status, 403);
}

TEST_F(ViewerServerTest, RefusesAPortInUse) {
  ResourceStore other_store;
  ViewerServer second(other_store);
  try {
    second.start("127.0.0.1", server.port());
    FAIL() << "a second server bound port " << server.port();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(server.port())), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::http_get(server.port(), "/").status, 200);  // the first one is unharmed
}

TEST_F(ViewerServerTest, ALateClientGetsTheWholeCurrentData) {
  EXPECT_EQ(test::http_get(server.port(), "/data.json").status, 200);  // an early client
  const std::uint64_t seen = store.version();
  store.put("/data.json", "application/json", R"({"counts":{"keyframes":5}})");  // what a live run would do
  const test::HttpAnswer late = test::http_get(server.port(), "/data.json");
  EXPECT_EQ(late.body, R"({"counts":{"keyframes":5}})");
  const nlohmann::json version =
      nlohmann::json::parse(test::http_get(server.port(), "/api/version?since=" + std::to_string(seen)).body);
  EXPECT_EQ(version["version"], store.version());
  EXPECT_EQ(version["changed"], nlohmann::json::array({"/data.json"}));
}

TEST(ViewerServer, ServesABuiltReport) {
  test::RunFixture fixture;
  ReportOptions options;
  options.three_dir = DFSLAM_TEST_THREE_DIR;
  const BuiltReport report = build_report(fixture.run_dir, options);
  ResourceStore store;
  put_report_resources(report, store);
  ViewerServer server(store);
  server.start("127.0.0.1", 0);
  EXPECT_EQ(test::http_get(server.port(), "/").body, report.html);
  EXPECT_EQ(nlohmann::json::parse(test::http_get(server.port(), "/data.json").body), report.data);
  EXPECT_EQ(test::http_get(server.port(), "/plots/trajectory.png").status, 200);
  server.stop();
  EXPECT_EQ(test::http_get(server.port(), "/").status, 0);  // stopped: nobody answers
}

TEST(RequestPath, Verdicts) {
  EXPECT_EQ(classify_request_path("/"), PathVerdict::kLookUp);
  EXPECT_EQ(classify_request_path("/plots/a..b.png"), PathVerdict::kLookUp);
  EXPECT_EQ(classify_request_path("/.."), PathVerdict::kForbidden);
  EXPECT_EQ(classify_request_path("/a/../b"), PathVerdict::kForbidden);
  EXPECT_EQ(classify_request_path("x"), PathVerdict::kForbidden);
  EXPECT_EQ(classify_request_path(""), PathVerdict::kForbidden);
  EXPECT_EQ(classify_request_path("//etc/passwd"), PathVerdict::kForbidden);
  EXPECT_EQ(classify_request_path("/a\\b"), PathVerdict::kForbidden);
  EXPECT_EQ(classify_request_path(std::string("/a\0b", 4)), PathVerdict::kForbidden);
}

}  // namespace
}  // namespace df
