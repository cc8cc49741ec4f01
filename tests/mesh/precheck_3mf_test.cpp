// The 3MF pre-check (src/mesh/precheck_3mf.cpp, minizip and pugixml): every
// entry reads back whole with its CRC, the model part _rels/.rels names (as
// assimp 5.2 finds it) is there, and its unit attribute is read. The packages
// are written here with minizip's zip.h.

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <minizip/zip.h>

#include "grasp/mesh/mesh.hpp"
#include "mesh/prechecks.hpp"
#include "precheck_util.hpp"

namespace grasp {
namespace {

using mesh_detail::check_3mf;
using testing::mesh_file;
using testing::mesh_fixture;
using testing::read_file;
using testing::Refuses;
using testing::ScratchDir;

struct Entry {
  std::string name, data;
  int method{Z_DEFLATED};  // or 0: stored
};

/// Writes a zip archive of the entries; returns its path.
std::string write_zip(const ScratchDir& dir, const std::string& file,
                      const std::vector<Entry>& entries) {
  const std::string path = dir.path(file);
  zipFile z = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
  EXPECT_NE(z, nullptr);
  for (const Entry& e : entries) {
    zip_fileinfo info{};
    EXPECT_EQ(zipOpenNewFileInZip(z, e.name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr,
                                  e.method, Z_DEFAULT_COMPRESSION),
              ZIP_OK);
    zipWriteInFileInZip(z, e.data.data(), static_cast<unsigned>(e.data.size()));
    zipCloseFileInZip(z);
  }
  zipClose(z, nullptr);
  return path;
}

std::string rels(const std::string& relationships) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Relationships "
         "xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">" +
         relationships + "</Relationships>\n";
}

std::string model_rel(const std::string& target, const std::string& id = "rel0") {
  return "<Relationship Target=\"" + target + "\" Id=\"" + id +
         "\" Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>";
}

/// A tetrahedron (1 file unit on a side), with the model's unit attribute.
std::string tetrahedron(const std::string& unit_attribute) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model " + unit_attribute +
         " xml:lang=\"en-US\" xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">"
         "<metadata name=\"Title\">crc-marker</metadata><resources><object id=\"1\" "
         "type=\"model\"><mesh><vertices><vertex x=\"0\" y=\"0\" z=\"0\"/><vertex x=\"1\" y=\"0\" "
         "z=\"0\"/><vertex x=\"0\" y=\"1\" z=\"0\"/><vertex x=\"0\" y=\"0\" z=\"1\"/></vertices>"
         "<triangles><triangle v1=\"0\" v2=\"2\" v3=\"1\"/><triangle v1=\"0\" v2=\"1\" v3=\"3\"/>"
         "<triangle v1=\"0\" v2=\"3\" v3=\"2\"/><triangle v1=\"1\" v2=\"2\" v3=\"3\"/></triangles>"
         "</mesh></object></resources><build><item objectid=\"1\"/></build></model>\n";
}

/// A package of the tetrahedron with the given rels and model entries.
std::vector<Entry> package(const std::string& rels_text, const std::string& model,
                           int method = Z_DEFLATED) {
  return {{"_rels/.rels", rels_text, method}, {"3D/3dmodel.model", model, method}};
}

TEST(Precheck3mf, ReadsTheUnitOfTheFixtures) {
  EXPECT_EQ(check_3mf(mesh_file("box.3mf")), "meter");
  EXPECT_EQ(check_3mf(mesh_fixture("box_mm.3mf")), "millimeter");
}

TEST(Precheck3mf, ReadsTheUnitAttribute) {
  ScratchDir dir;
  const std::string r = rels(model_rel("/3D/3dmodel.model"));
  EXPECT_EQ(check_3mf(write_zip(dir, "a.3mf", package(r, tetrahedron("unit=\"inch\"")))), "inch");
  EXPECT_EQ(check_3mf(write_zip(dir, "b.3mf", package(r, tetrahedron("")))), "millimeter");
  EXPECT_EQ(check_3mf(write_zip(dir, "c.3mf", package(r, tetrahedron("unit=\"Micron\"")))),
            "micron");
  // Stored rather than deflated.
  EXPECT_EQ(check_3mf(write_zip(dir, "d.3mf", package(r, tetrahedron(""), 0))), "millimeter");
  // assimp takes off up to two leading slashes.
  const std::string two_slashes = rels(model_rel("//3D/3dmodel.model"));
  EXPECT_EQ(check_3mf(write_zip(dir, "e.3mf", package(two_slashes, tetrahedron("")))),
            "millimeter");
}

TEST(Precheck3mf, TheLoaderWarnsAboutTheUnit) {
  ScratchDir dir;
  const std::string f = write_zip(
      dir, "inch.3mf", package(rels(model_rel("/3D/3dmodel.model")), tetrahedron("unit=\"inch\"")));
  LoadReport report;
  EXPECT_EQ(load_mesh(f, {}, &report).triangles.size(), 4u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("pass --units in (--scale 0.0254)"), std::string::npos)
      << report.warnings[0];
}

TEST(Precheck3mf, RefusesDamagedZipArchives) {
  for (const char* name : {"random.3mf", "truncated.3mf"}) {
    const std::string f = mesh_fixture(name);
    EXPECT_TRUE(Refuses([&] { check_3mf(f); }, f,
                        "corrupt 3MF package: no zip directory at its end (truncated, or not a "
                        "zip file); re-export or re-download the file"));
  }
  const std::string corrupt = mesh_fixture("corrupt.3mf");
  EXPECT_TRUE(Refuses([&] { check_3mf(corrupt); }, corrupt,
                      "the zip entry '3D/3dmodel.model' does not inflate (corrupt data)"));
  ScratchDir dir;
  const std::string r = rels(model_rel("/3D/3dmodel.model"));
  // A changed byte in a stored entry: it reads, but its CRC fails.
  std::string bytes = read_file(write_zip(dir, "s.3mf", package(r, tetrahedron(""), 0)));
  bytes[bytes.find("crc-marker")] = 'C';
  const std::string crc = dir.write("crc.3mf", bytes);
  EXPECT_TRUE(Refuses([&] { check_3mf(crc); }, crc,
                      "the zip entry '3D/3dmodel.model' fails its CRC check (corrupt data)"));
  const std::string cut = dir.write("cut.3mf", bytes.substr(0, bytes.size() - 30));
  EXPECT_TRUE(Refuses([&] { check_3mf(cut); }, cut, "no zip directory at its end"));
  const std::string cut_end = dir.write("cut_end.3mf", bytes.substr(0, bytes.size() - 10));
  EXPECT_TRUE(Refuses([&] { check_3mf(cut_end); }, cut_end, "its zip directory is damaged"));
  // The first entry labelled bzip2 (12) in its local header (at 0) and in the
  // directory (minizip writes only stored and deflated entries).
  bytes = read_file(write_zip(dir, "s.3mf", package(r, tetrahedron(""), 0)));
  bytes[8] = 12;
  bytes[bytes.find("PK\x01\x02") + 10] = 12;
  const std::string bzip2 = dir.write("m.3mf", bytes);
  EXPECT_TRUE(Refuses([&] { check_3mf(bzip2); }, bzip2,
                      "the zip entry '_rels/.rels' uses compression method 12; re-save the "
                      "package with deflate"));
}

TEST(Precheck3mf, RefusesAPackageWithoutItsModel) {
  struct Case {
    std::vector<Entry> entries;
    std::string piece;
  };
  const std::string ok_rels = rels(model_rel("/3D/3dmodel.model"));
  const Case cases[] = {
      {{{"3D/3dmodel.model", tetrahedron("")}}, "it has no _rels/.rels naming its 3D model"},
      {package("<Relationships><Relationship", tetrahedron("")),
       "its _rels/.rels is not well-formed XML"},
      {package("", tetrahedron("")), "its _rels/.rels is not well-formed XML"},
      {package(rels(""), tetrahedron("")), "its _rels/.rels names no 3D model"},
      {package(rels(model_rel("/3D/3dmodel.model", "")), tetrahedron("")),
       "its _rels/.rels names no 3D model"},  // assimp skips a relationship without an Id
      {package(rels("<x>" + model_rel("/3D/3dmodel.model") + "</x>"), tetrahedron("")),
       "its _rels/.rels names no 3D model"},  // nor one deeper down
      {package(rels(model_rel("/3D/other.model")), tetrahedron("")),
       "its 3D model part '/3D/other.model' is missing"},
      {package(ok_rels, ""), "its 3D model part '/3D/3dmodel.model' is missing"},  // empty
      {package(ok_rels, "<?xml version=\"1.0\"?><mesh/>"), "the model part has no <model> element"},
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string f = write_zip(dir, "p.3mf", c.entries);
    EXPECT_TRUE(Refuses([&] { check_3mf(f); }, f, c.piece)) << c.piece;
  }
}

}  // namespace
}  // namespace grasp
