#include "viz/run_report.h"

#include <gtest/gtest.h>

#include <regex>

#include "core/error.h"
#include "run_fixture.h"
#include "viz/report_page.h"

namespace df {
namespace {

ReportOptions options_with_three() {
  ReportOptions options;
  options.three_dir = DFSLAM_TEST_THREE_DIR;
  return options;
}

// The JSON in <script type="application/json" id="run-data">…</script>.
nlohmann::json embedded_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"run-data\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

// The page's markup: the HTML without the text between <script ...> and </script>, and with each
// data: URL cut to its first 30 characters (std::regex recurses per character).
std::string markup_of(const std::string& html) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = html.find("<script", at);
    if (open == std::string::npos) break;
    const std::size_t body = html.find('>', open);
    const std::size_t close = html.find("</script>", body);
    out.append(html, at, body + 1 - at);
    at = close;
  }
  out.append(html, at, std::string::npos);
  std::string cut;
  for (std::size_t i = 0; i < out.size();) {
    if (out.compare(i, 5, "data:") == 0) {
      const std::size_t end = out.find('"', i);
      cut.append(out, i, std::min<std::size_t>(30, end - i));
      i = end;
    } else {
      cut += out[i++];
    }
  }
  return cut;
}

// src= and href= targets in the markup that are neither inline (data:) nor fragments (#…).
std::vector<std::string> external_references(const std::string& html) {
  const std::string markup = markup_of(html);
  const std::regex reference(R"re(<[^>]*\b(src|href)\s*=\s*["']?([^"' >]*))re", std::regex::icase);
  std::vector<std::string> external;
  for (auto it = std::sregex_iterator(markup.begin(), markup.end(), reference); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2].str();
    if (target.rfind("data:", 0) != 0 && target.rfind("#", 0) != 0) external.push_back(target);
  }
  return external;
}

TEST(RunReport, TheReferenceCheckFindsExternalScriptsAndLinks) {
  const std::string bad = "<html><script src=\"https://cdn.example/three.js\"></script><script>var a = '<img src=x>';</script>"
                          "<link rel=stylesheet href='http://example.org/s.css'><img src=\"data:image/png;base64,AAAA\"></html>";
  EXPECT_EQ(external_references(bad), (std::vector<std::string>{"https://cdn.example/three.js", "http://example.org/s.css"}));
}

TEST(RunReport, PageIsSelfContained) {
  test::RunFixture fixture;
  const BuiltReport report = build_report(fixture.run_dir, options_with_three());
  ASSERT_LT(markup_of(report.html).size(), 20000u);
  EXPECT_EQ(external_references(report.html), std::vector<std::string>{});
  std::size_t inline_images = 0;
  for (std::size_t at = report.html.find("src=\"data:image/png;base64,"); at != std::string::npos;
       at = report.html.find("src=\"data:image/png;base64,", at + 1))
    ++inline_images;
  EXPECT_EQ(inline_images, report.plots.size());
  EXPECT_EQ(report.html.find("<link"), std::string::npos);
  EXPECT_EQ(report.html.find("from \"http"), std::string::npos);  // no ES module imports from a host
  EXPECT_EQ(report.html.find("from 'http"), std::string::npos);
  if (report.three_missing.empty()) {
    EXPECT_NE(report.html.find("OrbitControls"), std::string::npos);  // three.js inline
  } else {
    GTEST_SKIP() << "three.js not installed in the build tree (scripts/setup.sh): " << report.three_missing;
  }
}

TEST(RunReport, HoldsTheSummaryCounts) {
  test::RunFixture fixture;
  const BuiltReport report = build_report(fixture.run_dir, options_with_three());
  const nlohmann::json data = embedded_data(report.html);
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(fixture.run_dir / "summary.json"));
  for (const char* key : {"frames", "keyframes", "one_way_frames", "lost", "relocalised", "loops_local"})
    EXPECT_EQ(data["counts"][key], summary[key]) << key;
  EXPECT_EQ(data["summary"], summary);
  EXPECT_EQ(data["keyframes"].size(), summary["keyframes"].get<std::size_t>());
  EXPECT_EQ(data["trajectory"].size(), 3u * 40);
  EXPECT_EQ(data["points"]["positions"].size(), 3u * 500);
  EXPECT_EQ(data["points"]["count_total"], 500);
}

TEST(RunReport, GroundTruthFromTheSourceFolderIsAlignedIntoTheEstimateFrame) {
  test::RunFixture fixture;
  const BuiltReport report = build_report(fixture.run_dir, options_with_three());
  ASSERT_TRUE(report.groundtruth.has_value());
  EXPECT_EQ(*report.groundtruth, fixture.source / "groundtruth.txt");
  ASSERT_FALSE(report.data["ate"].is_null());
  EXPECT_LT(report.data["ate"]["rmse_m"].get<double>(), 1e-6);  // the fixture's truth is a Sim3 of the estimate
  EXPECT_NEAR(report.data["ate"]["scale"].get<double>(), 2.0, 1e-6);
  const nlohmann::json& gt = report.data["groundtruth"];
  const nlohmann::json& est = report.data["trajectory"];
  ASSERT_EQ(gt.size(), est.size());
  for (std::size_t i = 0; i < gt.size(); ++i) EXPECT_NEAR(gt[i].get<double>(), est[i].get<double>(), 2e-3) << i;
  int ate_plots = 0, rpe_plots = 0;
  for (const ReportPlot& plot : report.plots) {
    ate_plots += plot.name == "ate.png";
    rpe_plots += plot.name == "rpe.png" && plot.png.size() > 1000;
  }
  EXPECT_EQ(ate_plots, 1);
  EXPECT_EQ(rpe_plots, 1);  // relative pose error over time, at the alignment's scale
}

TEST(RunReport, WithoutGroundTruthThereIsNoAlignment) {
  test::RunFixture fixture;
  std::filesystem::remove(fixture.source / "groundtruth.txt");
  const BuiltReport report = build_report(fixture.run_dir, options_with_three());
  EXPECT_FALSE(report.groundtruth.has_value());
  EXPECT_TRUE(report.data["ate"].is_null());
  EXPECT_TRUE(report.data["groundtruth"].empty());
  for (const ReportPlot& plot : report.plots) EXPECT_TRUE(plot.name != "ate.png" && plot.name != "rpe.png") << plot.name;
}

TEST(RunReport, AGivenGroundTruthFileMustExist) {
  test::RunFixture fixture;
  ReportOptions options = options_with_three();
  options.groundtruth = fixture.root / "no_such_gt.txt";
  try {
    build_report(fixture.run_dir, options);
    FAIL() << "a missing ground-truth file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_gt.txt"), std::string::npos) << e.what();
  }
}

TEST(RunReport, WithoutThreeJsThePageSaysSoAndStillHasTheData) {
  test::RunFixture fixture;
  ReportOptions options;
  options.three_dir = fixture.root / "no_three";
  const BuiltReport report = build_report(fixture.run_dir, options);
  EXPECT_NE(report.three_missing.find("npm"), std::string::npos) << report.three_missing;
  EXPECT_NE(report.html.find("The 3-D view is unavailable"), std::string::npos);
  EXPECT_EQ(report.html.find("OrbitControls = "), std::string::npos);
  EXPECT_EQ(embedded_data(report.html)["counts"]["keyframes"], 4);
}

TEST(RunReport, WritesPlotsBesideThePageAndRefusesToOverwriteWithoutForce) {
  test::RunFixture fixture;
  const BuiltReport report = build_report(fixture.run_dir, options_with_three());
  const std::filesystem::path html = fixture.root / "report.html";
  const auto written = write_report(report, html, false);
  ASSERT_EQ(written.size(), 1 + report.plots.size());
  for (const auto& path : written) EXPECT_GT(std::filesystem::file_size(path), 100u) << path;
  EXPECT_TRUE(std::filesystem::exists(fixture.root / "report_trajectory.png"));
  EXPECT_TRUE(std::filesystem::exists(fixture.root / "report_keyframes.png"));
  EXPECT_THROW(write_report(report, html, false), InputError);
  EXPECT_NO_THROW(write_report(report, html, true));
}

TEST(RunReport, AnUnreadableKeyframeImageIsNamed) {
  test::RunFixture fixture;
  test::write_text(fixture.run_dir / "keyframes" / "000002_depth.png", "not a png");
  try {
    build_report(fixture.run_dir, options_with_three());
    FAIL() << "a broken depth image was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000002_depth.png"), std::string::npos) << e.what();
  }
}

TEST(ReportPage, EscapesScriptEndTagsAndEncodesBase64) {
  EXPECT_EQ(escape_for_script("a</script>b</SCRIPT>"), "a<\\/script>b<\\/SCRIPT>");
  EXPECT_EQ(escape_for_script("x</div>"), "x</div>");
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(escape_html("<a href=\"x\">&"), "&lt;a href=&quot;x&quot;&gt;&amp;");
}

TEST(ReportPage, DataWithAScriptEndTagStaysInsideItsScript) {
  ThreeSources none;
  none.missing = "test";
  const nlohmann::json data = {{"counts", {{"frames", 1}}}, {"note", "</script><script>alert(1)"}};
  const std::string html = render_report_page("t", data, none, {});
  EXPECT_EQ(embedded_data(html)["note"], "</script><script>alert(1)");
}

}  // namespace
}  // namespace df

namespace df {
namespace {

// The frustums' field of view: the run's camera from summary.json when it has one (dfslam run
// writes it), the fixed frustum_fov_deg only for older run folders.
TEST(RunReport, FrustumsUseTheRunsCamera) {
  test::RunFixture fixture;
  const BuiltReport older = build_report(fixture.run_dir, options_with_three());
  EXPECT_TRUE(older.data["frustum"]["camera"].is_null());
  nlohmann::json summary = nlohmann::json::parse(test::read_text(fixture.run_dir / "summary.json"));
  summary["camera"] = {{"fx", 200.0}, {"fy", 190.0}, {"cx", 127.5}, {"cy", 95.5}, {"width", 256}, {"height", 192}};
  test::write_text(fixture.run_dir / "summary.json", summary.dump());
  const BuiltReport report = build_report(fixture.run_dir, options_with_three());
  EXPECT_EQ(report.data["frustum"]["camera"], summary["camera"]);
  EXPECT_EQ(embedded_data(report.html)["frustum"]["camera"]["fy"], 190.0);
  summary["camera"]["fx"] = 0;  // not a camera: ignored
  test::write_text(fixture.run_dir / "summary.json", summary.dump());
  EXPECT_TRUE(build_report(fixture.run_dir, options_with_three()).data["frustum"]["camera"].is_null());
}

}  // namespace
}  // namespace df
