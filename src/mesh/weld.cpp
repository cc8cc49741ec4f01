// Welding a triangle soup by exact position: see weld.hpp.

#include "mesh/weld.hpp"

namespace grasp::mesh_detail {

TriangleMesh weld_corners(const std::vector<Eigen::Vector3d>& p_OC) {
  // A closed mesh of n triangles has about n / 2 vertices: p_OC.size() / 6.
  ExactIndex<double> index(p_OC.size() / 6 + 1);
  TriangleMesh out;
  out.triangles.resize(p_OC.size() / 3);
  for (std::size_t i = 0; i < out.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = p_OC[3 * i + static_cast<std::size_t>(k)];
      out.triangles[i][static_cast<std::size_t>(k)] = index.insert({p.x(), p.y(), p.z()});
    }
  out.vertices.reserve(index.keys().size());
  for (const auto& key : index.keys()) out.vertices.emplace_back(key[0], key[1], key[2]);
  return out;
}

}  // namespace grasp::mesh_detail
