// The STL pre-check (src/mesh/precheck_stl.cpp): a binary file's facet count
// against --max-triangles, an ASCII file's grammar.

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_stl;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::read_file;
using testing::Refuses;
using testing::ScratchDir;

const std::string kFacet =
    "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\n"
    "endfacet\n";

std::string check(const std::string& path, std::size_t max_triangles = 1000) {
  return check_stl(path, read_file(path).size(), max_triangles);
}

TEST(PrecheckStl, AcceptsWellFormedFiles) {
  EXPECT_EQ(check(mesh_file("box.stl")), "");
  EXPECT_EQ(check(mesh_file("box_ascii.stl")), "");
  ScratchDir dir;
  // Two solids, upper-case keywords, numbers like "+1" and "1e0".
  std::string odd = kFacet;
  odd.replace(odd.find("vertex 1 0 0"), 12, "VERTEX +1 0 1e0");
  const std::string two = "SOLID a\n" + kFacet + "ENDSOLID a\nsolid b\n" + odd + "endsolid\n";
  EXPECT_EQ(check(dir.write("two.stl", two)), "");
}

TEST(PrecheckStl, RefusesABinaryFileOverMaxTriangles) {
  const std::string box = mesh_file("box.stl");
  EXPECT_TRUE(
      Refuses([&] { check(box, 11); }, box, "has 12 triangles, more than --max-triangles 11"));
  EXPECT_EQ(check(box, 12), "");
}

TEST(PrecheckStl, WarnsAboutAMissingEndsolid) {
  ScratchDir dir;
  const std::string w = check(dir.write("w.stl", "solid a\n" + kFacet));
  EXPECT_NE(w.find("no 'endsolid' at its end; it may be truncated after facet 1"),
            std::string::npos)
      << w;
}

TEST(PrecheckStl, LeavesNeitherBinaryNorAsciiToAssimp) {
  const std::string random = mesh_fixture("random.stl");
  EXPECT_EQ(check(random), "");
}

TEST(PrecheckStl, RefusesMalformedAscii) {
  const std::string garbage = mesh_fixture("garbage_ascii.stl");
  EXPECT_TRUE(Refuses([&] { check(garbage); }, garbage,
                      "malformed ASCII STL: 'one' in a vertex is not a number (after 0 complete "
                      "facets)"));
  const std::string cut = mesh_fixture("truncated_ascii.stl");
  EXPECT_TRUE(Refuses([&] { check(cut); }, cut, "it ends inside a facet (truncated?) (after 4"));
  struct Case {
    std::string text, piece;
  };
  std::string four = kFacet;
  four.insert(four.find("  vertex 1"), "  vertex 5 5 5\n");
  const Case cases[] = {
      {"solid a\n" + four + "endsolid a\n", "a facet with 4 vertices, not 3"},
      {"solid a\nfacet normal 0 0\n outer loop\n", "'outer' in a facet normal is not a number"},
      {"solid a\nfacet normal 0 0 1 inner loop\n", "'inner' where 'outer' should be"},
      {"solid a\nface\n", "'face' where 'facet' or 'endsolid' should be"},
      {"solid a\n" + kFacet + "endsolid a\ngarbage\n", "'garbage' where 'solid' should be"},
      {"solid a\nfacet normal 0 0 1\n outer loop\n  vertex 0 0\n", "ends inside a vertex"},
      {"solid a\nfacet normal 0 0 1\n outer loop\n  vertx\n", "'vertx' where 'vertex' or"},
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string f = dir.write("m.stl", c.text);
    EXPECT_TRUE(Refuses([&] { check(f); }, f, c.piece)) << c.text;
  }
}

}  // namespace
}  // namespace grasp
