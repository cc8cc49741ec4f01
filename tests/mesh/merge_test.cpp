// The merge in load_mesh (src/mesh/load.cpp): which vertices and triangles come
// out, in which order, and what the report counts, for the cases that fix the
// order the planner samples in.

#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "grasp/mesh/mesh.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;
using testing::ScratchDir;

TEST(MeshMerge, VerticesComeInTheOrderKeptTrianglesFirstUseThem) {
  // The first triangle is collinear: its vertices 1 and 2 come after 3 and 4.
  ScratchDir dir;
  const std::string f = dir.write("order.obj",
                                  "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\n"
                                  "f 1 2 3\nf 3 4 2\n");
  LoadReport report;
  const TriangleMesh m = load_mesh(f, {}, &report);
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[0], Vector3d(2, 0, 0));
  EXPECT_EQ(m.vertices[1], Vector3d(0, 1, 0));
  EXPECT_EQ(m.vertices[2], Vector3d(1, 0, 0));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(report.input_triangles, 2u);
  EXPECT_EQ(report.degenerate_dropped, 1u);
  EXPECT_EQ(report.unused_vertices_dropped, 1u);  // (0, 0, 0): only the collinear one used it
}

TEST(MeshMerge, CountsWhatItWeldsAndDrops) {
  // Vertex 5 is used by no face; 6 repeats vertex 1; face 3 repeats a vertex.
  ScratchDir dir;
  const std::string f = dir.write("counts.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 9 9 9\nv 0 0 0\n"
                                  "f 1 2 3\nf 6 4 2\nf 1 1 4\nf 1 3 4\n");
  LoadReport report;
  const TriangleMesh m = load_mesh(f, {}, &report);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(report.input_triangles, 4u);
  EXPECT_EQ(report.degenerate_dropped, 1u);
  EXPECT_EQ(report.duplicate_vertices_welded + report.unused_vertices_dropped + m.vertices.size(),
            12u);  // assimp's OBJ reader makes one vertex per face corner
}

TEST(MeshMerge, MinusZeroWeldsWithZero) {
  ScratchDir dir;
  const std::string f = dir.write("zero.obj",
                                  "v -0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 0 0 1\n"
                                  "f 1 2 3\nf 4 3 5\n");
  const TriangleMesh m = load_mesh(f);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_FALSE(std::signbit(m.vertices[0].x()));
  EXPECT_EQ(m.triangles[1][0], 0);
}

}  // namespace
}  // namespace grasp
