#pragma once
// Small closed, outward-oriented meshes built in the tests themselves.

#include <cmath>

#include "grasp/common/math.hpp"
#include "grasp/mesh/mesh.hpp"

namespace grasp::testing {

/// A closed prism over a regular k-gon of circumradius r, z in [-h/2, h/2].
/// The first vertex sits at angle `phase` [rad].
inline TriangleMesh make_prism(int k, double r, double h, double phase = 0.0) {
  TriangleMesh m;
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < k; ++i) {
      const double t = phase + 2.0 * kPi * i / k;
      m.vertices.emplace_back(r * std::cos(t), r * std::sin(t), s == 0 ? -h / 2 : h / 2);
    }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -h / 2);
  const int top = bottom + 1;
  m.vertices.emplace_back(0, 0, h / 2);
  for (int i = 0; i < k; ++i) {
    const int j = (i + 1) % k;
    m.triangles.push_back({i, j, k + j});  // side, counter-clockwise from outside
    m.triangles.push_back({i, k + j, k + i});
    m.triangles.push_back({bottom, j, i});
    m.triangles.push_back({top, k + i, k + j});
  }
  return m;
}

}  // namespace grasp::testing
