#pragma once
// The map file (`dfslam run --save-map FILE`, `--load-map FILE`, `dfslam map info|export FILE`):
// a MapState (slam/map_state.h) in a versioned binary container, little-endian:
//
//   offset  size  field
//        0     8  magic "DFSLMAP\x1a"
//        8     4  format version (kMapFileVersion)
//       12     4  reserved, 0
//       16     8  payload size [bytes]
//       24     8  FNV-1a 64-bit checksum of the payload
//       32     …  payload: identity (model hash, camera, a, code size, levels, factor set, gauge
//                 pose), keyframes (images, pyramid, network outputs, pose, code, covariance,
//                 features), frame records, keyframe pairs, linear priors — see map_file.cpp
//
// Numbers are written as their IEEE bits (doubles as doubles, floats as floats), so a map read
// back is the saved one to the last bit. Reading checks the header (not a map file, another
// version, truncated, trailing bytes, checksum) and then every count, size and index of the
// payload against what it must be, and throws InputError naming the file and what is wrong; a
// file that loads is safe to hand to System::load_map.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "io/atomic_file.h"
#include "slam/map_state.h"

namespace df {

inline constexpr std::uint32_t kMapFileVersion = 1;
inline constexpr std::size_t kMapHeaderBytes = 32;

/// The file's bytes.
std::string encode_map(const MapState& map);
/// The map in `bytes`; `file` names it in errors (InputError).
MapState decode_map(std::string_view bytes, const std::string& file);
/// Header with a valid checksum around `payload` (tests and the fuzz target reach the payload
/// parser with it).
std::string pack_map_payload(std::string_view payload, std::uint32_t version = kMapFileVersion);

/// Writes the map atomically (io/atomic_file.h): never over an existing file unless `overwrite`.
void save_map_file(const std::filesystem::path& path, const MapState& map, Overwrite overwrite = Overwrite::kNo);
/// Reads and checks a map file (InputError naming it).
MapState load_map_file(const std::filesystem::path& path);

/// The identity of a network: FNV-1a over its model folder's config.json and weights.pt (InputError
/// naming the file when one cannot be read).
std::uint64_t model_folder_hash(const std::string& folder);

/// What the current run uses, to compare with a map.
struct MapIdentity {
  std::uint64_t model_hash = 0;  ///< 0: not checked
  PinholeCamera camera;
  double avg_depth = 0;
  int code_size = 0;
  int network_levels = 0;
};
/// InputError naming `file` and each thing that differs (network weights, camera, a, code size,
/// levels) when `map` was made with another network or camera.
void check_map_identity(const MapState& map, const MapIdentity& current, const std::string& file);

/// Counts for `dfslam map info`.
struct MapInfo {
  int keyframes = 0, frames = 0, tracked = 0, pairs = 0, reprojection_pairs = 0, geometric_pairs = 0,
      loop_pairs = 0, priors = 0;
  int factors = 0;  ///< factors the map's graph holds when loaded (2 per pair per kind, code priors, gauge, priors)
  int keypoints = 0;
};
MapInfo map_info(const MapState& map);
/// "%016x" of a hash.
std::string hash_hex(std::uint64_t hash);

}  // namespace df
