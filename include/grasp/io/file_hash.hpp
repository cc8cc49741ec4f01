#pragma once
/// @file
/// Content hashes of input files, so that an output names exactly what it read.

#include <string>

namespace grasp {

/// The SHA-256 of a file's bytes as lowercase hex. @throws FileError.
std::string sha256_file(const std::string& path);

}  // namespace grasp
