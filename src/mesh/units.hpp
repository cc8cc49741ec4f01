#pragma once
/// @file
/// The units files declare, which the loader does not apply but warns about
/// (private to src/mesh/; see load_mesh in grasp/mesh/mesh.hpp).

#include <string>

#include "grasp/mesh/mesh.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {

/// Warns (in rep->warnings) when the unit the file declares is not `scale`
/// metres per file unit, naming the --units / --scale to pass; 3MF's unit
/// attribute and COLLADA's <unit> are read, a COLLADA archive's (.zae) is not.
/// @param pre      what the prechecks read (the 3MF unit, a checked COLLADA's unit)
/// @param collada  whether assimp's COLLADA reader read the file
/// @param rep      with `format` set
/// @return the COLLADA unit [m per file unit], which assimp applied at the root
///   node and the loader undoes; 1 for other formats and for .zae.
double check_declared_unit(const std::string& path, const Precheck& pre, bool collada, double scale,
                           LoadReport* rep);

}  // namespace grasp::mesh_detail
