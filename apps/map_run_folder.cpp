#include "apps/map_run_folder.h"

#include "slam/map_file.h"
#include "slam/map_state.h"

namespace df::app {

bool is_map_file(const std::filesystem::path& path) { return std::filesystem::is_regular_file(path); }

RunFolder run_folder_of_map(const std::filesystem::path& file, const OutputOptions& output) {
  const MapState m = load_map_file(file);
  RunFolder run;
  run.dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  run.trajectory = map_trajectory(m);
  run.keyframes = map_keyframe_trajectory(m);
  run.map = map_point_cloud(m, output);
  const MapInfo info = map_info(m);  // the counts `dfslam map info` prints
  int lost = 0, relocalised = 0, one_way = 0;
  for (const FrameRecord& r : m.records) lost += r.lost, relocalised += r.relocalised, one_way += r.one_way;
  const PinholeCamera& c = m.camera;
  run.summary = {
      {"map_file", file.string()},
      {"factors", m.factors},
      {"frames", info.frames},
      {"tracked", info.tracked},
      {"keyframes", info.keyframes},
      {"one_way_frames", one_way},
      {"lost", lost},
      {"relocalised", relocalised},
      {"loop_pairs", info.loop_pairs},
      {"camera", {{"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}, {"width", c.width}, {"height", c.height}}},
  };
  return run;
}

BuiltReport build_report_of_run_or_map(const std::filesystem::path& path, const OutputOptions& output,
                                       const ReportOptions& options) {
  if (!is_map_file(path)) return build_report(path, options);
  return build_report(run_folder_of_map(path, output), "dfslam map " + path.filename().string(), options);
}

}  // namespace df::app
