// The PLY pre-check (src/mesh/precheck_ply.cpp): the header is parsed, the body
// walked as the header declares it, in ASCII and both binary byte orders.

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_ply;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::Refuses;
using testing::ScratchDir;

const std::string kTriangleAscii =
    "ply\nformat ascii 1.0\ncomment a triangle\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

/// A binary triangle: float vertices, a face list counted by `count_type`.
std::string binary_triangle(bool big, const std::string& count_type, std::int64_t count) {
  std::string s = std::string("ply\nformat ") +
                  (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list " +
                  count_type + " int vertex_indices\nend_header\n";
  s += std::string(3 * 12, '\0');  // the vertices (zeros)
  const int size = count_type == "uchar" || count_type == "char" ? 1
                   : count_type == "short"                       ? 2
                                                                 : 4;
  for (int k = 0; k < size; ++k) {
    const int shift = 8 * (big ? size - 1 - k : k);
    s += static_cast<char>((static_cast<std::uint64_t>(count) >> shift) & 0xFF);
  }
  for (int i = 0; i < 3; ++i) s += std::string(4, '\0');  // indices 0, 0, 0
  return s;
}

TEST(PrecheckPly, AcceptsWellFormedFiles) {
  EXPECT_NO_THROW(check_ply(mesh_file("box.ply")));
  ScratchDir dir;
  EXPECT_NO_THROW(check_ply(dir.write("a.ply", kTriangleAscii)));
  for (const bool big : {false, true})
    for (const char* count : {"uchar", "short", "int"})
      EXPECT_NO_THROW(check_ply(dir.write("b.ply", binary_triangle(big, count, 3))))
          << (big ? "big " : "little ") << count;
}

TEST(PrecheckPly, LeavesAFileWithoutTheMagicToAssimp) {
  ScratchDir dir;
  EXPECT_NO_THROW(check_ply(dir.write("x.ply", "not a ply file at all\n")));
}

TEST(PrecheckPly, RefusesTruncatedData) {
  const std::string ascii = mesh_fixture("truncated.ply");
  EXPECT_TRUE(Refuses([&] { check_ply(ascii); }, ascii,
                      "the header declares 12 'face' elements, the data ends in number 5"));
  const std::string binary = mesh_fixture("truncated_binary.ply");
  EXPECT_TRUE(Refuses([&] { check_ply(binary); }, binary,
                      "the header declares 12 'face' elements, the data ends in number 10"));
  ScratchDir dir;
  const std::string cut = dir.write("cut.ply", binary_triangle(true, "int", 3).substr(0, 200));
  EXPECT_TRUE(Refuses([&] { check_ply(cut); }, cut, "truncated or malformed PLY"));
  // A list longer than the data, in either byte order.
  for (const bool big : {false, true}) {
    const std::string f = dir.write("long.ply", binary_triangle(big, "short", 300));
    EXPECT_TRUE(Refuses([&] { check_ply(f); }, f, "'face' elements, the data ends in number 1"));
  }
}

TEST(PrecheckPly, RefusesNegativeListLengths) {
  ScratchDir dir;
  const std::string f = dir.write("neg.ply", binary_triangle(false, "char", -3));
  EXPECT_TRUE(Refuses([&] { check_ply(f); }, f, "a negative list length in 'face' number 1"));
}

TEST(PrecheckPly, RefusesMalformedHeaders) {
  const std::string no_end = mesh_fixture("truncated_header.ply");
  EXPECT_TRUE(Refuses([&] { check_ply(no_end); }, no_end, "no end_header line"));
  struct Case {
    std::string text, piece;
  };
  const std::string head = "ply\nformat ascii 1.0\n";
  const Case cases[] = {
      {head + "element vertex 1\nproperty float x\nend_header", "ends after its header"},
      {head + "element vertex 1\nproperty float x\nend_header x\n0\n", "not alone on its line"},
      {head + "property float x\nend_header\n", "a property before any element"},
      {head + "element vertex many\nend_header\n", "has no count"},
      {head + "element vertex 1\nproperty quad x\nend_header\n0\n", "has an unknown type"},
      {head + "element face 1\nproperty list float int i\nend_header\n0\n", "the list property"},
      {head + "element vertex 1\nbogus line\nend_header\n0\n", "the line 'bogus line'"},
      {"ply\nformat binary_middle_endian 1.0\nend_header\n0\n",
       "the format 'binary_middle_endian'"},
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string f = dir.write("h.ply", c.text);
    EXPECT_TRUE(Refuses([&] { check_ply(f); }, f, c.piece)) << c.text;
  }
}

TEST(PrecheckPly, RefusesAsciiThatIsNotNumbers) {
  ScratchDir dir;
  std::string text = kTriangleAscii;
  text.replace(text.find("1 0 0"), 1, "one");
  const std::string word = dir.write("w.ply", text);
  EXPECT_TRUE(
      Refuses([&] { check_ply(word); }, word, "'one' in 'vertex' number 2 is not a number"));
  text = kTriangleAscii;
  text.replace(text.find("3 0 1 2"), 1, "x");
  const std::string count = dir.write("c.ply", text);
  EXPECT_TRUE(Refuses([&] { check_ply(count); }, count, "a list length in 'face' number 1 is 'x'"));
}

}  // namespace
}  // namespace grasp
