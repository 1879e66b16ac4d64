#pragma once
// PLY point clouds (Turk's polygon file format), as MeshLab, CloudCompare and Open3D read them.
// The writer produces binary little-endian files with vertex properties
//   float x y z, [float nx ny nz], [uchar red green blue], [float quality (the confidence)]
// The reader accepts ascii, binary_little_endian and binary_big_endian files, reads the vertex
// element's x y z (any numeric type), nx ny nz and red green blue (uchar) when present, and skips
// other properties and elements (faces, ...).
#include <string>
#include <string_view>

#include "io/atomic_file.h"
#include "io/point_cloud.h"

namespace df {

/// The bytes of a binary little-endian PLY file. std::invalid_argument when colours or normals
/// are neither empty nor one per point.
std::string encode_ply(const PointCloud& cloud);
/// Writes atomically; refuses to replace an existing file unless `overwrite` is kYes.
void write_ply(const std::string& path, const PointCloud& cloud, Overwrite overwrite = Overwrite::kNo);

/// Parses PLY bytes; InputError(file, line, field) for a malformed header, InputError(file) for
/// truncated or malformed data.
PointCloud decode_ply(std::string_view bytes, const std::string& file);
PointCloud read_ply(const std::string& path);

}  // namespace df
