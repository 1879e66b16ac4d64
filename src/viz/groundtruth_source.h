#pragma once
// Where a run's ground truth comes from: a file given on the command line, else the
// groundtruth.txt of the sequence the run read (summary.json's `source`, a folder path either as
// written, or beside the run folder).
#include <filesystem>
#include <optional>

#include "viz/run_folder.h"

namespace df {

/// `explicit_path` when not empty (InputError naming it when it is not a file); else the source
/// folder's groundtruth.txt when one is found; else nothing.
std::optional<std::filesystem::path> find_groundtruth(const RunFolder& run, const std::filesystem::path& explicit_path);

}  // namespace df
