// OFF before assimp reads it: assimp 5.2's reader aborts or invents data when the
// counts do not match the lines, and drops faces of more than 9 vertices. See
// prechecks.hpp.

#include <cstdint>
#include <sstream>
#include <string>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

class OffChecker {
 public:
  explicit OffChecker(const std::string& path) : path_(path), r_(path, 0) {}

  void check() {
    if (!counts()) return;
    std::uint64_t v = 0;
    while (v < nv_ && r_.line(&line_)) {
      if (!trim(line_).empty()) ++v;
    }
    if (v < nv_)
      refuse(path_, "truncated OFF: the header declares " + count_str(nv_) +
                        " vertices, the file has " + count_str(v) +
                        " vertex lines; re-export or re-download it");
    std::uint64_t f = 0;
    while (f < nf_ && r_.line(&line_)) {
      if (face(f)) ++f;
    }
    if (f < nf_)
      refuse(path_, "truncated OFF: the header declares " + count_str(nf_) +
                        " faces, the file has " + count_str(f) + "; re-export or re-download it");
  }

 private:
  /// The next token, skipping # comments as assimp's header parser does.
  bool next_token() {
    while (r_.token(&tok_)) {
      if (tok_[0] != '#') return true;
      r_.line(&line_);
    }
    return false;
  }

  /// Reads the optional OFF keyword and the counts; false for a file left to
  /// assimp (empty, or nOFF).
  bool counts() {
    if (!next_token()) return false;
    if (tok_.find("OFF") != std::string::npos) {
      if (tok_.find('n') != std::string::npos) return false;  // nOFF: leave it to assimp
      if (!next_token()) refuse(path_, "truncated OFF: no vertex and face counts after 'OFF'");
    }  // else no OFF keyword (allowed): tok_ is already the vertex count.
    std::uint64_t ne = 0;
    if (!parse_u64(tok_, &nv_) || !next_token() || !parse_u64(tok_, &nf_) || !next_token() ||
        !parse_u64(tok_, &ne))
      refuse(path_,
             "malformed OFF: it does not start with 'OFF' and the counts 'vertices faces "
             "edges'" +
                 content_hint(path_, "off") + "; re-export or re-download the file");
    r_.line(&line_);  // the rest of the counts line
    return true;
  }

  /// Checks the face line line_ (number f, from 0); false for a blank or comment line.
  bool face(std::uint64_t f) const {
    std::istringstream ls(line_);
    std::string first;
    if (!(ls >> first) || first[0] == '#') return false;
    std::uint64_t k = 0;
    if (!parse_u64(first, &k))
      refuse(path_, "malformed OFF: face " + count_str(f + 1) + " starts with '" + first +
                        "', not its vertex count");
    if (k < 1 || k > 9)
      refuse(path_, "OFF face " + count_str(f + 1) + " has " + count_str(k) +
                        " vertices; assimp's OFF reader takes 1 to 9; triangulate the mesh "
                        "or convert it to PLY or OBJ");
    for (std::uint64_t i = 0; i < k; ++i) {
      std::string t;
      std::uint64_t idx = 0;
      if (!(ls >> t))
        refuse(path_, "truncated OFF: face " + count_str(f + 1) + " lists fewer than its " +
                          count_str(k) + " vertices; re-export or re-download the file");
      if (!parse_u64(t, &idx) || idx >= nv_)
        refuse(path_, "malformed OFF: face " + count_str(f + 1) + " has vertex index '" + t +
                          "', not one of 0.." + count_str(nv_ > 0 ? nv_ - 1 : 0));
    }
    return true;
  }

  const std::string& path_;
  Reader r_;
  std::string tok_, line_;
  std::uint64_t nv_{0}, nf_{0};
};

}  // namespace

void check_off(const std::string& path) { OffChecker(path).check(); }

}  // namespace grasp::mesh_detail
