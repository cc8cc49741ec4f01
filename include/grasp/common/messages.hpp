#pragma once
/// @file
/// Which warnings a person needs to see: the library messages that do not affect
/// the geometry (assimp's missing materials and textures) are minor, and a warning
/// repeated many times is one line with its count.

#include <string>
#include <vector>

namespace grasp {

/// An assimp message about materials or textures ("OBJ: Unable to locate material
/// file x.mtl"), which plays no part in planning.
bool is_minor_library_message(const std::string& warning);

/// The warnings to print, in order of first appearance, each distinct one once with
/// " (N times)" appended when it repeats; the minor ones only when `with_minor`.
std::vector<std::string> condense_warnings(const std::vector<std::string>& warnings,
                                           bool with_minor);

}  // namespace grasp
