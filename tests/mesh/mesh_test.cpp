// Loading meshes with assimp (src/mesh/): every format gives the same box,
// scenes merge with their transforms, units scale, and every broken file is
// refused with a message that names it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <unistd.h>
#include "grasp/common/math.hpp"
#include "support/scratch_dir.hpp"

#include "grasp/mesh/mesh.hpp"

#ifndef GRASP_SOURCE_DIR
#error "GRASP_SOURCE_DIR must name the repository's root (-DGRASP_SOURCE_DIR=\"...\")"
#endif

namespace grasp {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

std::string source(const std::string& rel) { return std::string(GRASP_SOURCE_DIR) + "/" + rel; }
std::string mesh_file(const std::string& name) { return source("meshes/" + name); }
std::string fixture(const std::string& name) { return source("tests/data/mesh/" + name); }
std::string ycb_dir() { return std::string(GRASP_SOURCE_DIR) + "/../shared/datasets/ycb"; }

using testing::ScratchDir;

struct Box {
  Vector3d lo, hi;
};

Box bounds(const TriangleMesh& m) {
  Box b{Vector3d::Constant(INFINITY), Vector3d::Constant(-INFINITY)};
  for (const Vector3d& v : m.vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

/// Every edge is used exactly once in each direction.
::testing::AssertionResult IsClosedAndConsistent(const TriangleMesh& m) {
  std::set<std::pair<int, int>> directed;
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i)
      if (!directed.insert({t[i], t[(i + 1) % 3]}).second)
        return ::testing::AssertionFailure()
               << "edge " << t[i] << "-" << t[(i + 1) % 3] << " used twice in one direction";
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a}))
      return ::testing::AssertionFailure() << "edge " << a << "-" << b << " has no twin (open)";
  return ::testing::AssertionSuccess();
}

// The grasp box: 60 x 40 x 100 mm about the origin.
const Vector3d kHalf(0.03, 0.02, 0.05);

/// The box's triangles as corner labels (0..7 from the signs of x, y, z), each
/// rotated to start at its smallest label (orientation kept), sorted.
std::vector<std::array<int, 3>> corner_triangles(const TriangleMesh& m) {
  std::vector<std::array<int, 3>> out;
  for (const auto& t : m.triangles) {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const Vector3d& p = m.vertices[t[k]];
      c[k] = (p.x() > 0 ? 1 : 0) + (p.y() > 0 ? 2 : 0) + (p.z() > 0 ? 4 : 0);
    }
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_the_box(const TriangleMesh& m, const std::string& what, double tol = 1e-9) {
  SCOPED_TRACE(what);
  ASSERT_EQ(m.triangles.size(), 12u);
  ASSERT_EQ(m.vertices.size(), 8u);
  const Box b = bounds(m);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.lo[k], -kHalf[k], tol) << "axis " << k;
    EXPECT_NEAR(b.hi[k], kHalf[k], tol) << "axis " << k;
  }
  for (const Vector3d& v : m.vertices)
    EXPECT_TRUE((v.cwiseAbs() - kHalf).cwiseAbs().maxCoeff() <= tol) << v.transpose();
  EXPECT_TRUE(IsClosedAndConsistent(m));
  EXPECT_NEAR(signed_volume(m), 0.06 * 0.04 * 0.1, 1e-12);  // outward-facing
}

// ---------------------------------------------------------------------------
// Every format gives the same box.

struct FormatCase {
  const char* file;
  const char* format;
};

void PrintTo(const FormatCase& c, std::ostream* os) { *os << c.file; }

class MeshIoFormats : public ::testing::TestWithParam<FormatCase> {};

TEST_P(MeshIoFormats, LoadsTheSameBox) {
  const FormatCase& c = GetParam();
  LoadReport report;
  const TriangleMesh m = load_mesh(mesh_file(c.file), {}, &report);
  expect_the_box(m, c.file);
  EXPECT_EQ(report.format, c.format);
  EXPECT_EQ(report.input_triangles, 12u);
  EXPECT_EQ(report.degenerate_dropped, 0u);
  EXPECT_EQ(report.mesh_instances, 1u);
  // The same triangles, with the same orientation, as the OBJ.
  const TriangleMesh ref = load_mesh(mesh_file("box.obj"));
  EXPECT_EQ(corner_triangles(m), corner_triangles(ref));
  // A box in metres needs no unit warning in any format.
  for (const std::string& w : report.warnings) ADD_FAILURE() << "warning: " << w;
}

INSTANTIATE_TEST_SUITE_P(
    Box, MeshIoFormats,
    ::testing::Values(FormatCase{"box.obj", "obj"}, FormatCase{"box.stl", "stl"},
                      FormatCase{"box_ascii.stl", "stl"}, FormatCase{"box.ply", "ply"},
                      FormatCase{"box.off", "off"}, FormatCase{"box.gltf", "gltf"},
                      FormatCase{"box.glb", "glb"}, FormatCase{"box.dae", "dae"},
                      FormatCase{"box.3mf", "3mf"}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(MeshIoFormats, WeldCountsDependOnHowTheFormatStoresVertices) {
  LoadReport stl, ply;
  load_mesh(mesh_file("box.stl"), {}, &stl);  // 3 vertices per facet
  load_mesh(mesh_file("box.ply"), {}, &ply);  // indexed
  EXPECT_EQ(stl.duplicate_vertices_welded, 36u - 8u);
  EXPECT_EQ(ply.duplicate_vertices_welded, 0u);
}

TEST(MeshIoFormats, TheExampleMeshesAreClosedAndOutward) {
  struct Expect {
    const char* file;
    std::size_t triangles;
    double volume;  // [m^3], analytic for the polyhedron
  };
  const double pi = kPi;
  const Expect cases[] = {
      {"hex_nut.obj", 120,
       0.01 * (2 * std::sqrt(3.0) * 0.025 * 0.025 - 12 * 0.008 * 0.008 * std::sin(pi / 12))},
      {"cylinder.obj", 192, 0.1 * 24 * 0.03 * 0.03 * std::sin(2 * pi / 48)},
      {"box.obj", 12, 0.06 * 0.04 * 0.1},
      {"sphere.obj", 1280, -1},
      {"mug.obj", 1184, -1},
  };
  for (const Expect& e : cases) {
    SCOPED_TRACE(e.file);
    const TriangleMesh m = load_mesh(mesh_file(e.file));
    EXPECT_EQ(m.triangles.size(), e.triangles);
    EXPECT_TRUE(IsClosedAndConsistent(m));
    EXPECT_GT(signed_volume(m), 0);
    if (e.volume > 0) {
      EXPECT_NEAR(signed_volume(m), e.volume, 1e-6 * e.volume);  // float coordinates
    }
  }
  const TriangleMesh sphere = load_mesh(mesh_file("sphere.obj"));
  for (const Vector3d& v : sphere.vertices) EXPECT_NEAR(v.norm(), 0.04, 1e-8);  // float
  const Box nut = bounds(load_mesh(mesh_file("hex_nut.obj")));
  EXPECT_NEAR(nut.hi.y(), 0.025, 1e-8);  // the flats 25 mm out, as in the paper
  EXPECT_NEAR(nut.lo.z(), -0.005, 1e-12);
}

// ---------------------------------------------------------------------------
// Scenes: several meshes, node transforms.

TEST(MeshIoMerge, TwoObjObjectsWeldIntoOneClosedBox) {
  LoadReport report;
  const TriangleMesh m = load_mesh(fixture("two_objects.obj"), {}, &report);
  expect_the_box(m, "two_objects.obj");
  EXPECT_EQ(report.mesh_instances, 2u);
  EXPECT_EQ(report.duplicate_vertices_welded, 36u - 8u);
}

TEST(MeshIoMerge, GltfNodeTreeAppliesTransformsAndKeepsMirroredPartsOutward) {
  // root: translate (0, 0, 1); a: +0.1 x; b: -0.1 x, 90 degrees about z;
  // c: +0.3 y, scale (-1, 2, 1). Each child instances the 60 x 40 x 100 mm box.
  LoadReport report;
  const TriangleMesh m = load_mesh(fixture("node_tree.gltf"), {}, &report);
  EXPECT_EQ(report.mesh_instances, 3u);
  EXPECT_EQ(report.input_triangles, 36u);
  ASSERT_EQ(m.triangles.size(), 36u);
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_TRUE(IsClosedAndConsistent(m));
  // glTF's rotation is a float quaternion: cos(90 deg) comes out as 6e-8.
  const double tol = 1e-8;
  const Box b = bounds(m);
  EXPECT_NEAR(b.lo.x(), -0.1 - 0.02, tol);
  EXPECT_NEAR(b.hi.x(), 0.1 + 0.03, tol);
  EXPECT_NEAR(b.lo.y(), -0.03, tol);
  EXPECT_NEAR(b.hi.y(), 0.3 + 0.04, tol);
  EXPECT_NEAR(b.lo.z(), 0.95, tol);
  EXPECT_NEAR(b.hi.z(), 1.05, tol);
  // Each part encloses a positive volume: the mirrored one (c) too.
  std::map<int, double> volume;  // by part: -1 (b), 0 (c), 1 (a)
  for (const auto& t : m.triangles) {
    const Vector3d c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3;
    const int part = c.y() > 0.15 ? 0 : (c.x() > 0 ? 1 : -1);
    volume[part] += (m.vertices[t[0]] - Vector3d(0, 0, 1))
                        .dot((m.vertices[t[1]] - Vector3d(0, 0, 1))
                                 .cross(m.vertices[t[2]] - Vector3d(0, 0, 1))) /
                    6.0;
  }
  EXPECT_NEAR(volume[1], 2.4e-4, 1e-10);
  EXPECT_NEAR(volume[-1], 2.4e-4, 1e-10);
  EXPECT_NEAR(volume[0], 4.8e-4, 1e-10);
}

TEST(MeshIoMerge, ColladaNodeMatrixApplies) {
  // The box in mm under a node matrix translating by (1000, 2000, 3000) mm.
  LoadOptions mm;
  mm.scale = 0.001;
  LoadReport report;
  const TriangleMesh m = load_mesh(fixture("box_matrix_mm.dae"), mm, &report);
  ASSERT_EQ(m.vertices.size(), 8u);
  const Box b = bounds(m);
  const Vector3d centre(1, 2, 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.lo[k], centre[k] - kHalf[k], 1e-9);
    EXPECT_NEAR(b.hi[k], centre[k] + kHalf[k], 1e-9);
  }
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
}

// ---------------------------------------------------------------------------
// Units.

TEST(MeshIoUnits, ScaleTurnsMillimetresIntoMetres) {
  LoadOptions mm;
  mm.scale = 0.001;
  for (const char* f : {"box_mm.obj", "box_mm.stl", "box_mm.3mf"}) {
    LoadReport report;
    expect_the_box(load_mesh(fixture(f), mm, &report), f, 1e-12);
    EXPECT_TRUE(report.warnings.empty()) << f << ": " << report.warnings.front();
  }
  // Unscaled, the same file is 1000 times larger.
  const Box b = bounds(load_mesh(fixture("box_mm.obj")));
  EXPECT_NEAR(b.hi.z(), 50.0, 1e-12);
}

TEST(MeshIoUnits, DeclaredUnitsAreNotAppliedButWarnedAbout) {
  // COLLADA says millimeter: at --scale 1 the numbers stay, with a warning.
  LoadReport dae;
  const Box b = bounds(load_mesh(fixture("box_matrix_mm.dae"), {}, &dae));
  EXPECT_NEAR(b.hi.z(), 3050.0, 1e-9);
  ASSERT_EQ(dae.warnings.size(), 1u);
  EXPECT_NE(dae.warnings[0].find("--units mm"), std::string::npos) << dae.warnings[0];
  // 3MF without a unit attribute means millimetres.
  LoadReport threemf;
  load_mesh(fixture("box_mm.3mf"), {}, &threemf);
  ASSERT_EQ(threemf.warnings.size(), 1u);
  EXPECT_NE(threemf.warnings[0].find("millimeter"), std::string::npos) << threemf.warnings[0];
  EXPECT_NE(threemf.warnings[0].find("--units mm"), std::string::npos) << threemf.warnings[0];
}

TEST(MeshIoUnits, FloatCoordinatesWidenToTheirShortestDecimal) {
  // Binary STL stores float(0.03) = 0.029999999329...; the loader gives 0.03.
  const TriangleMesh m = load_mesh(mesh_file("box.stl"));
  for (const Vector3d& v : m.vertices)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::abs(v[k]), kHalf[k]);
}

// ---------------------------------------------------------------------------
// Cleaning.

TEST(MeshIoClean, TriangulatesPolygonsAndDropsDegenerateTriangles) {
  // A quad (two triangles), a triangle with a repeated vertex, a collinear one.
  LoadReport report;
  const TriangleMesh m = load_mesh(fixture("degenerate.obj"), {}, &report);
  EXPECT_EQ(report.input_triangles, 4u);
  EXPECT_EQ(report.degenerate_dropped, 2u);
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);  // (2, 0, 0) only served the collinear triangle
  EXPECT_EQ(report.unused_vertices_dropped, 1u);
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vector3d n =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(n.z(), 0);  // the quad's winding is kept
    area += n.norm() / 2;
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
}

// ---------------------------------------------------------------------------
// The YCB objects (in ../shared/datasets/ycb when present).

TEST(MeshIoYcb, BananaLoadsWithAWarningAboutItsMissingMaterial) {
  const std::string banana = ycb_dir() + "/banana.obj";
  if (!fs::exists(banana)) GTEST_SKIP() << "no YCB data at " << ycb_dir();
  LoadReport report;
  const TriangleMesh m = load_mesh(banana, {}, &report);
  EXPECT_EQ(m.triangles.size(), 15728u);
  EXPECT_EQ(report.input_triangles, 15728u);
  EXPECT_TRUE(IsClosedAndConsistent(m));
  EXPECT_GT(signed_volume(m), 0);
  bool mtl = false;
  for (const std::string& w : report.warnings) mtl = mtl || w.find(".mtl") != std::string::npos;
  EXPECT_TRUE(mtl) << "no warning names the missing .mtl file";
  const Box b = bounds(m);  // 0.196 x 0.079 x 0.038 m, as the dataset's README says
  EXPECT_NEAR(b.hi.x() - b.lo.x(), 0.196, 0.001);
  EXPECT_NEAR(b.hi.y() - b.lo.y(), 0.079, 0.001);
  EXPECT_NEAR(b.hi.z() - b.lo.z(), 0.038, 0.001);
}

TEST(MeshIoYcb, EveryObjectIsClosedWith15728Triangles) {
  if (!fs::is_directory(ycb_dir())) GTEST_SKIP() << "no YCB data at " << ycb_dir();
  int n = 0;
  for (const auto& entry : fs::directory_iterator(ycb_dir())) {
    if (entry.path().extension() != ".obj") continue;
    SCOPED_TRACE(entry.path().string());
    const TriangleMesh m = load_mesh(entry.path().string());
    EXPECT_EQ(m.triangles.size(), 15728u);
    EXPECT_TRUE(IsClosedAndConsistent(m));
    EXPECT_GT(signed_volume(m), 0);
    ++n;
  }
  EXPECT_EQ(n, 10);
}

// ---------------------------------------------------------------------------
// Refusals: std::invalid_argument whose message starts with the path.

struct RefusalCase {
  const char* fixture;
  const char* expect;  // a piece of the message
};

void expect_refusal(const std::string& path, const std::string& piece, const LoadOptions& o = {}) {
  SCOPED_TRACE(path);
  try {
    load_mesh(path, o);
    ADD_FAILURE() << "loaded, expected a refusal saying '" << piece << "'";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(piece), std::string::npos) << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than std::invalid_argument: " << e.what();
  }
}

void PrintTo(const RefusalCase& c, std::ostream* os) { *os << c.fixture; }

class MeshIoRefuses : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(MeshIoRefuses, BrokenFile) {
  expect_refusal(fixture(GetParam().fixture), GetParam().expect);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, MeshIoRefuses,
    ::testing::Values(
        RefusalCase{"empty.stl", "empty"}, RefusalCase{"empty.obj", "empty"},
        RefusalCase{"whitespace.obj", "white space"}, RefusalCase{"random.stl", "malformed"},
        RefusalCase{"random.obj", "binary data"}, RefusalCase{"random.ply", "malformed"},
        RefusalCase{"random.glb", "not a valid .glb"}, RefusalCase{"random.3mf", "corrupt 3MF"},
        RefusalCase{"truncated.3mf", "corrupt 3MF"}, RefusalCase{"corrupt.3mf", "corrupt 3MF"},
        RefusalCase{"truncated_header.ply", "no end_header"},
        RefusalCase{"bad_index_list.dae", "index list"},
        RefusalCase{"random.bin", "unknown format"}, RefusalCase{"truncated.stl", "truncated"},
        RefusalCase{"garbage_ascii.stl", "malformed"},
        RefusalCase{"truncated_ascii.stl", "truncated"}, RefusalCase{"truncated.ply", "truncated"},
        RefusalCase{"truncated_binary.ply", "truncated"}, RefusalCase{"truncated.off", "truncated"},
        RefusalCase{"truncated.glb", "truncated"}, RefusalCase{"unknown.xyzzy", "unknown format"},
        RefusalCase{"not_a_mesh.txt", "unknown format"},
        RefusalCase{"only_vertices.obj", "no triangles"},
        RefusalCase{"only_lines.obj", "no triangles"},
        RefusalCase{"only_degenerate.obj", "degenerate"}, RefusalCase{"nan.obj", "non-finite"},
        RefusalCase{"inf.obj", "non-finite"}, RefusalCase{"bad_index.obj", "out of range"}),
    [](const auto& info) {
      std::string n = info.param.fixture;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(MeshIoRefuses, MissingFile) {
  expect_refusal(fixture("no_such_mesh.obj"), "no such file");
  expect_refusal("relative/no_such_mesh.stl", "working directory");
}

TEST(MeshIoRefuses, Directory) { expect_refusal(source("tests/data/mesh"), "directory"); }

TEST(MeshIoRefuses, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  ScratchDir dir;
  const std::string f = dir.write("locked.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  fs::permissions(f, fs::perms::none);
  expect_refusal(f, "cannot open");
}

TEST(MeshIoRefuses, MoreThanMaxTriangles) {
  LoadOptions o;
  o.max_triangles = 11;
  for (const char* f : {"box.obj", "box.stl", "box.glb"}) {
    expect_refusal(mesh_file(f), "has 12 triangles", o);
    expect_refusal(mesh_file(f), "--max-triangles 11", o);
  }
  o.max_triangles = 12;
  EXPECT_EQ(load_mesh(mesh_file("box.obj"), o).triangles.size(), 12u);
}

TEST(MeshIoRefuses, BadScale) {
  for (const double s : std::vector<double>{0.0, -1.0, NAN, INFINITY}) {
    LoadOptions o;
    o.scale = s;
    expect_refusal(mesh_file("box.obj"), "scale", o);
  }
}

TEST(MeshIoRefuses, NonFiniteAfterScaling) {
  LoadOptions o;
  o.scale = 1e308;
  expect_refusal(fixture("box_mm.obj"), "not finite", o);
}

// ---------------------------------------------------------------------------
// Quiet, thread-safe, and a large mesh.

TEST(MeshIoQuiet, AssimpPrintsNothing) {
  std::vector<std::string> files;
  for (const auto& d : {source("meshes"), source("tests/data/mesh")})
    for (const auto& entry : fs::directory_iterator(d)) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 30u);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  int loaded = 0, refused = 0;
  for (const std::string& f : files) {
    try {
      load_mesh(f);
      ++loaded;
    } catch (const std::invalid_argument&) {
      ++refused;
    }
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  EXPECT_GT(loaded, 15);
  EXPECT_GT(refused, 20);
}

TEST(MeshIoThreads, ConcurrentLoadsKeepTheirOwnWarnings) {
  std::vector<std::thread> threads;
  std::vector<int> failures(8, 0);
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([i, &failures] {
      for (int r = 0; r < 10; ++r) {
        LoadReport report;
        if (i % 2 == 0) {
          load_mesh(fixture("box_matrix_mm.dae"), {}, &report);  // one unit warning
          if (report.warnings.size() != 1) ++failures[i];
        } else {
          const TriangleMesh m = load_mesh(mesh_file("box.obj"), {}, &report);
          if (!report.warnings.empty() || m.vertices.size() != 8) ++failures[i];
        }
      }
    });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 8; ++i) EXPECT_EQ(failures[i], 0) << "thread " << i;
}

/// A UV sphere of radius r with 2 lon (lat - 1) triangles.
TriangleMesh uv_sphere(double r, int lon, int lat) {
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, -r);
  for (int i = 1; i < lat; ++i) {
    const double a = -kPi / 2 + kPi * i / lat;
    for (int j = 0; j < lon; ++j) {
      const double b = 2 * kPi * j / lon;
      m.vertices.emplace_back(r * std::cos(a) * std::cos(b), r * std::cos(a) * std::sin(b),
                              r * std::sin(a));
    }
  }
  m.vertices.emplace_back(0, 0, r);
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto ring = [lon](int i, int j) { return 1 + (i - 1) * lon + (j % lon); };
  for (int j = 0; j < lon; ++j) {
    m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
    m.triangles.push_back({top, ring(lat - 1, j), ring(lat - 1, j + 1)});
    for (int i = 1; i + 1 < lat; ++i) {
      m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  }
  return m;
}

TEST(MeshIoSave, RoundTripsObjAndStl) {
  ScratchDir dir;
  const TriangleMesh box = load_mesh(mesh_file("box.obj"));
  for (const char* name : {"copy.obj", "copy.STL"}) {
    save_mesh(box, dir.path(name));
    const TriangleMesh back = load_mesh(dir.path(name));
    expect_the_box(back, name);
    EXPECT_EQ(corner_triangles(back), corner_triangles(box));
  }
  EXPECT_THROW(save_mesh(box, dir.path("copy.ply")), std::invalid_argument);
  EXPECT_THROW(save_mesh(box, dir.path("missing_folder/copy.obj")), std::runtime_error);
  TriangleMesh bad = box;
  bad.triangles[0][1] = 99;
  EXPECT_THROW(save_mesh(bad, dir.path("bad.obj")), std::invalid_argument);
}

TEST(MeshIoSave, LargeSphereLoadsAndIsRefusedOverTheLimit) {
  ScratchDir dir;
  const TriangleMesh s = uv_sphere(0.04, 250, 201);  // 100,000 triangles
  ASSERT_EQ(s.triangles.size(), 100000u);
  for (const char* name : {"sphere.stl", "sphere.obj"}) {
    SCOPED_TRACE(name);
    save_mesh(s, dir.path(name));
    LoadReport report;
    const TriangleMesh m = load_mesh(dir.path(name), {}, &report);
    EXPECT_EQ(m.triangles.size(), 100000u);
    EXPECT_EQ(m.vertices.size(), s.vertices.size());
    EXPECT_TRUE(IsClosedAndConsistent(m));
    EXPECT_NEAR(signed_volume(m), signed_volume(s), 1e-6 * signed_volume(s));
    LoadOptions o;
    o.max_triangles = 99999;
    expect_refusal(dir.path(name), "has 100,000 triangles, more than --max-triangles 99,999", o);
  }
}

}  // namespace
}  // namespace grasp
