#include "grasp/common/messages.hpp"

#include <gtest/gtest.h>

namespace grasp {
namespace {

TEST(Messages, MaterialAndTextureMessagesOfAssimpAreMinor) {
  EXPECT_TRUE(is_minor_library_message(
      "a.obj: assimp: OBJ: Unable to locate material file textured_simple_reoriented.mtl"));
  EXPECT_TRUE(is_minor_library_message("a.obj: assimp: OBJ: failed to locate material red"));
  EXPECT_TRUE(is_minor_library_message("a.glb: assimp: glTF: Texture file missing"));
  // Geometry matters: these stay.
  EXPECT_FALSE(is_minor_library_message("a.obj: the mesh is not closed; 3 holes filled"));
  EXPECT_FALSE(is_minor_library_message("a.stl: dropped 4 degenerate triangles"));
  EXPECT_FALSE(is_minor_library_message("a.obj: assimp: OBJ: No object detected"));
  // Our own words about a material are not assimp's.
  EXPECT_FALSE(is_minor_library_message("a.obj: --density: the material is steel"));
}

TEST(Messages, CondenseKeepsFirstOrderCountsRepeatsAndDropsMinorUnlessAsked) {
  const std::vector<std::string> in = {"b", "x: assimp: OBJ: failed to locate material m", "a", "b",
                                       "b", "x: assimp: OBJ: failed to locate material m"};
  EXPECT_EQ(condense_warnings(in, false), (std::vector<std::string>{"b (3 times)", "a"}));
  EXPECT_EQ(condense_warnings(in, true),
            (std::vector<std::string>{
                "b (3 times)", "x: assimp: OBJ: failed to locate material m (2 times)", "a"}));
  EXPECT_TRUE(condense_warnings({}, true).empty());
}

}  // namespace
}  // namespace grasp
