// The plan as a glTF scene: see grasp/io/scene_export.hpp. assimp's exporter is
// used here only (its importer: src/mesh/load.cpp).

#include "grasp/io/scene_export.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include "grasp/common/errors.hpp"
#include "grasp/common/math.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

// A triangle soup in a shape's own frame.
struct Soup {
  std::vector<Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

Soup box(const Vector3d& size) {
  Soup s;
  const Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    s.vertices.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  // Outward quads of the cube, two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

Soup sphere(double r, int rings = 12, int sectors = 24) {
  Soup s;
  for (int i = 0; i <= rings; ++i) {
    const double phi = kPi * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double theta = 2 * kPi * j / sectors;
      s.vertices.emplace_back(r * std::sin(phi) * std::cos(theta), r * std::sin(phi) * std::sin(theta),
                              r * std::cos(phi));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const int a = i * sectors + j, b = i * sectors + (j + 1) % sectors;
      const int c = a + sectors, d = b + sectors;
      if (i > 0) s.triangles.push_back({a, c, b});
      if (i + 1 < rings) s.triangles.push_back({b, c, d});
    }
  return s;
}

Soup cylinder(double r, double length, int sectors = 24) {
  Soup s;
  for (int end = 0; end < 2; ++end)
    for (int j = 0; j < sectors; ++j) {
      const double theta = 2 * kPi * j / sectors;
      s.vertices.emplace_back(r * std::cos(theta), r * std::sin(theta), (end ? 0.5 : -0.5) * length);
    }
  const int bottom = static_cast<int>(s.vertices.size());
  s.vertices.emplace_back(0, 0, -0.5 * length);
  s.vertices.emplace_back(0, 0, 0.5 * length);
  for (int j = 0; j < sectors; ++j) {
    const int a = j, b = (j + 1) % sectors, c = a + sectors, d = b + sectors;
    s.triangles.push_back({a, b, d});
    s.triangles.push_back({a, d, c});
    s.triangles.push_back({bottom, b, a});
    s.triangles.push_back({bottom + 1, c, d});
  }
  return s;
}

Soup soup_of(const LinkShape& shape) {
  switch (shape.kind) {
    case LinkShape::Kind::kBox:
      return box(shape.size);
    case LinkShape::Kind::kSphere:
      return sphere(shape.radius);
    case LinkShape::Kind::kCylinder:
      return cylinder(shape.radius, shape.length);
    case LinkShape::Kind::kMesh:
      break;
  }
  return {shape.mesh->vertices, shape.mesh->triangles};
}

aiMesh* ai_mesh(const Soup& s, unsigned material, const std::string& name) {
  auto* m = new aiMesh;
  m->mName = name;
  m->mMaterialIndex = material;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(s.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i)
    m->mVertices[i] = aiVector3D(static_cast<ai_real>(s.vertices[i].x()), static_cast<ai_real>(s.vertices[i].y()),
                                 static_cast<ai_real>(s.vertices[i].z()));
  m->mNumFaces = static_cast<unsigned>(s.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) m->mFaces[f].mIndices[k] = static_cast<unsigned>(s.triangles[f][k]);
  }
  return m;
}

aiMaterial* material(const std::string& name, float r, float g, float b) {
  auto* m = new aiMaterial;
  const aiString n(name);
  m->AddProperty(&n, AI_MATKEY_NAME);
  const aiColor4D colour(r, g, b, 1.0f);
  m->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  m->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  return m;
}

aiMatrix4x4 ai_transform(const Eigen::Isometry3d& X) {
  aiMatrix4x4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = static_cast<ai_real>(X.matrix()(r, c));
  return m;
}

aiNode* node(const std::string& name, const aiMatrix4x4& X, std::vector<unsigned> meshes) {
  auto* n = new aiNode(name);
  n->mTransformation = X;
  n->mNumMeshes = static_cast<unsigned>(meshes.size());
  if (!meshes.empty()) {
    n->mMeshes = new unsigned[meshes.size()];
    for (size_t i = 0; i < meshes.size(); ++i) n->mMeshes[i] = meshes[i];
  }
  return n;
}

void add_children(aiNode* parent, const std::vector<aiNode*>& children) {
  parent->mNumChildren = static_cast<unsigned>(children.size());
  parent->mChildren = new aiNode*[children.size()];
  for (size_t i = 0; i < children.size(); ++i) {
    children[i]->mParent = parent;
    parent->mChildren[i] = children[i];
  }
}

}  // namespace

std::string scene_glb(const TriangleMesh& object, const MeshPlan& plan) {
  aiScene scene;
  std::vector<aiMesh*> meshes{ai_mesh({object.vertices, object.triangles}, 0, "object")};
  std::vector<aiNode*> top{node("object", aiMatrix4x4(), {0})};
  const KinematicHand* hand = plan.hand.kinematic.get();
  std::vector<std::string> shape_names;
  if (hand != nullptr) {  // one mesh per collision shape, shared by every grasp
    for (const HandLink& link : hand->links)
      for (size_t s = 0; s < link.shapes.size(); ++s) {
        shape_names.push_back(link.name + (link.shapes.size() > 1 ? "_" + std::to_string(s) : ""));
        meshes.push_back(ai_mesh(soup_of(link.shapes[s]), 1, shape_names.back()));
      }
  } else {
    meshes.push_back(ai_mesh(sphere(plan.hand.finger_radius), 1, "fingertip"));
  }
  const auto& grasps = plan.result.grasps;
  for (size_t k = 0; k < grasps.size(); ++k) {
    const PlannedGrasp& g = grasps[k];
    std::vector<aiNode*> parts;
    if (hand != nullptr && g.kinematic.valid) {
      const std::vector<PlacedShape> placed = placed_shapes(*hand, g.kinematic.X_OR, g.kinematic.q);
      for (size_t i = 0; i < placed.size(); ++i)
        parts.push_back(node(shape_names[i], ai_transform(placed[i].X_OS), {static_cast<unsigned>(1 + i)}));
    } else {
      for (int i = 0; i < g.n; ++i) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() = g.fingers[i].p_OC +
                          (plan.hand.finger_radius + plan.hand.clearance) * g.fingers[i].normal_O.normalized();
        parts.push_back(node("fingertip_" + std::to_string(i), ai_transform(X), {1}));
      }
    }
    aiNode* n = node("grasp_" + std::to_string(k + 1), aiMatrix4x4(), {});
    add_children(n, parts);
    top.push_back(n);
  }
  scene.mRootNode = node("grasp_scene", aiMatrix4x4(), {});
  add_children(scene.mRootNode, top);
  scene.mNumMeshes = static_cast<unsigned>(meshes.size());
  scene.mMeshes = new aiMesh*[meshes.size()];
  for (size_t i = 0; i < meshes.size(); ++i) scene.mMeshes[i] = meshes[i];
  scene.mNumMaterials = 2;
  scene.mMaterials = new aiMaterial*[2];
  scene.mMaterials[0] = material("object", 0.75f, 0.77f, 0.8f);
  scene.mMaterials[1] = material("hand", 0.31f, 0.42f, 0.93f);
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, "glb2");
  if (blob == nullptr)
    throw OutputError(std::string("the glTF scene could not be written: ") + exporter.GetErrorString());
  return std::string(static_cast<const char*>(blob->data), blob->size);
}

}  // namespace grasp
