// The file-system pre-check (src/mesh/precheck_file.cpp) and the dispatch to the
// format checks by extension (src/mesh/prechecks.cpp).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_file;
using mesh_detail::run_prechecks;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::Refuses;
using testing::ScratchDir;

TEST(PrecheckFile, ReturnsTheSize) { EXPECT_EQ(check_file(mesh_file("box.stl")), 684u); }

TEST(PrecheckFile, RefusesWhatIsNotAReadableNonBlankFile) {
  const std::string missing = mesh_fixture("no_such_mesh.obj");
  EXPECT_TRUE(Refuses([&] { check_file(missing); }, missing, "no such file; check the path"));
  EXPECT_TRUE(Refuses([] { check_file("relative/none.stl"); }, "relative/none.stl",
                      "(relative to the working directory "));
  const std::string dir_path = std::string(GRASP_SOURCE_DIR) + "/meshes";
  EXPECT_TRUE(Refuses([&] { check_file(dir_path); }, dir_path, "is a directory"));
  EXPECT_TRUE(Refuses([] { check_file("/dev/null"); }, "/dev/null", "is not a regular file"));
  const std::string empty = mesh_fixture("empty.obj");
  EXPECT_TRUE(Refuses([&] { check_file(empty); }, empty, "the file is empty (0 bytes)"));
  const std::string blank = mesh_fixture("whitespace.obj");
  EXPECT_TRUE(Refuses([&] { check_file(blank); }, blank, "holds only white space (6 bytes)"));
}

TEST(PrecheckFile, RefusesAnUnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  ScratchDir dir;
  const std::string f = dir.write("locked.obj", "v 0 0 0\n");
  std::filesystem::permissions(f, std::filesystem::perms::none);
  EXPECT_TRUE(Refuses([&] { check_file(f); }, f, "cannot open the file"));
}

TEST(Prechecks, DispatchByExtension) {
  const mesh_detail::Precheck stl = run_prechecks(mesh_file("box.stl"), 1000);
  EXPECT_EQ(stl.ext, "stl");
  EXPECT_EQ(stl.size, 684u);
  EXPECT_FALSE(stl.collada);
  EXPECT_FALSE(stl.threemf_unit);
  EXPECT_EQ(*run_prechecks(mesh_file("box.3mf"), 1000).threemf_unit, "meter");
  EXPECT_EQ(run_prechecks(mesh_file("box.dae"), 1000).collada->name, "meter");
  EXPECT_FALSE(run_prechecks(mesh_file("box.obj"), 1000).collada);
  // The check of the extension runs: a PLY without end_header, named .ply.
  const std::string ply = mesh_fixture("truncated_header.ply");
  EXPECT_TRUE(Refuses([&] { run_prechecks(ply, 1000); }, ply, "no end_header"));
  // The file check comes first.
  const std::string empty = mesh_fixture("empty.stl");
  EXPECT_TRUE(Refuses([&] { run_prechecks(empty, 1000); }, empty, "the file is empty"));
}

}  // namespace
}  // namespace grasp
