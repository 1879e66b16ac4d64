// libFuzzer target: saved map files (df::decode_map, slam/map_file.h). Bad input may only raise
// df::InputError; anything else escaping (or a sanitizer report) is a bug. Random bytes almost
// never pass the checksum, so an input whose first byte is 'm' has the rest packed as a payload with
// a valid header, which reaches the payload parser.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"
#include "slam/map_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string bytes(in);
  if (!in.empty() && in[0] == 'm') bytes = df::pack_map_payload(in.substr(1));
  try {
    const df::MapState m = df::decode_map(bytes, "map.dfmap");
    // What loads must write and load again, with the same contents.
    const df::MapState again = df::decode_map(df::encode_map(m), "map.dfmap");
    const df::MapInfo a = df::map_info(m), b = df::map_info(again);
    if (a.keyframes != b.keyframes || a.frames != b.frames || a.pairs != b.pairs || a.priors != b.priors ||
        a.keypoints != b.keypoints)
      __builtin_trap();
    (void)df::map_trajectory(m);
  } catch (const df::InputError&) {
  }
  return 0;
}
