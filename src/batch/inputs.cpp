#include "grasp/batch/inputs.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "grasp/io/json_io.hpp"

namespace grasp {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_mesh_file(const fs::directory_entry& entry) {
  std::error_code ec;
  const auto& ext = mesh_extensions();
  return entry.is_regular_file(ec) &&
         std::find(ext.begin(), ext.end(), lower_extension(entry.path())) != ext.end();
}

// Adds the mesh files under `folder`; unreadable subfolders are skipped.
void add_folder(const std::string& folder, std::set<std::string>* out) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(
           folder, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (is_mesh_file(*it)) out->insert(it->path().lexically_normal().string());
  }
}

}  // namespace

const std::vector<std::string>& mesh_extensions() {
  static const std::vector<std::string> kExt = {"obj", "stl", "ply", "off", "gltf", "glb",
                                                "dae", "3mf", "fbx", "3ds", "x3d",  "amf"};
  return kExt;
}

std::vector<std::string> collect_meshes(const std::vector<std::string>& inputs) {
  std::set<std::string> out;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec))
      add_folder(in, &out);
    else if (fs::exists(in, ec) || !fs::path(in).extension().empty())
      // A missing file is kept: its record says why it could not be read, and the
      // rest of the dataset is planned.
      out.insert(fs::path(in).lexically_normal().string());
    else
      throw std::invalid_argument(in + ": no such file or folder");
  }
  return {out.begin(), out.end()};
}

std::vector<std::string> read_list_file(const std::string& path) {
  std::istringstream in(read_text_file(path));
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
    while (!line.empty() && blank(line.back())) line.pop_back();
    std::size_t start = 0;
    while (start < line.size() && blank(line[start])) ++start;
    line.erase(0, start);
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line);
  }
  return out;
}

}  // namespace grasp
