#pragma once
/// @file
/// Welding by exact position (private to src/mesh/): an open-addressing hash of
/// coordinate triples, numbering the distinct ones in order of first occurrence.
/// One pass, no sort: it gives what CGAL's merge_duplicate_points_in_polygon_soup
/// gives (a std::map by exact coordinates), in linear time.

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include <Eigen/Core>

#include "grasp/mesh/mesh.hpp"

namespace grasp::mesh_detail {

/// Numbers distinct triples of T (float or double) by their exact bits, in order
/// of first insertion. Callers make equal values bit-equal (no -0.0, no NaN).
template <class T>
class ExactIndex {
 public:
  /// Room for `expected` distinct triples without growing.
  explicit ExactIndex(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected) cap <<= 1;
    slots_.assign(cap, -1);
    keys_.reserve(expected);
  }
  /// The number of `key`, and whether it is new.
  int insert(const std::array<T, 3>& key, bool* added = nullptr) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    std::size_t h = hash(key) & (slots_.size() - 1);
    while (slots_[h] >= 0) {
      if (std::memcmp(keys_[static_cast<std::size_t>(slots_[h])].data(), key.data(), sizeof key) ==
          0) {
        if (added != nullptr) *added = false;
        return slots_[h];
      }
      h = (h + 1) & (slots_.size() - 1);
    }
    slots_[h] = static_cast<int>(keys_.size());
    keys_.push_back(key);
    if (added != nullptr) *added = true;
    return slots_[h];
  }
  const std::vector<std::array<T, 3>>& keys() const { return keys_; }

 private:
  static std::uint64_t hash(const std::array<T, 3>& key) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const T& v : key) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof v);
      h = (h ^ bits) * 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    return h;
  }
  void grow() {
    std::vector<int> slots(2 * slots_.size(), -1);
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      std::size_t h = hash(keys_[k]) & (slots.size() - 1);
      while (slots[h] >= 0) h = (h + 1) & (slots.size() - 1);
      slots[h] = static_cast<int>(k);
    }
    slots_ = std::move(slots);
  }
  std::vector<int> slots_;
  std::vector<std::array<T, 3>> keys_;
};

/// Merges the corners at exactly the same position into one vertex, in order of
/// first occurrence.
/// @param p_OC  the corners of n triangles, three per triangle in order [m];
///   none NaN, and no -0.0 (it would be kept apart from +0.0).
/// @return vertices: the distinct positions in order of first occurrence;
///   triangles: n, triangle i the vertices of corners 3i, 3i+1, 3i+2.
TriangleMesh weld_corners(const std::vector<Eigen::Vector3d>& p_OC);

}  // namespace grasp::mesh_detail
