// Dispatching a file to the checks of its format: see prechecks.hpp.

#include "mesh/prechecks.hpp"

#include "mesh/common.hpp"

namespace grasp::mesh_detail {

Precheck run_prechecks(const std::string& path, std::size_t max_triangles) {
  Precheck pre;
  pre.size = check_file(path);
  pre.ext = extension_of(path);
  const std::string& ext = pre.ext;
  if (ext == "stl") pre.stl_warning = check_stl(path, pre.size, max_triangles);
  if (ext == "ply") check_ply(path);
  if (ext == "off") check_off(path);
  if (ext == "glb") check_glb(path, pre.size);
  if ((ext == "dae" || ext == "xml") &&
      lower(read_head(path, 4096)).find("<collada") != std::string::npos)
    pre.collada = check_collada(path);
  if (ext == "3mf") pre.threemf_unit = check_3mf(path);
  return pre;
}

}  // namespace grasp::mesh_detail
