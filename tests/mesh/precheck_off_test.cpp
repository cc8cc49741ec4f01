// The OFF pre-check (src/mesh/precheck_off.cpp): the counts match the lines, and
// each face has 1 to 9 vertex indices in range.

#include <string>

#include <gtest/gtest.h>

#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_off;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::Refuses;
using testing::ScratchDir;

const std::string kTriangle = "OFF\n# a triangle\n3 1 0\n0 0 0\n1 0 0\n\n0 1 0\n3 0 1 2\n";

TEST(PrecheckOff, AcceptsWellFormedFiles) {
  EXPECT_NO_THROW(check_off(mesh_file("box.off")));
  ScratchDir dir;
  EXPECT_NO_THROW(check_off(dir.write("t.off", kTriangle)));
  // The OFF keyword is optional, and comments may come before the counts.
  EXPECT_NO_THROW(check_off(dir.write("n.off", "# c\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")));
}

TEST(PrecheckOff, LeavesEmptyAndNOffToAssimp) {
  ScratchDir dir;
  EXPECT_NO_THROW(check_off(dir.write("c.off", "# only a comment\n")));
  EXPECT_NO_THROW(check_off(dir.write("d.off", "nOFF\n4\n1 1 0\n")));
}

TEST(PrecheckOff, RefusesTruncatedFiles) {
  const std::string fixture = mesh_fixture("truncated.off");
  EXPECT_TRUE(Refuses([&] { check_off(fixture); }, fixture,
                      "truncated OFF: face 9 lists fewer than its 3 vertices"));
  struct Case {
    std::string text, piece;
  };
  const Case cases[] = {
      {"OFF\n", "no vertex and face counts after 'OFF'"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n", "declares 3 vertices, the file has 2 vertex lines"},
      {"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "declares 2 faces, the file has 1"},
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string f = dir.write("t.off", c.text);
    EXPECT_TRUE(Refuses([&] { check_off(f); }, f, c.piece)) << c.text;
  }
}

TEST(PrecheckOff, RefusesMalformedFiles) {
  struct Case {
    std::string text, piece;
  };
  const Case cases[] = {
      {"OFF\nthree 1 0\n", "it does not start with 'OFF' and the counts"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nx 0 1 2\n", "face 1 starts with 'x'"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "vertex index '3', not one of 0..2"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0\n", "face 1 has 0 vertices"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n10 0 1 2 0 1 2 0 1 2 0\n",
       "assimp's OFF reader takes 1 to 9"},
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string f = dir.write("m.off", c.text);
    EXPECT_TRUE(Refuses([&] { check_off(f); }, f, c.piece)) << c.text;
  }
}

}  // namespace
}  // namespace grasp
