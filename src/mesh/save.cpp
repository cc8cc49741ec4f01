// save_mesh: a TriangleMesh as ASCII OBJ or binary STL.

#include <charconv>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "grasp/io/atomic_file.hpp"
#include "grasp/mesh/mesh.hpp"
#include "mesh/common.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

/// The mesh as ASCII OBJ: coordinates at full double precision (-0 as 0).
std::string obj_text(const TriangleMesh& mesh) {
  std::string s;
  s.reserve(40 * mesh.vertices.size() + 24 * mesh.triangles.size() + 64);
  s += "# grasp mesh, units: metres\n";
  char buf[32];
  for (const Vector3d& p : mesh.vertices) {
    s += 'v';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      const double x = p[k] == 0.0 ? 0.0 : p[k];
      s.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
    }
    s += '\n';
  }
  for (const auto& t : mesh.triangles)
    s += "f " + std::to_string(t[0] + 1) + ' ' + std::to_string(t[1] + 1) + ' ' +
         std::to_string(t[2] + 1) + '\n';
  return s;
}

/// The mesh as binary STL: float coordinates, each facet's unit normal.
std::string stl_bytes(const TriangleMesh& mesh, const std::string& path) {
  if (mesh.triangles.size() > 0xFFFFFFFFull)
    throw std::invalid_argument(path + ": too many triangles for binary STL");
  std::string s(80, ' ');
  const char title[] = "grasp mesh, binary STL, units: metres";
  std::memcpy(&s[0], title, sizeof title - 1);
  auto put32 = [&s](std::uint32_t u) {
    for (int k = 0; k < 4; ++k) s += static_cast<char>((u >> (8 * k)) & 0xFF);
  };
  auto putf = [&](double d) {
    const float f = static_cast<float>(d);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put32(u);
  };
  put32(static_cast<std::uint32_t>(mesh.triangles.size()));
  s.reserve(84 + 50 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::Zero();
    const Vector3d* const pts[] = {&n, &a, &b, &c};
    for (const Vector3d* p : pts)
      for (int k = 0; k < 3; ++k) putf((*p)[k]);
    s += '\0';
    s += '\0';
  }
  return s;
}

}  // namespace

void save_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = mesh_detail::extension_of(path);
  const std::size_t nv = mesh.vertices.size();
  for (const auto& t : mesh.triangles)
    for (int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= nv)
        throw std::invalid_argument(path + ": cannot save the mesh: a triangle uses vertex " +
                                    std::to_string(v) + " of " + std::to_string(nv));
  if (ext == "obj") {
    write_file_atomically(path, obj_text(mesh));
  } else if (ext == "stl") {
    write_file_atomically(path, stl_bytes(mesh, path));
  } else {
    throw std::invalid_argument(path + ": cannot save a mesh as '" + ext +
                                "'; use a .obj or .stl path");
  }
}

}  // namespace grasp
