#pragma once
/// @file
/// Checks of a mesh file before assimp reads it (private to src/mesh/): the file
/// system, and the structure of the formats whose assimp 5.2 readers crash, hang
/// or invent data on truncated or corrupt input. Each check is in its own file,
/// precheck_<format>.cpp. Every one throws std::invalid_argument
/// "<path>: <problem>; <fix>" (see mesh_detail::refuse) and leaves a file it does
/// not recognise as its format to assimp, which refuses it with its own message.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace grasp::mesh_detail {

/// The file exists, is a readable regular file and holds more than white space.
/// Returns its size [bytes]. (precheck_file.cpp)
std::uintmax_t check_file(const std::string& path);

/// PLY: walks the body as the header declares it (assimp crashes on truncated
/// binary data, repeats garbage faces on truncated ASCII data and loops forever
/// without end_header). (precheck_ply.cpp)
void check_ply(const std::string& path);

/// OFF: the counts match the lines and every face has 1 to 9 valid indices
/// (assimp aborts or invents data otherwise). (precheck_off.cpp)
void check_off(const std::string& path);

/// STL: binary when the size matches the facet count in the header (as assimp
/// decides; refused over `max_triangles` before assimp allocates them), else
/// ASCII, whose grammar is checked (assimp accepts a file cut off inside a
/// facet). Returns a warning, "" if none. (precheck_stl.cpp)
std::string check_stl(const std::string& path, std::uintmax_t size, std::size_t max_triangles);

/// GLB: the header's lengths fit the file of `size` bytes (assimp allocates what a
/// corrupt length says, up to 4 GB). (precheck_glb.cpp)
void check_glb(const std::string& path, std::uintmax_t size);

/// The unit a COLLADA file declares in its <asset>: <unit name=".." meter="..">.
struct ColladaUnit {
  double metres{1.0};         ///< metres per file unit; 1 when absent or invalid
  std::string name{"meter"};  ///< as the file spells it
};

/// COLLADA: every index list (<p>, <vcount>, <v>, <h>) holds only whole numbers
/// and white space (assimp loops forever otherwise). Returns the declared unit.
/// A file that is not well-formed XML is left to assimp. (precheck_collada.cpp)
ColladaUnit check_collada(const std::string& path);

/// The unit a COLLADA file declares, without checking it. (precheck_collada.cpp)
ColladaUnit read_collada_unit(const std::string& path);

/// 3MF: every zip entry inflates and passes its CRC check, _rels/.rels is
/// well-formed XML, and the 3D model part it names (found as assimp finds it) is
/// there and not empty (assimp aborts otherwise). Returns the model's unit
/// attribute in lower case ("millimeter" when absent, per the specification).
/// (precheck_3mf.cpp)
std::string check_3mf(const std::string& path);

/// What the checks found that loading needs later.
struct Precheck {
  std::uintmax_t size{0};                   ///< of the file [bytes]
  std::string ext;                          ///< the extension, lower case, without the dot
  std::string stl_warning;                  ///< from check_stl, "" if none
  std::optional<ColladaUnit> collada;       ///< for a checked COLLADA file
  std::optional<std::string> threemf_unit;  ///< for a 3MF package
};

/// Runs check_file, then the check for the file's extension. (prechecks.cpp)
Precheck run_prechecks(const std::string& path, std::size_t max_triangles);

}  // namespace grasp::mesh_detail
