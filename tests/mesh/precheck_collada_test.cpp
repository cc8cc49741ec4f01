// The COLLADA pre-check (src/mesh/precheck_collada.cpp, pugixml): the text
// assimp reads from each index list is whole numbers and white space only, and
// the <unit> assimp applies is read.

#include <string>

#include <gtest/gtest.h>

#include "grasp/mesh/mesh.hpp"
#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_collada;
using mesh_detail::ColladaUnit;
using mesh_detail::read_collada_unit;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::read_file;
using testing::Refuses;
using testing::ScratchDir;

/// A COLLADA document around `body`, with `asset` as its <asset>.
std::string collada(const std::string& body, const std::string& asset = "") {
  return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
         "xmlns:c=\"urn:c\" version=\"1.4.1\">\n<asset>" +
         asset + "</asset>\n" + body + "\n</COLLADA>\n";
}

TEST(PrecheckCollada, AcceptsWellFormedFilesAndReadsTheirUnit) {
  const ColladaUnit m = check_collada(mesh_file("box.dae"));
  EXPECT_EQ(m.metres, 1.0);
  EXPECT_EQ(m.name, "meter");
  const ColladaUnit mm = check_collada(mesh_fixture("box_matrix_mm.dae"));
  EXPECT_EQ(mm.metres, 0.001);
  EXPECT_EQ(mm.name, "millimeter");
  EXPECT_EQ(read_collada_unit(mesh_fixture("box_matrix_mm.dae")).metres, 0.001);
}

TEST(PrecheckCollada, RefusesAnIndexListWithAStrayCharacter) {
  const std::string f = mesh_fixture("bad_index_list.dae");
  EXPECT_TRUE(Refuses([&] { check_collada(f); }, f,
                      "malformed COLLADA: the <p> index list on line 29 holds '{', not only whole "
                      "numbers; re-export or re-download the file"));
  struct Case {
    std::string body, piece;
  };
  const Case cases[] = {
      {"<p>0 1 -2</p>", "the <p> index list on line 4 holds '-'"},
      {"<vcount>3 3\n3 a</vcount>", "the <vcount> index list on line 5 holds 'a'"},
      {"<x><v>1</v><h>\n\n1 2.5</h></x>", "the <h> index list on line 6 holds '.'"},
      {"<c:p>1 x</c:p>", "the <c:p> index list on line 4 holds 'x'"},
      {"<p>1 \x01</p>", "holds 'byte 1'"},
      {"<p><![CDATA[1 z]]></p>", "holds 'z'"},
      {"<p><!-- a comment -->1 q</p>", "holds 'q'"},  // assimp reads the text after it
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string file = dir.write("m.dae", collada(c.body));
    EXPECT_TRUE(Refuses([&] { check_collada(file); }, file, c.piece)) << c.body;
  }
}

TEST(PrecheckCollada, ReadsOnlyWhatAssimpReads) {
  ScratchDir dir;
  // Markup inside a comment is not an index list (the hand-written scanner this
  // replaces refused a valid file for the comment below).
  std::string box = read_file(mesh_file("box.dae"));
  box.insert(box.find("<COLLADA"), "<!-- the <p> list holds the triangles -->\n");
  const std::string commented = dir.write("commented.dae", box);
  EXPECT_NO_THROW(check_collada(commented));
  EXPECT_EQ(load_mesh(commented).triangles.size(), 12u);
  // Character references are decoded before assimp reads the list.
  EXPECT_NO_THROW(check_collada(dir.write("ref.dae", collada("<p>0 &#49; 2</p>"))));
  // Other elements may hold anything; empty lists are fine.
  EXPECT_NO_THROW(check_collada(dir.write("o.dae", collada("<px>a</px><p/><p></p><pv>x</pv>"))));
}

TEST(PrecheckCollada, LeavesXmlThatIsNotWellFormedToAssimp) {
  ScratchDir dir;
  const std::string broken = dir.write("broken.dae", collada("<p>1 x</q>"));
  EXPECT_NO_THROW(check_collada(broken));
  EXPECT_TRUE(Refuses([&] { load_mesh(broken); }, broken, "malformed XML"));
}

TEST(PrecheckCollada, UnitDefaultsToTheMetre) {
  ScratchDir dir;
  struct Case {
    std::string asset;
    double metres;
    std::string name;
  };
  const Case cases[] = {
      {"", 1.0, "meter"},
      {"<unit meter=\"0.0254\" name=\"inch\"/>", 0.0254, "inch"},
      {"<unit name=\"furlong\"/>", 1.0, "furlong"},
      {"<unit meter=\"abc\" name=\"x\"/>", 1.0, "x"},
      {"<unit meter=\"-2\"/>", 1.0, "meter"},
  };
  for (const Case& c : cases) {
    const ColladaUnit u = check_collada(dir.write("u.dae", collada("", c.asset)));
    EXPECT_EQ(u.metres, c.metres) << c.asset;
    EXPECT_EQ(u.name, c.name) << c.asset;
  }
  // assimp reads <COLLADA><asset><unit> only, not an <asset> deeper down.
  const std::string deep = collada(
      "<library_geometries><asset><unit meter=\"0.01\"/></asset>"
      "</library_geometries>");
  EXPECT_EQ(check_collada(dir.write("d.dae", deep)).metres, 1.0);
}

}  // namespace
}  // namespace grasp
