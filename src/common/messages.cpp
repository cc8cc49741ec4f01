#include "grasp/common/messages.hpp"

#include <map>

namespace grasp {

bool is_minor_library_message(const std::string& w) {
  if (w.find("assimp:") == std::string::npos) return false;
  for (const char* minor : {"material", "Material", "texture", "Texture", ".mtl"})
    if (w.find(minor) != std::string::npos) return true;
  return false;
}

std::vector<std::string> condense_warnings(const std::vector<std::string>& warnings,
                                           bool with_minor) {
  std::vector<std::string> order;
  std::map<std::string, int> count;
  for (const std::string& w : warnings) {
    if (!with_minor && is_minor_library_message(w)) continue;
    if (count[w]++ == 0) order.push_back(w);
  }
  for (std::string& w : order)
    if (count[w] > 1) w += " (" + std::to_string(count[w]) + " times)";
  return order;
}

}  // namespace grasp
