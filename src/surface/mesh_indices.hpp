#pragma once
// Index checks shared by the surface stage's files (surface.cpp, hole_filling.cpp).
#include <array>

#include "grasp/mesh/mesh.hpp"

namespace grasp::detail {

/// Throws std::invalid_argument ("WHERE: triangle T has vertex index I outside
/// [0, N)") unless every index of every triangle names a vertex.
void validate_indices(const TriangleMesh& mesh, const char* where);

/// Whether a triangle repeats a vertex index (degenerate by topology).
inline bool repeats_index(const std::array<int, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

}  // namespace grasp::detail
