// load_mesh: the format checks (prechecks.hpp), assimp's import, and the merge
// of the scene's meshes into one TriangleMesh. With assimp_log.cpp, the only
// file that includes assimp's headers.

#include "grasp/mesh/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Dense>
#include <assimp/Importer.hpp>

#include "mesh/assimp_log.hpp"
#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"
#include "mesh/units.hpp"
#include "mesh/weld.hpp"

namespace grasp {
namespace {

using namespace mesh_detail;  // NOLINT(build/namespaces): this stage's private helpers
using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;

Matrix4d to_eigen(const aiMatrix4x4& m) {
  Matrix4d t;
  t << widen(m.a1), widen(m.a2), widen(m.a3), widen(m.a4),  //
      widen(m.b1), widen(m.b2), widen(m.b3), widen(m.b4),   //
      widen(m.c1), widen(m.c2), widen(m.c3), widen(m.c4),   //
      widen(m.d1), widen(m.d2), widen(m.d3), widen(m.d4);
  return t;
}

std::string mesh_name(const aiMesh* m, std::size_t i) {
  const std::string n = m->mName.C_Str();
  return n.empty() ? "mesh " + std::to_string(i) : "mesh '" + n + "'";
}

// ---------------------------------------------------------------------------
// Import

/// Imports without post-processing: assimp's Triangulate step asserts (and
/// aborts the process) on some malformed meshes, so check_faces runs first.
const aiScene* read_scene(Assimp::Importer& importer, const std::string& path,
                          const std::string& ext) {
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, 0);
  } catch (const std::bad_alloc&) {
    refuse(path,
           "out of memory while reading it (the file declares more data than fits); "
           "check the file or raise --max-triangles only if it is genuine");
  } catch (const std::exception& e) {
    refuse(path, std::string("cannot read it: ") + e.what() + "; the file is malformed");
  }
  if (scene != nullptr) return scene;
  const std::string err = trim(importer.GetErrorString());
  if (err.find("No suitable reader found") == std::string::npos)
    refuse(path, "malformed or truncated " +
                     (ext.empty() ? std::string("file") : "." + ext + " file") + ": assimp: " +
                     err + content_hint(path, ext) + "; re-export or re-download the mesh");
  if (ext.empty() || !importer.IsExtensionSupported("." + ext))
    refuse(path,
           "unknown format: assimp has no reader for " +
               (ext.empty() ? std::string("files without an extension") : "'." + ext + "' files") +
               " and none recognised the content; convert the mesh to STL, OBJ, PLY, "
               "OFF, glTF/GLB, COLLADA (.dae) or 3MF");
  refuse(path, "not a valid ." + ext + " file: assimp's ." + ext +
                   " reader did not recognise the content (random or corrupt bytes, or a "
                   "wrong extension)" +
                   content_hint(path, ext) + "; re-export or re-download the mesh");
}

/// The format id of the reader that read the file (the file's extension when
/// that reader takes it, else the reader's first), and whether it is COLLADA's.
std::string format_of(const Assimp::Importer& importer, const std::string& ext, bool* collada) {
  const int idx = importer.GetPropertyInteger("importerIndex", -1);
  const aiImporterDesc* desc =
      idx >= 0 ? importer.GetImporterInfo(static_cast<size_t>(idx)) : nullptr;
  *collada = desc != nullptr && desc->mName != nullptr &&
             lower(desc->mName).find("collada") != std::string::npos;
  if (desc == nullptr || desc->mFileExtensions == nullptr) return ext;
  std::istringstream exts(lower(desc->mFileExtensions));
  std::string first, e;
  while (exts >> e) {
    if (first.empty()) first = e;
    if (e == ext) return e;
  }
  return first;
}

/// Refuses faces without vertices or with indices out of range, and sets the
/// mesh's primitive types exactly, as the triangulation step relies on them (a
/// mesh without faces is a point set).
void check_faces(const std::string& path, aiMesh* m, unsigned i) {
  if (m->mNumFaces > 0 && (m->mFaces == nullptr || m->mVertices == nullptr))
    refuse(path, "malformed " + mesh_name(m, i) + ": faces without vertex data");
  unsigned types = 0;
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    const aiFace& face = m->mFaces[f];
    if (face.mNumIndices == 0 || face.mIndices == nullptr)
      refuse(path, "malformed " + mesh_name(m, i) + ": face " + std::to_string(f) +
                       " has no vertices (truncated or corrupt data); re-export the mesh");
    for (unsigned k = 0; k < face.mNumIndices; ++k)
      if (face.mIndices[k] >= m->mNumVertices)
        refuse(path, "malformed " + mesh_name(m, i) + ": face " + std::to_string(f) +
                         " uses vertex " + std::to_string(face.mIndices[k]) + " of " +
                         std::to_string(m->mNumVertices) + "; re-export the mesh");
    types |= face.mNumIndices == 1   ? aiPrimitiveType_POINT
             : face.mNumIndices == 2 ? aiPrimitiveType_LINE
             : face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE
                                     : aiPrimitiveType_POLYGON;
  }
  m->mPrimitiveTypes = types != 0 ? types : static_cast<unsigned>(aiPrimitiveType_POINT);
}

/// Checks what the reader produced before post-processing touches it; refuses a
/// scene without triangles or polygons.
void check_scene(const std::string& path, const std::string& ext, const aiScene* scene) {
  if (scene->mRootNode == nullptr) refuse(path, "malformed scene: assimp built no node tree");
  std::size_t surface_meshes = 0, points_lines = 0, loose_vertices = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    aiMesh* m = scene->mMeshes[i];
    if (m == nullptr) refuse(path, "malformed scene: mesh " + std::to_string(i) + " is missing");
    check_faces(path, m, i);
    if (m->mPrimitiveTypes & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON)) ++surface_meshes;
    loose_vertices += m->mNumFaces == 0 ? m->mNumVertices : 0;
    for (unsigned f = 0; f < m->mNumFaces; ++f) points_lines += m->mFaces[f].mNumIndices < 3;
  }
  if (surface_meshes > 0) return;
  std::string what = "contains no triangles or polygons";
  if (points_lines > 0 || loose_vertices > 0) {
    what += " (only ";
    if (points_lines > 0) what += count_str(points_lines) + " points or lines";
    if (points_lines > 0 && loose_vertices > 0) what += " and ";
    if (loose_vertices > 0) what += count_str(loose_vertices) + " vertices without faces";
    what += ")";
  } else if (scene->mNumMeshes == 0) {
    what += " (no meshes at all)";
  }
  refuse(path, what + content_hint(path, ext) + "; a grasp needs a surface mesh");
}

const aiScene* triangulate(Assimp::Importer& importer, const std::string& path,
                           const std::string& format) {
  const aiScene* scene = nullptr;
  try {
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  } catch (const std::exception& e) {
    refuse(path, std::string("cannot triangulate it: ") + e.what() + "; the file is malformed");
  }
  if (scene == nullptr)
    refuse(path, "malformed " + format + " file: assimp: " + trim(importer.GetErrorString()) +
                     "; re-export the mesh");
  return scene;
}

// ---------------------------------------------------------------------------
// Merge

struct Instance {
  const aiMesh* mesh;
  unsigned index;      // in the scene's mesh list
  Matrix4d transform;  // mesh -> O, in file units
};

void collect(const aiScene* scene, const aiNode* node, const Matrix4d& parent,
             std::vector<Instance>* out, int depth, const std::string& path) {
  if (depth > 1000) refuse(path, "malformed scene: the node tree is deeper than 1000 levels");
  const Matrix4d t = parent * to_eigen(node->mTransformation);
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const unsigned m = node->mMeshes[i];
    if (m >= scene->mNumMeshes || scene->mMeshes[m] == nullptr)
      refuse(path, "malformed scene: a node refers to mesh " + std::to_string(m) + " of " +
                       std::to_string(scene->mNumMeshes));
    out->push_back({scene->mMeshes[m], m, t});
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    if (node->mChildren[c] != nullptr) collect(scene, node->mChildren[c], t, out, depth + 1, path);
}

/// The mesh instances of the scene, mesh -> O; `collada_unit` [m per file unit]
/// undone at the root (assimp's COLLADA reader applies it there).
std::vector<Instance> instances_of(const aiScene* scene, double collada_unit,
                                   const std::string& path) {
  std::vector<Instance> instances;
  collect(scene, scene->mRootNode, Matrix4d::Identity(), &instances, 0, path);
  Matrix4d root_fix = Matrix4d::Identity();
  if (collada_unit != 1.0) root_fix.topLeftCorner<3, 3>() /= collada_unit;
  if (!root_fix.isIdentity()) {
    const Matrix4d root = to_eigen(scene->mRootNode->mTransformation);
    const Matrix4d undo = root * root_fix * root.inverse();
    for (Instance& in : instances) in.transform = undo * in.transform;
  }
  return instances;
}

/// Counts the triangles and points or lines into `rep`, refuses too many or
/// none; returns the vertices of the meshes with triangles.
std::size_t count_triangles(const std::vector<Instance>& instances, const LoadOptions& options,
                            const std::string& path, LoadReport* rep) {
  std::size_t in_vertices = 0;
  for (const Instance& in : instances) {
    const aiMesh* m = in.mesh;
    bool has_tri = false;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const bool tri = m->mFaces[f].mNumIndices == 3;
      rep->input_triangles += tri;
      rep->non_triangles_dropped += !tri;
      has_tri = has_tri || tri;
    }
    if (has_tri) {
      ++rep->mesh_instances;
      in_vertices += m->mNumVertices;
    }
  }
  if (rep->input_triangles > options.max_triangles)
    refuse(path, "has " + count_str(rep->input_triangles) +
                     " triangles, more than --max-triangles " + count_str(options.max_triangles) +
                     "; simplify the mesh or raise --max-triangles");
  if (rep->input_triangles > static_cast<std::size_t>(std::numeric_limits<int>::max() / 3))
    refuse(path, "has " + count_str(rep->input_triangles) +
                     " triangles, more than a mesh with int indices can hold; simplify the mesh");
  if (rep->input_triangles == 0)  // (surface meshes exist, but no node uses them)
    refuse(path,
           "contains no triangles: the scene's nodes use none of its meshes; re-export "
           "the mesh with its objects visible");
  return in_vertices;
}

/// A repeated vertex, or a height below 1e-12 of the longest edge.
bool is_degenerate(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  if (a == b || b == c || a == c) return true;
  const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-12 * l2);
}

/// The triangles' corners in O [m], those of degenerate triangles apart.
struct Corners {
  std::vector<Vector3d> kept, degenerate;
  std::size_t referenced{0};  // vertices the triangles use, over all instances
};

/// Adds an instance's triangles to `corners`: each vertex a triangle uses
/// widened, transformed and scaled once; a mirroring transform flips winding.
void add_corners(const Instance& in, double scale, const std::string& path, Corners* corners) {
  const aiMesh* m = in.mesh;
  const Matrix3d lin = scale * in.transform.topLeftCorner<3, 3>();
  const Vector3d off = scale * in.transform.topRightCorner<3, 1>();
  const bool mirror = lin.determinant() < 0;
  std::vector<Vector3d> p_OV(m->mNumVertices);
  std::vector<char> known(m->mNumVertices, 0);
  // Many formats (OBJ, STL) repeat a position once per corner: widen and
  // transform each distinct float triple once.
  mesh_detail::ExactIndex<float> seen(m->mNumVertices / 4 + 1);
  std::vector<Vector3d> p_seen;
  p_seen.reserve(m->mNumVertices / 4 + 1);
  auto corner = [&](unsigned v) {
    if (known[v]) return p_OV[v];
    known[v] = 1;
    ++corners->referenced;
    const aiVector3D& a = m->mVertices[v];
    bool added = false;
    const int id = seen.insert({a.x, a.y, a.z}, &added);
    if (!added) return p_OV[v] = p_seen[static_cast<std::size_t>(id)];
    const Vector3d p_file(widen(a.x), widen(a.y), widen(a.z));
    if (!p_file.allFinite())
      refuse(path,
             "vertex " + std::to_string(v) + " of " + mesh_name(m, in.index) +
                 " has a non-finite coordinate (" + fmt_double(p_file.x()) + ", " +
                 fmt_double(p_file.y()) + ", " + fmt_double(p_file.z()) +
                 "; values beyond 3.4e38 overflow assimp's float); fix or re-export the mesh");
    const Vector3d p = lin * p_file + off;
    if (!p.allFinite())
      refuse(path, "vertex " + std::to_string(v) + " of " + mesh_name(m, in.index) +
                       " is not finite after the node transforms and the scale " +
                       fmt_double(scale) + "; check the file's transforms and --scale");
    p_OV[v] = p + Vector3d::Zero();  // -0.0 -> +0.0: the same position
    p_seen.push_back(p_OV[v]);
    return p_OV[v];
  };
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    const aiFace& face = m->mFaces[f];
    if (face.mNumIndices != 3) continue;
    const Vector3d a = corner(face.mIndices[0]);
    Vector3d b = corner(face.mIndices[1]);
    Vector3d c = corner(face.mIndices[2]);
    if (mirror) std::swap(b, c);
    std::vector<Vector3d>& out = is_degenerate(a, b, c) ? corners->degenerate : corners->kept;
    out.insert(out.end(), {a, b, c});
  }
}

/// Transforms, scales and welds the instances' triangles by exact position,
/// drops degenerate triangles and the vertices only they use.
TriangleMesh merge(const std::vector<Instance>& instances, std::size_t in_vertices, double scale,
                   const std::string& path, LoadReport* rep) {
  Corners corners;
  for (const Instance& in : instances)
    if (in.mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) add_corners(in, scale, path, &corners);
  // The degenerate triangles go last, so the vertices only they use are welded
  // last: the kept triangles' vertices come first, in order of first use.
  const std::size_t kept = corners.kept.size() / 3;
  rep->degenerate_dropped = corners.degenerate.size() / 3;
  std::vector<Vector3d> p_OC = std::move(corners.kept);
  p_OC.insert(p_OC.end(), corners.degenerate.begin(), corners.degenerate.end());
  corners.degenerate = {};
  TriangleMesh out = weld_corners(p_OC);
  const std::size_t welded = out.vertices.size();
  out.triangles.resize(kept);
  int used = 0;
  for (const auto& t : out.triangles) used = std::max({used, t[0] + 1, t[1] + 1, t[2] + 1});
  out.vertices.resize(static_cast<std::size_t>(used));
  rep->duplicate_vertices_welded = corners.referenced - welded;
  rep->unused_vertices_dropped = in_vertices - corners.referenced + (welded - out.vertices.size());
  if (out.triangles.empty())
    refuse(path, "contains no triangles with area: all " + count_str(rep->input_triangles) +
                     " of its triangles are degenerate (repeated or collinear vertices); check "
                     "the file and --scale");
  return out;
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const LoadOptions& options, LoadReport* report) {
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    refuse(path, "the scale " + fmt_double(options.scale) +
                     " is not a positive, finite number of metres per file unit; fix --units "
                     "or --scale");
  const Precheck pre = run_prechecks(path, options.max_triangles);
  LoadReport rep;
  if (!pre.stl_warning.empty()) rep.warnings.push_back(pre.stl_warning);

  AssimpLog log;
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, false);
  const aiScene* scene = read_scene(importer, path, pre.ext);
  bool collada = false;
  rep.format = format_of(importer, pre.ext, &collada);
  const std::string corruption = log.corruption();
  if (!corruption.empty())
    refuse(path, "malformed " + rep.format + " file: assimp: " + corruption +
                     "; re-export or re-download the mesh");
  check_scene(path, pre.ext, scene);
  scene = triangulate(importer, path, rep.format);

  const double collada_unit = check_declared_unit(path, pre, collada, options.scale, &rep);
  const std::vector<Instance> instances = instances_of(scene, collada_unit, path);
  const std::size_t in_vertices = count_triangles(instances, options, path, &rep);
  TriangleMesh out = merge(instances, in_vertices, options.scale, path, &rep);

  if (rep.non_triangles_dropped > 0)
    rep.warnings.push_back("ignored " + count_str(rep.non_triangles_dropped) +
                           " point and line primitives; only triangles and polygons are used");
  for (std::string& w : log.warnings()) rep.warnings.push_back(std::move(w));
  if (report != nullptr) *report = std::move(rep);
  return out;
}

}  // namespace grasp
