// Writes the test run folder's report (run_fixture.h) to ARGV[1]/report.html, with the run's
// summary.json copied beside it as fixture_summary.json: the input of the browser test
// (web/test/report_browser.mjs, run by tests/viz/browser_test.sh).
#include <filesystem>
#include <iostream>

#include "run_fixture.h"
#include "viz/run_report.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_fixture_report OUT_DIR\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  df::test::RunFixture fixture;
  df::ReportOptions options;
  options.three_dir = DFSLAM_TEST_THREE_DIR;
  const df::BuiltReport report = df::build_report(fixture.run_dir, options);
  if (!report.three_missing.empty()) {
    std::cerr << "make_fixture_report: " << report.three_missing << "\n";
    return 3;
  }
  df::write_report(report, out / "report.html", true);
  std::filesystem::copy_file(fixture.run_dir / "summary.json", out / "fixture_summary.json",
                             std::filesystem::copy_options::overwrite_existing);
  return 0;
}
