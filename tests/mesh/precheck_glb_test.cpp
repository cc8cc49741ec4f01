// The GLB pre-check (src/mesh/precheck_glb.cpp): the header's lengths fit the file.

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_glb;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::read_file;
using testing::Refuses;
using testing::ScratchDir;

std::string u32(std::uint32_t v) {
  std::string s;
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
  return s;
}

/// A GLB header (version, total length) and the first chunk header (JSON length).
std::string glb(std::uint32_t version, std::uint32_t length, std::uint32_t json, std::size_t pad) {
  return "glTF" + u32(version) + u32(length) + u32(json) + "JSON" + std::string(pad, ' ');
}

void check(const std::string& path) { check_glb(path, read_file(path).size()); }

TEST(PrecheckGlb, AcceptsWellFormedFiles) {
  EXPECT_NO_THROW(check(mesh_file("box.glb")));
  ScratchDir dir;
  EXPECT_NO_THROW(check(dir.write("ok.glb", glb(2, 28, 8, 8))));
}

TEST(PrecheckGlb, LeavesOtherFilesToAssimp) {
  ScratchDir dir;
  EXPECT_NO_THROW(check(mesh_fixture("random.glb")));
  EXPECT_NO_THROW(check(dir.write("v1.glb", glb(1, 99999, 99999, 0))));  // glTF 1 binary
  EXPECT_NO_THROW(check(dir.write("short.glb", "glTF")));
}

TEST(PrecheckGlb, RefusesLengthsPastTheFile) {
  const std::string cut = mesh_fixture("truncated.glb");
  EXPECT_TRUE(Refuses([&] { check(cut); }, cut,
                      "truncated GLB: its header says 876 bytes, the file has 836"));
  ScratchDir dir;
  const std::string header = dir.write("h.glb", "glTF" + u32(2) + u32(12));
  EXPECT_TRUE(Refuses([&] { check(header); }, header, "no JSON chunk after the header"));
  const std::string json = dir.write("j.glb", glb(2, 28, 4000000000u, 8));
  EXPECT_TRUE(Refuses([&] { check(json); }, json,
                      "its JSON chunk (4,000,000,000 bytes) runs past the file's length"));
}

}  // namespace
}  // namespace grasp
