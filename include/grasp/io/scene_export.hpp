#pragma once
/// @file
/// The object and the hand at each returned grasp as one glTF 2.0 binary scene
/// (.glb), through assimp's exporter (src/io/scene_export.cpp only): for Blender,
/// MeshLab or a simulator. Frames: the object's (metres, z as in the mesh).

#include <string>

#include "grasp/mesh/mesh.hpp"
#include "grasp/plan/plan_mesh.hpp"

namespace grasp {

/// The .glb bytes: node "object" with the mesh, and per returned grasp k a node
/// "grasp_K" holding the hand at the grasp: for a URDF hand one node per
/// collision shape, named LINK or LINK_N, at its pose (boxes, spheres and cylinders
/// tessellated, meshes as loaded); for the fingertip model a small sphere per
/// contact. @throws OutputError when assimp cannot write the scene.
std::string scene_glb(const TriangleMesh& object, const MeshPlan& plan);

}  // namespace grasp
