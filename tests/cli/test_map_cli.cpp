// Saved maps through the program: `dfslam run --save-map` writes a map that `dfslam map info`
// describes and `dfslam map export --ply` turns into the run's own map.ply, byte for byte; a map is
// never written over a file without --force (and never over a file that is not a map); `--load-map`
// continues mapping or, with --localize, only tracks in it; truncated, corrupted and foreign maps
// are refused with a message naming the file and the fault; `dfslam report` and `dfslam view` show a
// map file as they show a run.
#include <csignal>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "cli/cli_test_util.h"
#include "viz/http_probe.h"

namespace df::test {
namespace {
namespace fs = std::filesystem;

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(slurp(out / "summary.json")); }

/// One run that saved its map, shared by the tests of this file.
struct SavedRun {
  TempDir dir;
  fs::path out, map;
  SavedRun() : out(dir.path() / "run"), map(dir.path() / "m.dfmap") {
    const RunResult r = run_dfslam({"run", small_sequence(), "--out", out.string(), "--save-map", map.string(), "--quiet"},
                                   dir);
    EXPECT_EQ(r.exit_code, 0) << r.all();
  }
};
const SavedRun& saved() {
  static SavedRun run;
  return run;
}

TEST(MapCli, InfoDescribesTheSavedMap) {
  const SavedRun& s = saved();
  TempDir t;
  const RunResult r = run_dfslam({"map", "info", s.map.string()}, t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const nlohmann::json sum = summary_of(s.out);
  EXPECT_CONTAINS(r.out, "version 1");
  EXPECT_CONTAINS(r.out, "keyframes:    " + std::to_string(sum["keyframes"].get<int>()));
  EXPECT_CONTAINS(r.out, "frames:       8 (" + std::to_string(sum["tracked"].get<int>()) + " tracked)");
  EXPECT_CONTAINS(r.out, "model hash");
  EXPECT_EQ(sum["map_saved"], s.map.string());
}

TEST(MapCli, ExportWritesTheRunsPointCloudByteForByte) {
  const SavedRun& s = saved();
  TempDir t;
  const RunResult r = run_dfslam({"map", "export", s.map.string(), "--ply", t / "cloud.ply"}, t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const std::string cloud = slurp(t / "cloud.ply");
  EXPECT_GT(cloud.size(), 1000u);
  EXPECT_TRUE(cloud == slurp(s.out / "map.ply")) << "the exported cloud differs from the run's map.ply";
  // Not over an existing file unless --force.
  write_text(t / "mine.ply", "keep");
  const RunResult again = run_dfslam({"map", "export", s.map.string(), "--ply", t / "mine.ply"}, t);
  EXPECT_NE(again.exit_code, 0);
  EXPECT_CONTAINS(again.err, "mine.ply");
  EXPECT_EQ(slurp(t / "mine.ply"), "keep");
}

TEST(MapCli, ReportAndViewShowASavedMap) {
  const SavedRun& s = saved();
  const nlohmann::json sum = summary_of(s.out);
  TempDir t;
  const RunResult report = run_dfslam({"report", s.map.string(), "--out", t / "map.html"}, t);
  ASSERT_EQ(report.exit_code, 0) << report.all();
  EXPECT_CONTAINS(slurp(t / "map.html"), "dfslam map m.dfmap");
  EXPECT_TRUE(fs::exists(t / "map_trajectory.png"));

  Process view({"view", s.map.string(), "--port", "0"}, t.path());
  int port = 0;
  const std::regex url(R"(at http://127\.0\.0\.1:(\d+)/)");
  for (int i = 0; i < 1200 && port == 0; ++i) {
    for (const auto& e : fs::directory_iterator(t.path())) {
      std::smatch m;
      const std::string text = e.path().filename().string().rfind("stdout.", 0) == 0 ? slurp(e.path()) : "";
      if (std::regex_search(text, m, url)) port = std::stoi(m[1].str());
    }
    if (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_GT(port, 0) << "no URL printed";
  const HttpAnswer data = http_get(port, "/data.json");
  ASSERT_EQ(data.status, 200);
  const nlohmann::json d = nlohmann::json::parse(data.body);
  // The map's keyframes and the trajectory of its tracked frames, as the run had them.
  EXPECT_EQ(d["keyframes"].size(), sum["keyframes"].get<std::size_t>());
  EXPECT_EQ(d["trajectory"].size(), 3 * sum["tracked"].get<std::size_t>());
  EXPECT_EQ(d["counts"]["frames"], 8);
  EXPECT_FALSE(d["points"]["positions"].empty()) << "no cloud";
  view.signal(SIGTERM);
  const RunResult r = view.wait();
  EXPECT_EQ(r.exit_code, 0) << r.all();
}

TEST(MapCli, SaveMapNeverReplacesAFileThatIsNotAMap) {
  TempDir t;
  write_text(t / "notes.txt", "keep");
  for (bool force : {false, true}) {
    std::vector<std::string> args = {"run", small_sequence(), "--out", t / ("out" + std::to_string(force)),
                                     "--save-map", t / "notes.txt", "--quiet"};
    if (force) args.push_back("--force");
    const RunResult r = run_dfslam(args, t);
    EXPECT_NE(r.exit_code, 0) << r.all();
    EXPECT_CONTAINS(r.err, "notes.txt");
    EXPECT_EQ(slurp(t / "notes.txt"), "keep");
    EXPECT_FALSE(fs::exists(t / ("out" + std::to_string(force))));  // refused before any work
  }
}

TEST(MapCli, LocalisationUsesTheMapWithoutChangingIt) {
  const SavedRun& s = saved();
  TempDir t;
  const std::string before = slurp(s.map);
  const RunResult r =
      run_dfslam({"run", small_sequence(), "--out", t / "loc", "--load-map", s.map.string(), "--localize", "--quiet"}, t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const nlohmann::json a = summary_of(s.out), b = summary_of(t.path() / "loc");
  EXPECT_EQ(b["keyframes"], a["keyframes"]);  // nothing added
  EXPECT_EQ(b["one_way_frames"], 0);
  EXPECT_GE(b["relocalised"].get<int>(), 1);
  // The first frame found its place in the loaded map: summary.json says how.
  ASSERT_EQ(b["relocalisations"].size(), std::size_t(b["relocalised"].get<int>()));
  EXPECT_EQ(b["relocalisations"][0]["frame"], 0);
  EXPECT_EQ(b["relocalisations"][0]["lost_frames_before"], 0);
  const std::string by = b["relocalisations"][0]["by"];
  EXPECT_TRUE(by == "appearance" || by == "alignment") << by;
  EXPECT_EQ(b["localize"], true);
  EXPECT_TRUE(slurp(s.map) == before);
  // --localize needs a map, and does not save one.
  EXPECT_EQ(run_dfslam({"run", small_sequence(), "--out", t / "x", "--localize"}, t).exit_code, 2);
  EXPECT_EQ(run_dfslam({"run", small_sequence(), "--out", t / "y", "--load-map", s.map.string(), "--localize",
                        "--save-map", t / "z.dfmap"},
                       t)
                .exit_code,
            2);
}

TEST(MapCli, MappingContinuesFromALoadedMapAndSavesTheWhole) {
  const SavedRun& s = saved();
  TempDir t;
  const RunResult r = run_dfslam({"run", small_sequence(), "--out", t / "more", "--load-map", s.map.string(),
                                  "--save-map", t / "more.dfmap", "--quiet"},
                                 t);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const RunResult info = run_dfslam({"map", "info", t / "more.dfmap"}, t);
  ASSERT_EQ(info.exit_code, 0) << info.all();
  EXPECT_CONTAINS(info.out, "frames:       16");  // the loaded map's 8 and this run's 8
}

TEST(MapCli, TruncatedCorruptedAndForeignMapsAreRefused) {
  const SavedRun& s = saved();
  TempDir t;
  const std::string bytes = slurp(s.map);
  write_text(t / "truncated.dfmap", bytes.substr(0, bytes.size() / 2));
  std::string flipped = bytes;
  flipped[bytes.size() / 3] = char(flipped[bytes.size() / 3] ^ 0x01);
  write_text(t / "flipped.dfmap", flipped);
  write_text(t / "text.dfmap", "hello\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated.dfmap", "truncated"}, {"flipped.dfmap", "checksum"}, {"text.dfmap", "not a dfslam map"}};
  for (const auto& [name, fault] : cases) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"map", "info", t / name},
          std::vector<std::string>{"run", small_sequence(), "--out", t / ("out_" + name), "--load-map", t / name}}) {
      const RunResult r = run_dfslam(args, t);
      EXPECT_EQ(r.exit_code, 1) << r.all();
      EXPECT_CONTAINS(r.err, name);
      EXPECT_CONTAINS(r.err, fault);
    }
    EXPECT_FALSE(fs::exists(t / ("out_" + name)));
  }
  // Another network: the same architecture with other bytes (a reformatted config) has another hash.
  fs::copy(DFSLAM_MODEL_DIR "/default", t / "model", fs::copy_options::recursive);
  write_text(t / "model/config.json", slurp(t / "model/config.json") + "\n");
  const RunResult r = run_dfslam(
      {"run", small_sequence(), "--out", t / "other", "--load-map", s.map.string(), "--model", t / "model", "--quiet"}, t);
  EXPECT_EQ(r.exit_code, 1) << r.all();
  EXPECT_CONTAINS(r.err, s.map.string());
  EXPECT_CONTAINS(r.err, "network weights");
}

}  // namespace
}  // namespace df::test
