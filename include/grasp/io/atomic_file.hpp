#pragma once
/// @file
/// Whole-file writes that never leave a torn file behind.

#include <stdexcept>
#include <string>

namespace grasp {

/// An output could not be written (the CLI's exit code 3).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes `contents` to `path` atomically: a temporary file in the same folder,
/// flushed to disk, then renamed over `path`. On failure the temporary is removed
/// and `path` is untouched.
/// @throws OutputError "path: cannot write: <reason>".
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace grasp
