#pragma once
// Output files are written to a temporary name beside the target and renamed into place, so a
// crash never leaves a half-written result (DESIGN.md section 3), and existing files are only
// replaced when the caller says so: nothing a user already has is overwritten by accident.
#include <filesystem>
#include <string_view>

namespace df {

enum class Overwrite { kNo, kYes };

/// Writes `bytes` to `path` atomically. Throws InputError naming the file when it exists and
/// `overwrite` is kNo, when its folder does not exist, or when writing fails.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes, Overwrite overwrite = Overwrite::kNo);

/// Checks, before any work starts, that `path` could be written: a non-empty name, not a folder,
/// not existing unless `overwrite` is kYes, in a folder that exists and is writable. Throws
/// InputError naming the file otherwise. (The write itself checks again; this is so that a long
/// run does not find out at its end.)
void check_output_file(const std::filesystem::path& path, Overwrite overwrite);

/// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace df
