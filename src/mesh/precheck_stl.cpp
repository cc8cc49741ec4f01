// STL before assimp reads it: a binary file's facet count is checked against
// --max-triangles before assimp allocates the facets, and an ASCII file's grammar
// is checked, since assimp 5.2 accepts a file cut off inside a facet and leaks
// memory when it gives up on garbage. See prechecks.hpp.

#include <cctype>
#include <cstdint>
#include <string>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

class AsciiStlChecker {
 public:
  explicit AsciiStlChecker(const std::string& path) : path_(path), r_(path, 0) {}

  /// Checks every solid; returns a warning ("" if none).
  std::string check() {
    while (r_.token(&tok_)) {
      if (lower(tok_) != "solid") bad("'" + tok_.substr(0, 40) + "' where 'solid' should be");
      r_.line(&rest_);  // the solid's name
      for (;;) {
        if (!r_.token(&tok_))
          return "the ASCII STL file has no 'endsolid' at its end; it may be "
                 "truncated after facet " +
                 count_str(facets_);
        const std::string kw = lower(tok_);
        if (kw == "endsolid") {
          r_.line(&rest_);
          break;
        }
        if (kw != "facet")
          bad("'" + tok_.substr(0, 40) + "' where 'facet' or 'endsolid' should be");
        facet();
      }
    }
    return "";
  }

 private:
  [[noreturn]] void bad(const std::string& what) const {
    refuse(path_, "malformed ASCII STL: " + what + " (after " + count_str(facets_) +
                      " complete facets); re-export or re-download the file");
  }

  void next(const char* expected) {
    if (!r_.token(&tok_))
      bad(std::string("it ends where '") + expected + "' should be (truncated?)");
    if (lower(tok_) != expected)
      bad("'" + tok_.substr(0, 40) + "' where '" + expected + "' should be");
  }

  void number(const char* what) {
    if (!r_.token(&tok_)) bad(std::string("it ends inside a ") + what + " (truncated?)");
    if (!is_number(tok_)) bad("'" + tok_.substr(0, 40) + "' in a " + what + " is not a number");
  }

  /// The rest of a facet after its keyword "facet".
  void facet() {
    next("normal");
    for (int k = 0; k < 3; ++k) number("facet normal");
    next("outer");
    next("loop");
    int n = 0;
    for (;;) {
      if (!r_.token(&tok_)) bad("it ends inside a facet (truncated?)");
      const std::string v = lower(tok_);
      if (v == "endloop") break;
      if (v != "vertex") bad("'" + tok_.substr(0, 40) + "' where 'vertex' or 'endloop' should be");
      for (int k = 0; k < 3; ++k) number("vertex");
      ++n;
    }
    if (n != 3) bad("a facet with " + std::to_string(n) + " vertices, not 3");
    next("endfacet");
    ++facets_;
  }

  const std::string& path_;
  Reader r_;
  std::string tok_, rest_;
  std::uint64_t facets_{0};
};

}  // namespace

std::string check_stl(const std::string& path, std::uintmax_t size, std::size_t max_triangles) {
  const std::string head = read_head(path, 84);
  if (head.size() == 84) {
    const auto* b = reinterpret_cast<const unsigned char*>(head.data()) + 80;
    const std::uint64_t n = std::uint64_t{b[0]} | (std::uint64_t{b[1]} << 8) |
                            (std::uint64_t{b[2]} << 16) | (std::uint64_t{b[3]} << 24);
    if (84 + 50 * n == size) {
      if (n > max_triangles)
        refuse(path, "has " + count_str(n) + " triangles, more than --max-triangles " +
                         count_str(max_triangles) + "; simplify the mesh or raise --max-triangles");
      return "";
    }
  }
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  if (lower(head.substr(i, 5)) != "solid") return "";  // neither: assimp refuses it
  return AsciiStlChecker(path).check();
}

}  // namespace grasp::mesh_detail
