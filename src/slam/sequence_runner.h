#pragma once
// Feeds a sequence (any io source) through the frame pipeline into the system: offline, every
// frame as fast as it goes; realtime, each frame at its timestamp (waiting when early, dropping it
// when the system is more than one frame interval behind), as a live camera would deliver them.
// A frame whose image is missing or unreadable is skipped with a warning and counted; the run
// stops early, with everything so far intact, when `stop` becomes true (SIGINT, SIGTERM).
//
// Offline, a reader thread loads and rectifies the next frames while the system works on the
// current one (decoding the image and building its pyramid were 4 % of a run's wall time, with the
// second core idle): frames still reach the system one by one in source order, so the run is the
// same as without it. Realtime, frames are read on the calling thread, so that a frame is read
// only when it is due.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "io/sequence.h"
#include "slam/frame.h"
#include "slam/system.h"

namespace df {

struct RunSettings {
  bool realtime = false;   ///< pace frames at their timestamps and drop late ones
  int first_frame = 0;     ///< skip frames before this index (indexed sequences)
  int max_frames = 0;      ///< stop after this many frames read (0: all)
  int read_ahead = 2;      ///< offline: frames the reader thread prepares ahead (0: read on the calling thread)
  const std::atomic<bool>* stop = nullptr;  ///< set to end the run early
};

struct RunProgress {
  int frame = 0;           ///< frames read so far
  int total = 0;           ///< frames in the sequence (0 for streams)
  double fps = 0;          ///< frames processed per wall second so far
  int keyframes = 0, lost = 0, dropped = 0;
  const ImageRgb8* colour = nullptr;  ///< the input image of the frame processed last (for a viewer)
};

struct RunReport {
  int read = 0;         ///< frames taken from the source (processed, dropped or skipped)
  int processed = 0;    ///< handed to the system
  int skipped = 0;      ///< unreadable / missing images
  int dropped = 0;      ///< realtime: dropped because the system was behind
  bool interrupted = false;
  double wall_s = 0;    ///< [s] from the first frame to the end of System::finish
  std::vector<double> rectify_ms;  ///< per processed frame
  std::vector<std::string> warnings;
  ImageRgb8 last_colour;           ///< the input image of the frame processed last
};

/// Runs `sequence` through `system` and calls system.finish(). Throws InputError naming the
/// source when it holds no frame at all, or when no frame could be read.
RunReport run_sequence(Sequence& sequence, const FramePipeline& pipeline, System& system, const RunSettings& settings,
                       const std::function<void(const RunProgress&)>& progress = {});

}  // namespace df
