// PLY before assimp reads it: assimp 5.2's reader crashes on truncated binary
// data, repeats garbage faces on truncated ASCII data and loops forever on a
// header without end_header. So the header is parsed here and the body walked as
// it declares. See prechecks.hpp.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

constexpr std::size_t kHeaderLimit = 1 << 16;  // [bytes] searched for end_header

struct Property {
  int size{0};       // scalar size, or the list's count size [bytes]
  int item_size{0};  // list item size [bytes]; 0 for a scalar
  bool count_signed{false};
};

struct Element {
  std::string name;
  std::uint64_t count{0};
  std::vector<Property> props;
};

struct Header {
  std::string format;  // ascii, binary_little_endian or binary_big_endian
  std::vector<Element> elements;
  std::size_t body{0};  // offset of the first data byte
};

[[noreturn]] void bad_header(const std::string& path, const std::string& what) {
  refuse(path, "malformed PLY header: " + what + "; re-export or re-download the file");
}

/// The size of a PLY scalar type [bytes], negative for a floating-point type, 0
/// for an unknown one.
int type_size(const std::string& t, bool* is_signed) {
  *is_signed = !(!t.empty() && t[0] == 'u');
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
  if (t == "int" || t == "int32" || t == "uint" || t == "uint32") return 4;
  if (t == "float" || t == "float32") return -4;
  if (t == "double" || t == "float64") return -8;
  return 0;
}

/// The offset of "end_header" at the start of a line of `head`, and of the body
/// after its line.
std::size_t find_body(const std::string& path, const std::string& head, std::size_t* eh_out) {
  std::size_t eh = std::string::npos;
  for (std::size_t p = head.find("end_header"); p != std::string::npos;
       p = head.find("end_header", p + 1))
    if (p > 0 && head[p - 1] == '\n') {
      eh = p;
      break;
    }
  if (eh == std::string::npos)
    bad_header(path, "no end_header line in its first 64 kB (truncated?)");
  std::size_t body = eh + 10;
  while (body < head.size() && (head[body] == ' ' || head[body] == '\t' || head[body] == '\r'))
    ++body;
  if (body >= head.size()) refuse(path, "truncated PLY: the file ends after its header");
  if (head[body] != '\n') bad_header(path, "end_header is not alone on its line");
  *eh_out = eh;
  return body + 1;
}

Property parse_property(const std::string& path, std::istringstream& ls, const std::string& ln) {
  std::string t;
  ls >> t;
  Property p;
  bool sgn = false;
  if (t == "list") {
    std::string ct, it;
    ls >> ct >> it;
    p.size = type_size(ct, &p.count_signed);
    const int is = type_size(it, &sgn);
    if (p.size <= 0 || is == 0) bad_header(path, "the list property '" + trim(ln) + "'");
    p.item_size = std::abs(is);
  } else {
    p.size = std::abs(type_size(t, &sgn));
    if (p.size == 0) bad_header(path, "the property '" + trim(ln) + "' has an unknown type");
  }
  return p;
}

Header parse_header(const std::string& path, const std::string& head) {
  Header h;
  std::size_t eh = 0;
  h.body = find_body(path, head, &eh);
  std::istringstream hs(head.substr(0, eh));
  std::string ln;
  std::getline(hs, ln);  // "ply"
  while (std::getline(hs, ln)) {
    std::istringstream ls(ln);
    std::string kw;
    if (!(ls >> kw) || kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      ls >> h.format;
    } else if (kw == "element") {
      Element e;
      std::string n;
      ls >> e.name >> n;
      if (!parse_u64(n, &e.count))
        bad_header(path, "the element line '" + trim(ln) + "' has no count");
      h.elements.push_back(e);
    } else if (kw == "property") {
      if (h.elements.empty()) bad_header(path, "a property before any element");
      h.elements.back().props.push_back(parse_property(path, ls, ln));
    } else {
      bad_header(path, "the line '" + trim(ln).substr(0, 60) + "'");
    }
  }
  if (h.format != "ascii" && h.format != "binary_big_endian" && h.format != "binary_little_endian")
    bad_header(path,
               "the format '" + h.format + "' (ascii, binary_little_endian or binary_big_endian)");
  return h;
}

/// Walks the body, element by element, as the header declares it.
class BodyWalker {
 public:
  BodyWalker(const std::string& path, const Header& h)
      : path_(path),
        ascii_(h.format == "ascii"),
        big_(h.format == "binary_big_endian"),
        r_(path, h.body) {}

  void walk(const Element& e) {
    bool all_scalar = true;
    std::uint64_t row = 0;  // [bytes]
    for (const Property& p : e.props) {
      all_scalar = all_scalar && p.item_size == 0;
      row += static_cast<std::uint64_t>(p.size);
    }
    if (!ascii_ && all_scalar) {
      if (row > 0 && e.count > (UINT64_MAX / row)) truncated(e, 0);
      if (!r_.skip(row * e.count)) truncated(e, 0);  // (the exact item is not needed)
      return;
    }
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const Property& p : e.props) {
        if (ascii_)
          ascii_property(e, i, p);
        else
          binary_property(e, i, p);
      }
  }

 private:
  [[noreturn]] void truncated(const Element& e, std::uint64_t i) const {
    refuse(path_, "truncated or malformed PLY: the header declares " + count_str(e.count) + " '" +
                      e.name + "' elements, the data ends in number " + count_str(i + 1) +
                      "; re-export or re-download the file");
  }

  void number(const Element& e, std::uint64_t i) const {
    if (!is_number(tok_))
      refuse(path_, "malformed PLY: '" + tok_.substr(0, 40) + "' in '" + e.name + "' number " +
                        count_str(i + 1) + " is not a number; re-export the file");
  }

  void ascii_property(const Element& e, std::uint64_t i, const Property& p) {
    if (!r_.token(&tok_)) truncated(e, i);
    if (p.item_size == 0) {
      number(e, i);
      return;
    }
    std::uint64_t n = 0;
    if (!parse_u64(tok_, &n))
      refuse(path_, "malformed PLY: a list length in '" + e.name + "' number " + count_str(i + 1) +
                        " is '" + tok_.substr(0, 40) + "', not a count");
    for (std::uint64_t k = 0; k < n; ++k) {
      if (!r_.token(&tok_)) truncated(e, i);
      number(e, i);
    }
  }

  void binary_property(const Element& e, std::uint64_t i, const Property& p) {
    if (p.item_size == 0) {
      if (!r_.skip(static_cast<std::uint64_t>(p.size))) truncated(e, i);
      return;
    }
    unsigned char b[4] = {0, 0, 0, 0};
    if (!r_.read(b, static_cast<std::size_t>(p.size))) truncated(e, i);
    const std::int64_t n = list_length(b, p);
    if (n < 0)
      refuse(path_, "malformed PLY: a negative list length in '" + e.name + "' number " +
                        count_str(i + 1));
    if (!r_.skip(static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.item_size)))
      truncated(e, i);
  }

  /// The list length in the p.size bytes b, in the file's byte order.
  std::int64_t list_length(unsigned char* b, const Property& p) const {
    if (big_) std::reverse(b, b + p.size);
    if (p.size == 1) return p.count_signed ? static_cast<std::int8_t>(b[0]) : b[0];
    if (p.size == 2) {
      const std::uint16_t u = static_cast<std::uint16_t>(b[0] | (b[1] << 8));
      return p.count_signed ? static_cast<std::int16_t>(u) : u;
    }
    const std::uint32_t u = static_cast<std::uint32_t>(b[0]) | (std::uint32_t{b[1]} << 8) |
                            (std::uint32_t{b[2]} << 16) | (std::uint32_t{b[3]} << 24);
    return p.count_signed ? static_cast<std::int32_t>(u) : static_cast<std::int64_t>(u);
  }

  const std::string& path_;
  bool ascii_, big_;
  Reader r_;
  std::string tok_;
};

}  // namespace

void check_ply(const std::string& path) {
  const std::string head = read_head(path, kHeaderLimit);
  if (lower(head.substr(0, 3)) != "ply") return;  // assimp refuses it (magic number)
  const Header h = parse_header(path, head);
  BodyWalker walker(path, h);
  for (const Element& e : h.elements) walker.walk(e);
}

}  // namespace grasp::mesh_detail
