#pragma once
/// @file
/// Whole-file writes that never leave a torn file behind.

#include <string>

#include "grasp/common/errors.hpp"

namespace grasp {

/// Writes `contents` to `path` atomically: a temporary file in the same folder,
/// flushed to disk, then renamed over `path`. On failure the temporary is removed
/// and `path` is untouched. The file gets the permissions of any new file
/// (0666 less the process umask, read without changing it). Thread-safe.
/// @throws OutputError "path: cannot write: <reason>".
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace grasp
