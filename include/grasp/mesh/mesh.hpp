#pragma once
/// @file
/// A triangle mesh in the object frame O, and loading it from a file (assimp,
/// behind src/mesh/ only: load.cpp imports and merges, precheck_*.cpp check the
/// formats assimp 5.2 mishandles).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace grasp {

/// An indexed triangle mesh. Vertices in metres, in the object frame O.
/// Triangles index `vertices`, counter-clockwise seen from outside for a closed,
/// outward-oriented mesh.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< p_OV [m]
  std::vector<std::array<int, 3>> triangles;
};

/// How file coordinates become metres.
struct LoadOptions {
  double scale{1.0};                     ///< metres per file unit (--units / --scale)
  std::size_t max_triangles{5'000'000};  ///< refuse larger meshes (--max-triangles)
};

/// What loading found and did.
struct LoadReport {
  std::string format;                 ///< assimp's format id, e.g. "obj", "stl", "glb", "dae"
  std::size_t input_triangles{0};     ///< triangles after triangulation, before cleaning
  std::size_t degenerate_dropped{0};  ///< repeated vertex or zero area
  std::size_t duplicate_vertices_welded{0};  ///< vertices merged by exact position
  std::size_t mesh_instances{0};             ///< meshes (times the nodes using them) merged
  std::size_t non_triangles_dropped{0};      ///< point and line primitives ignored
  std::size_t unused_vertices_dropped{0};    ///< vertices no kept triangle uses
  /// E.g. a missing material file, a unit the file declares. Plain sentences
  /// without the file's path (the caller prefixes it).
  std::vector<std::string> warnings;
};

/// Loads every mesh of the scene with its node transforms, triangulates, welds
/// duplicate vertices, drops degenerate (zero-area) triangles, scales to metres.
///
/// Reads what assimp 5.2 reads that has triangles or polygons: STL (ASCII and
/// binary), OBJ, PLY, OFF, glTF/GLB, COLLADA and 3MF are tested; other assimp
/// formats load the same way. Details:
/// - Coordinates are the file's numbers times `options.scale`, for every format.
///   Units a file declares (COLLADA's <unit>, which assimp would apply and this
///   loader undoes; 3MF's unit attribute, millimetres by default) are not applied;
///   when one differs from `scale` a warning names the --units/--scale to use.
///   COLLADA's up axis is ignored too: the frame O is the file's frame.
/// - Node transforms (with instancing) are applied; a mirroring transform flips
///   its triangles' winding so that they keep facing out.
/// - assimp stores coordinates as float; each is widened to the shortest decimal
///   that reads back as that float, so "0.03" in a file (or float(0.03) in a
///   binary file) loads as the double 0.03, not 0.029999999329.
/// - Vertices are welded by exact position (after transform and scale) across all
///   meshes; triangles with a repeated vertex or a height below 1e-12 of their
///   longest edge are dropped, then vertices no kept triangle uses.
/// - Points and lines are ignored (counted in the report). Missing material or
///   texture files only warn. assimp's log never reaches stdout or stderr; its
///   warnings and errors go to `report->warnings`, prefixed "assimp: ".
/// - PLY, OFF, ASCII STL, GLB headers, COLLADA index lists and 3MF packages
///   (every zip entry's CRC) are checked before assimp reads them: assimp 5.2
///   crashes, hangs or invents data on some truncated or corrupt files of these
///   formats.
/// Thread-safe: concurrent calls are fine (each gets its own assimp messages).
/// @throws std::invalid_argument "<path>: <cause>; <fix>" for a missing, unreadable
///   or empty file, a directory, an unknown format, malformed or truncated
///   content, no triangles, non-finite coordinates, more than max_triangles, or a
///   scale that is not a positive finite number.
TriangleMesh load_mesh(const std::string& path, const LoadOptions& options = {},
                       LoadReport* report = nullptr);

/// Writes a mesh as ASCII OBJ (".obj", coordinates at full double precision) or
/// binary STL (".stl", float) by the extension, case-insensitive; atomically.
/// @throws std::invalid_argument for another extension or an index out of range.
/// @throws std::runtime_error (grasp::OutputError) on I/O failure.
void save_mesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace grasp
