#pragma once
// A small run folder as `dfslam run --eval` writes it (slam/run_outputs.h), in a fresh temporary
// folder, with its source sequence's groundtruth.txt beside it: a circle of 40 poses, 4 keyframes,
// a 500-point map and keyframe images.
#include <filesystem>
#include <string>

namespace df::test {

struct RunFixture {
  std::filesystem::path root;     ///< temporary folder, removed by the destructor
  std::filesystem::path run_dir;  ///< root/run
  std::filesystem::path source;   ///< root/seq (holds groundtruth.txt)
  RunFixture();
  ~RunFixture();
  RunFixture(const RunFixture&) = delete;
  RunFixture& operator=(const RunFixture&) = delete;
};

std::string read_text(const std::filesystem::path& path);
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace df::test
