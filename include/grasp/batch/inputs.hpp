#pragma once
/// @file
/// The meshes of a `grasp batch` run: files, folders and list files.

#include <string>
#include <vector>

namespace grasp {

/// File name extensions (lower case, no dot) that folder searches pick up.
const std::vector<std::string>& mesh_extensions();

/// Expands files and folders (searched recursively for mesh_extensions(), in any
/// letter case) into a sorted list of normalised paths without duplicates. A file
/// given by name is kept whatever its extension, and so is a missing path with an
/// extension (its record will be the error).
/// @throws std::invalid_argument "PATH: no such file or folder" for a missing path
///   without an extension (a mistyped folder, most likely).
std::vector<std::string> collect_meshes(const std::vector<std::string>& inputs);

/// Reads one path a line ("-" for standard input); white space around a path (and
/// CRs) is cut, blank lines and lines starting with # are skipped.
/// @throws std::invalid_argument when the file cannot be read.
std::vector<std::string> read_list_file(const std::string& path);

}  // namespace grasp
