#include "support/test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include <Eigen/Geometry>

#include "grasp/common/math.hpp"

namespace grasp::testing {

TriangleMesh make_prism(int k, double r, double h, double phase) {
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

TriangleMesh uv_sphere(double radius, int slices, int stacks, const Eigen::Vector3d& centre) {
  TriangleMesh m;
  m.vertices.push_back(centre + Eigen::Vector3d(0, 0, radius));  // north pole: 0
  for (int i = 1; i < stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      m.vertices.push_back(centre + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                             std::sin(theta) * std::sin(phi),
                                                             std::cos(theta)));
    }
  }
  const int south = static_cast<int>(m.vertices.size());
  m.vertices.push_back(centre + Eigen::Vector3d(0, 0, -radius));
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < slices; ++j)
    m.triangles.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
  return m;
}

TriangleMesh make_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  // Each face as a quad a, b, c, d counter-clockwise from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh centered_box(const Eigen::Vector3d& size) { return make_box(-0.5 * size, 0.5 * size); }

TriangleMesh boxes_sharing_a_corner(const Eigen::Vector3d& lo, const Eigen::Vector3d& corner,
                                    const Eigen::Vector3d& hi) {
  TriangleMesh m = make_box(lo, corner);
  const TriangleMesh b = make_box(corner, hi);
  for (std::size_t i = 1; i < b.vertices.size(); ++i) m.vertices.push_back(b.vertices[i]);
  for (auto t : b.triangles) {
    for (int& i : t) i = i == 0 ? 7 : i + 7;  // b's vertex 0 is m's vertex 7
    m.triangles.push_back(t);
  }
  return m;
}

TriangleMesh without_triangles(TriangleMesh mesh, std::vector<int> removed) {
  std::sort(removed.begin(), removed.end(), std::greater<>());
  for (const int t : removed) mesh.triangles.erase(mesh.triangles.begin() + t);
  return mesh;
}

void flip_triangles(TriangleMesh* mesh, const std::vector<int>& flipped) {
  for (const int t : flipped) std::swap(mesh->triangles[t][1], mesh->triangles[t][2]);
}

TriangleMesh hex_nut() { return make_prism(6, 0.025 / std::cos(kPi / 6), 0.01); }

double signed_volume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace grasp::testing
