// COLLADA before assimp reads it, with pugixml: assimp 5.2's parser loops
// forever on an index list (<p>, <vcount>, <v>, <h>) holding anything but digits
// and white space; and the <unit> it applies to the root node, which the loader
// undoes. See prechecks.hpp.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include <pugixml.hpp>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

/// Parses the file as assimp 5.2 does (assimp/XmlParser.h: up to the first NUL
/// byte, with every kind of XML node); false if it is not well-formed XML.
bool parse(const std::string& text, pugi::xml_document* doc) {
  return doc->load_string(text.c_str(), pugi::parse_full).status == pugi::status_ok;
}

/// The name without its namespace prefix.
std::string local_name(const char* name) {
  const char* colon = std::strrchr(name, ':');
  return colon == nullptr ? name : colon + 1;
}

bool is_index_list(const pugi::xml_node& n) {
  if (n.type() != pugi::node_element) return false;
  const std::string l = local_name(n.name());
  return l == "p" || l == "vcount" || l == "v" || l == "h";
}

/// The element's first text or CDATA child: what assimp reads as its value
/// (pugi::xml_node::text()).
pugi::xml_node text_node(const pugi::xml_node& el) {
  for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) return c;
  return {};
}

/// The index of the first character of s that is neither a digit nor white
/// space (which assimp's index reader cannot step over), or npos.
std::size_t first_non_index(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int c = static_cast<unsigned char>(s[i]);
    if (!std::isdigit(c) && c != ' ' && c != '\t' && c != '\r' && c != '\n') return i;
  }
  return std::string::npos;
}

/// Refuses the first index list (in document order) that holds something else.
void check_index_lists(const std::string& path, const std::string& text,
                       const pugi::xml_document& doc) {
  std::size_t at = std::string::npos;
  pugi::xml_node value;
  const pugi::xml_node list = doc.find_node([&](const pugi::xml_node& n) {
    if (!is_index_list(n)) return false;
    value = text_node(n);
    at = value ? first_non_index(value.value()) : std::string::npos;
    return at != std::string::npos;
  });
  if (!list) return;
  const std::string v = value.value();
  const std::ptrdiff_t start = std::max<std::ptrdiff_t>(value.offset_debug(), 0);
  const auto before =
      text.begin() + std::min<std::ptrdiff_t>(start, static_cast<std::ptrdiff_t>(text.size()));
  const std::size_t line =
      1 + static_cast<std::size_t>(
              std::count(text.begin(), before, '\n') +
              std::count(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const int c = static_cast<unsigned char>(v[at]);
  const std::string shown =
      std::isprint(c) ? std::string(1, static_cast<char>(c)) : "byte " + std::to_string(c);
  refuse(path, "malformed COLLADA: the <" + std::string(list.name()) + "> index list on line " +
                   std::to_string(line) + " holds '" + shown +
                   "', not only whole numbers; re-export or re-download the file");
}

/// The unit as assimp reads it: <COLLADA><asset><unit meter=".." name="..">.
ColladaUnit unit_of(const pugi::xml_document& doc) {
  ColladaUnit unit;
  const pugi::xml_node root =
      doc.find_node([](const pugi::xml_node& n) { return std::strcmp(n.name(), "COLLADA") == 0; });
  for (const pugi::xml_node& asset : root.children("asset"))
    for (const pugi::xml_node& u : asset.children("unit")) {
      unit = ColladaUnit{};
      if (const pugi::xml_attribute name = u.attribute("name")) unit.name = name.value();
      const char* m = u.attribute("meter").value();
      char* end = nullptr;
      const double v = std::strtod(m, &end);
      if (end != m && std::isfinite(v) && v > 0) unit.metres = v;
    }
  return unit;
}

}  // namespace

ColladaUnit check_collada(const std::string& path) {
  const std::string text = read_file(path);
  pugi::xml_document doc;
  if (!parse(text, &doc)) return {};  // assimp refuses it
  check_index_lists(path, text, doc);
  return unit_of(doc);
}

ColladaUnit read_collada_unit(const std::string& path) {
  pugi::xml_document doc;
  return parse(read_file(path), &doc) ? unit_of(doc) : ColladaUnit{};
}

}  // namespace grasp::mesh_detail
