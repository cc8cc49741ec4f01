#include "grasp/batch/inputs.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "batch/batch_test_util.hpp"

namespace grasp {
namespace {

using testing::ScratchDir;

TEST(CollectMeshes, FindsMeshFilesInFoldersSortedAndOnce) {
  ScratchDir dir;
  const std::string box = dir.write("data/a/box.obj", "");
  const std::string upper = dir.write("data/a/UPPER.STL", "");
  const std::string deep = dir.write("data/b/c/deep.ply", "");
  dir.write("data/a/notes.txt", "");
  dir.write("data/b/box.obj.bak", "");
  const std::vector<std::string> found =
      collect_meshes({dir.path("data"), dir.path("data/a"), dir.path("data/./a/box.obj")});
  EXPECT_EQ(found, (std::vector<std::string>{upper, box, deep}));
}

TEST(CollectMeshes, KeepsAFileGivenByNameWhateverItsExtension) {
  ScratchDir dir;
  const std::string odd = dir.write("mesh.data", "");
  EXPECT_EQ(collect_meshes({odd}), (std::vector<std::string>{odd}));
}

TEST(CollectMeshes, AnEmptyFolderGivesNothing) {
  ScratchDir dir;
  dir.write("empty/readme.md", "");
  EXPECT_TRUE(collect_meshes({dir.path("empty")}).empty());
}

TEST(CollectMeshes, NamesAMissingInput) {
  ScratchDir dir;
  const std::string missing = dir.path("nowhere");
  try {
    collect_meshes({missing});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": no such file or folder");
  }
}

TEST(ReadListFile, SkipsBlankLinesAndCommentsAndCutsSpaceAroundPaths) {
  ScratchDir dir;
  const std::string list = dir.write(
      "list.txt", "a.obj\r\n# a comment\n\n   \nb/c.stl   \n d.ply\n\t e f.obj \t\nlast.off");
  EXPECT_EQ(read_list_file(list),
            (std::vector<std::string>{"a.obj", "b/c.stl", "d.ply", "e f.obj", "last.off"}));
}

TEST(CollectMeshes, KeepsAMissingFileForItsErrorRecord) {
  ScratchDir dir;
  const std::string missing = dir.path("gone.obj");
  EXPECT_EQ(collect_meshes({missing}), (std::vector<std::string>{missing}));
}

TEST(ReadListFile, RefusesAMissingFile) {
  ScratchDir dir;
  EXPECT_THROW(read_list_file(dir.path("missing.txt")), std::invalid_argument);
}

}  // namespace
}  // namespace grasp
