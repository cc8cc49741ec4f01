// Loading meshes with assimp, and writing OBJ / binary STL. The only file that
// includes assimp headers (and zlib's, to check 3MF packages: zlib comes with
// assimp::assimp, whose Debian package links it).

#include "grasp/mesh/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <Eigen/Dense>
#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/Logger.hpp>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <zlib.h>

#include "grasp/io/atomic_file.hpp"

namespace grasp {
namespace {

namespace fs = std::filesystem;
using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": " + what);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string extension_of(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  return lower(e);
}

std::string count_str(std::size_t n) {
  std::string s = std::to_string(n), out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string fmt_double(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// ---------------------------------------------------------------------------
// assimp's log: one process-wide logger that hands each message to the thread
// that is loading (assimp imports on the calling thread). Nothing is printed.

thread_local std::vector<std::string>* t_log = nullptr;

class CollectingLogger final : public Assimp::Logger {
 public:
  CollectingLogger() : Assimp::Logger(Assimp::Logger::NORMAL) {}
  bool attachStream(Assimp::LogStream*, unsigned int) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

 private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* m) override { keep(m); }
  void OnError(const char* m) override { keep(m); }
  static void keep(const char* m) {
    if (t_log != nullptr && m != nullptr) t_log->emplace_back(m);
  }
};

void install_logger() {
  static std::once_flag once;
  std::call_once(once, [] { Assimp::DefaultLogger::set(new CollectingLogger()); });
}

struct LogCapture {
  std::vector<std::string> messages;
  LogCapture() { t_log = &messages; }
  ~LogCapture() { t_log = nullptr; }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
};

// assimp's messages that say nothing a user of a grasp planner needs.
bool is_noise(const std::string& m) {
  static const char* const kNoise[] = {
      "Ignored file of unknown type",        // 3MF: package parts it does not use
      "Ignored file of unsupported type",    // 3MF
      "No material specified for subgroup",  // COLLADA
  };
  for (const char* n : kNoise)
    if (m.find(n) != std::string::npos) return true;
  return false;
}

// assimp's messages that mean the geometry it returned is wrong even though the
// import "succeeded" (it logs them and carries on with clamped or missing data).
bool is_corruption(const std::string& m) {
  const std::string l = lower(m);
  return l.find("index is out of range") != std::string::npos ||
         l.find("in the header is incorrect") != std::string::npos;
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

// ---------------------------------------------------------------------------
// Numbers

/// The double nearest the shortest decimal that reads back as f: float(0.03) ->
/// 0.03. Injective, so welding by exact position is unaffected.
double widen(float f) {
  if (!std::isfinite(f)) return static_cast<double>(f);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  double d = static_cast<double>(f);
  std::from_chars(buf, r.ptr, d);
  return d;
}

Matrix4d to_eigen(const aiMatrix4x4& m) {
  Matrix4d t;
  t << widen(m.a1), widen(m.a2), widen(m.a3), widen(m.a4),  //
      widen(m.b1), widen(m.b2), widen(m.b3), widen(m.b4),   //
      widen(m.c1), widen(m.c2), widen(m.c3), widen(m.c4),   //
      widen(m.d1), widen(m.d2), widen(m.d3), widen(m.d4);
  return t;
}

// ---------------------------------------------------------------------------
// Checks before assimp sees the file: the file system, and the structure of the
// formats whose assimp readers crash or invent data on truncated input.

/// Reads up to n bytes from the start of the file.
std::string read_head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(&s[0], static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return s;
}

/// A hint for a file that is not what its extension says: binary data in a text
/// format, or an HTML page (a failed download) or other XML.
std::string content_hint(const std::string& path, const std::string& ext) {
  const std::string head = read_head(path, 4096);
  const std::string dot_ext = ext.empty() ? std::string("mesh") : "." + ext;
  const bool text_format =
      ext == "obj" || ext == "off" || ext == "dae" || ext == "gltf";
  if (text_format && head.find('\0') != std::string::npos)
    return "; it holds binary data, so it is probably not a " + dot_ext + " file";
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  const std::string start = lower(head.substr(i, 200));
  if (start.rfind("<!doctype html", 0) == 0 || start.rfind("<html", 0) == 0)
    return "; it is an HTML page (a failed download?), not a " + dot_ext + " file";
  if (ext != "dae" && ext != "xml" && ext != "x3d" && start.rfind("<", 0) == 0)
    return "; it starts like XML or HTML, not a " + dot_ext + " file";
  return "";
}

std::uintmax_t check_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    refuse(path, "cannot access the file: " + ec.message() + "; check the path and permissions");
  if (!fs::exists(st)) {
    std::string where;
    if (fs::path(path).is_relative()) {
      std::error_code ec2;
      const fs::path cwd = fs::current_path(ec2);
      if (!ec2) where = " (relative to the working directory " + cwd.string() + ")";
    }
    refuse(path, "no such file" + where + "; check the path");
  }
  if (fs::is_directory(st))
    refuse(path,
           "is a directory, not a mesh file; give the path of a file in it (e.g. an "
           ".obj or .stl)");
  if (!fs::is_regular_file(st))
    refuse(path, "is not a regular file (a device, socket or pipe); give a mesh file");
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      const int err = errno;
      refuse(path, std::string("cannot open the file: ") +
                       (err != 0 ? std::strerror(err) : "unknown error") +
                       "; check its permissions");
    }
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) refuse(path, "cannot read the file's size: " + ec.message());
  if (size == 0) refuse(path, "the file is empty (0 bytes); re-export or re-download the mesh");
  if (size <= 4096) {
    const std::string head = read_head(path, static_cast<std::size_t>(size));
    if (std::all_of(head.begin(), head.end(),
                    [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }))
      refuse(path, "the file holds only white space (" + std::to_string(size) +
                       " bytes), no mesh; re-export or re-download it");
  }
  return size;
}

/// Buffered sequential reading of a whole file.
class Reader {
 public:
  Reader(const std::string& path, std::uint64_t start)
      : in_(path, std::ios::binary), buf_(1 << 20) {
    in_.seekg(static_cast<std::streamoff>(start));
  }
  /// The next byte, or -1 at the end.
  int get() {
    if (pos_ == end_ && !fill()) return -1;
    return static_cast<unsigned char>(buf_[pos_++]);
  }
  int peek() {
    if (pos_ == end_ && !fill()) return -1;
    return static_cast<unsigned char>(buf_[pos_]);
  }
  /// Skips n bytes; false if the file ends first.
  bool skip(std::uint64_t n) {
    while (n > 0) {
      if (pos_ == end_ && !fill()) return false;
      const std::uint64_t k = std::min<std::uint64_t>(n, end_ - pos_);
      pos_ += static_cast<std::size_t>(k);
      n -= k;
    }
    return true;
  }
  bool read(unsigned char* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const int c = get();
      if (c < 0) return false;
      out[i] = static_cast<unsigned char>(c);
    }
    return true;
  }
  /// The next white-space separated token into tok; false at the end.
  bool token(std::string* tok) {
    tok->clear();
    int c;
    while ((c = get()) >= 0 && std::isspace(c)) {
    }
    if (c < 0) return false;
    do tok->push_back(static_cast<char>(c));
    while ((c = peek()) >= 0 && !std::isspace(c) && (get(), true));
    return true;
  }
  /// The rest of the current line (without the line break); false at the end.
  bool line(std::string* out) {
    out->clear();
    int c = get();
    if (c < 0) return false;
    while (c >= 0 && c != '\n') {
      if (c != '\r') out->push_back(static_cast<char>(c));
      c = get();
    }
    return true;
  }

 private:
  bool fill() {
    in_.read(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    end_ = static_cast<std::size_t>(std::max<std::streamsize>(in_.gcount(), 0));
    pos_ = 0;
    return end_ > 0;
  }
  std::ifstream in_;
  std::vector<char> buf_;
  std::size_t pos_{0}, end_{0};
};

bool parse_u64(const std::string& s, std::uint64_t* out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// PLY: assimp's reader crashes on truncated binary data and repeats garbage
/// faces on truncated ASCII data, so walk the body as the header declares it.
void check_ply(const std::string& path) {
  const std::string head = read_head(path, 1 << 16);
  if (lower(head.substr(0, 3)) != "ply") return;  // assimp refuses it (magic number)
  auto bad_header = [&](const std::string& what) {
    refuse(path, "malformed PLY header: " + what + "; re-export or re-download the file");
  };
  // assimp 5.2 loops forever on a header without end_header: find it here.
  std::size_t eh = std::string::npos;
  for (std::size_t p = head.find("end_header"); p != std::string::npos;
       p = head.find("end_header", p + 1))
    if (p > 0 && head[p - 1] == '\n') {
      eh = p;
      break;
    }
  if (eh == std::string::npos) bad_header("no end_header line in its first 64 kB (truncated?)");
  std::size_t body = eh + 10;
  while (body < head.size() && (head[body] == ' ' || head[body] == '\t' || head[body] == '\r'))
    ++body;
  if (body >= head.size()) refuse(path, "truncated PLY: the file ends after its header");
  if (head[body] != '\n') bad_header("end_header is not alone on its line");
  ++body;
  struct Property {
    int size{0};       // scalar size, or the list's count size
    int item_size{0};  // list item size; 0 for a scalar
    bool count_signed{false};
  };
  struct Element {
    std::string name;
    std::uint64_t count{0};
    std::vector<Property> props;
  };
  auto type_size = [](const std::string& t, bool* is_signed) -> int {
    *is_signed = !(!t.empty() && t[0] == 'u');
    if (t == "char" || t == "int8" || t == "uchar" || t == "uint8") return 1;
    if (t == "short" || t == "int16" || t == "ushort" || t == "uint16") return 2;
    if (t == "int" || t == "int32" || t == "uint" || t == "uint32") return 4;
    if (t == "float" || t == "float32") return -4;  // negative: not an integer type
    if (t == "double" || t == "float64") return -8;
    return 0;
  };
  std::istringstream hs(head.substr(0, eh));
  std::string ln, format;
  std::vector<Element> elements;
  std::getline(hs, ln);  // "ply"
  while (std::getline(hs, ln)) {
    std::istringstream ls(ln);
    std::string kw;
    if (!(ls >> kw) || kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      ls >> format;
    } else if (kw == "element") {
      Element e;
      std::string n;
      ls >> e.name >> n;
      if (!parse_u64(n, &e.count)) bad_header("the element line '" + trim(ln) + "' has no count");
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) bad_header("a property before any element");
      std::string t;
      ls >> t;
      Property p;
      bool sgn = false;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it;
        p.size = type_size(ct, &p.count_signed);
        const int is = type_size(it, &sgn);
        if (p.size <= 0 || is == 0) bad_header("the list property '" + trim(ln) + "'");
        p.item_size = std::abs(is);
      } else {
        p.size = std::abs(type_size(t, &sgn));
        if (p.size == 0) bad_header("the property '" + trim(ln) + "' has an unknown type");
      }
      elements.back().props.push_back(p);
    } else {
      bad_header("the line '" + trim(ln).substr(0, 60) + "'");
    }
  }
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
    bad_header("the format '" + format + "' (ascii, binary_little_endian or binary_big_endian)");
  Reader r(path, body);
  std::string tok;
  auto truncated = [&](const Element& e, std::uint64_t i) {
    refuse(path, "truncated or malformed PLY: the header declares " + count_str(e.count) + " '" +
                     e.name + "' elements, the data ends in number " + count_str(i + 1) +
                     "; re-export or re-download the file");
  };
  auto number = [&](const Element& e, std::uint64_t i) {
    double d = 0;
    const char* end = tok.data() + tok.size();
    const auto res = std::from_chars(tok.data() + (tok[0] == '+' ? 1 : 0), end, d);
    if (res.ec == std::errc::invalid_argument || res.ptr != end)
      refuse(path, "malformed PLY: '" + tok.substr(0, 40) + "' in '" + e.name + "' number " +
                       count_str(i + 1) + " is not a number; re-export the file");
  };
  for (const Element& e : elements) {
    bool all_scalar = true;
    std::uint64_t row = 0;
    for (const Property& p : e.props) {
      all_scalar = all_scalar && p.item_size == 0;
      row += static_cast<std::uint64_t>(p.size);
    }
    if (!ascii && all_scalar) {
      if (row > 0 && e.count > (UINT64_MAX / row)) truncated(e, 0);
      if (!r.skip(row * e.count)) truncated(e, 0);  // (the exact item is not needed)
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.props) {
        if (ascii) {
          if (!r.token(&tok)) truncated(e, i);
          if (p.item_size == 0) {
            number(e, i);
            continue;
          }
          std::uint64_t n = 0;
          if (!parse_u64(tok, &n))
            refuse(path, "malformed PLY: a list length in '" + e.name + "' number " +
                             count_str(i + 1) + " is '" + tok.substr(0, 40) + "', not a count");
          for (std::uint64_t k = 0; k < n; ++k) {
            if (!r.token(&tok)) truncated(e, i);
            number(e, i);
          }
        } else if (p.item_size == 0) {
          if (!r.skip(static_cast<std::uint64_t>(p.size))) truncated(e, i);
        } else {
          unsigned char b[4] = {0, 0, 0, 0};
          if (!r.read(b, static_cast<std::size_t>(p.size))) truncated(e, i);
          if (big) std::reverse(b, b + p.size);
          std::int64_t n = 0;
          if (p.size == 1)
            n = p.count_signed ? static_cast<std::int8_t>(b[0]) : b[0];
          else if (p.size == 2) {
            const std::uint16_t u = static_cast<std::uint16_t>(b[0] | (b[1] << 8));
            n = p.count_signed ? static_cast<std::int16_t>(u) : u;
          } else {
            const std::uint32_t u = static_cast<std::uint32_t>(b[0]) | (std::uint32_t{b[1]} << 8) |
                                    (std::uint32_t{b[2]} << 16) | (std::uint32_t{b[3]} << 24);
            n = p.count_signed ? static_cast<std::int32_t>(u) : static_cast<std::int64_t>(u);
          }
          if (n < 0)
            refuse(path, "malformed PLY: a negative list length in '" + e.name + "' number " +
                             count_str(i + 1));
          if (!r.skip(static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.item_size)))
            truncated(e, i);
        }
      }
    }
  }
}

/// OFF: assimp's reader aborts or invents data when the counts do not match the
/// lines, and drops faces of more than 9 vertices; check the lines first.
void check_off(const std::string& path) {
  Reader r(path, 0);
  std::string tok, line;
  auto next_token = [&]() {  // skipping # comments, as assimp's header parser does
    while (r.token(&tok)) {
      if (tok[0] != '#') return true;
      r.line(&line);
    }
    return false;
  };
  if (!next_token()) return;
  if (tok.find("OFF") == std::string::npos) {
    // No OFF keyword (allowed): tok is already the vertex count.
  } else {
    if (tok.find('n') != std::string::npos) return;  // nOFF: leave it to assimp
    if (!next_token()) refuse(path, "truncated OFF: no vertex and face counts after 'OFF'");
  }
  std::uint64_t nv = 0, nf = 0, ne = 0;
  const std::string nv_tok = tok;
  if (!parse_u64(nv_tok, &nv) || !next_token() || !parse_u64(tok, &nf) || !next_token() ||
      !parse_u64(tok, &ne))
    refuse(path,
           "malformed OFF: it does not start with 'OFF' and the counts 'vertices faces "
           "edges'" +
               content_hint(path, "off") + "; re-export or re-download the file");
  r.line(&line);  // the rest of the counts line
  std::uint64_t v = 0, f = 0;
  while (v < nv && r.line(&line)) {
    if (!trim(line).empty()) ++v;
  }
  if (v < nv)
    refuse(path, "truncated OFF: the header declares " + count_str(nv) +
                     " vertices, the file has " + count_str(v) +
                     " vertex lines; re-export or re-download it");
  while (f < nf && r.line(&line)) {
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first) || first[0] == '#') continue;
    std::uint64_t k = 0;
    if (!parse_u64(first, &k))
      refuse(path, "malformed OFF: face " + count_str(f + 1) + " starts with '" + first +
                       "', not its vertex count");
    if (k < 1 || k > 9)
      refuse(path, "OFF face " + count_str(f + 1) + " has " + count_str(k) +
                       " vertices; assimp's OFF reader takes 1 to 9; triangulate the mesh "
                       "or convert it to PLY or OBJ");
    for (std::uint64_t i = 0; i < k; ++i) {
      std::string t;
      std::uint64_t idx = 0;
      if (!(ls >> t))
        refuse(path, "truncated OFF: face " + count_str(f + 1) + " lists fewer than its " +
                         count_str(k) + " vertices; re-export or re-download the file");
      if (!parse_u64(t, &idx) || idx >= nv)
        refuse(path, "malformed OFF: face " + count_str(f + 1) + " has vertex index '" + t +
                         "', not one of 0.." + count_str(nv > 0 ? nv - 1 : 0));
    }
    ++f;
  }
  if (f < nf)
    refuse(path, "truncated OFF: the header declares " + count_str(nf) + " faces, the file has " +
                     count_str(f) + "; re-export or re-download it");
}

/// STL: binary when the size matches the facet count in the header (as assimp
/// decides), so a huge file is refused before assimp reads it; otherwise ASCII,
/// checked by check_ascii_stl. Returns a warning (empty if none).
std::string check_stl(const std::string& path, std::uintmax_t size, std::size_t max_triangles);

/// ASCII STL: assimp 5.2 accepts a file cut off inside a facet, and leaks memory
/// when it gives up on garbage, so check the grammar first. Returns a warning
/// (empty if none).
std::string check_ascii_stl(const std::string& path) {
  Reader r(path, 0);
  std::string tok, rest;
  std::uint64_t facets = 0;
  auto bad = [&](const std::string& what) {
    refuse(path, "malformed ASCII STL: " + what + " (after " + count_str(facets) +
                     " complete facets); re-export or re-download the file");
  };
  auto next = [&](const char* expected) {
    if (!r.token(&tok)) bad(std::string("it ends where '") + expected + "' should be (truncated?)");
    if (lower(tok) != expected)
      bad("'" + tok.substr(0, 40) + "' where '" + expected + "' should be");
  };
  auto number = [&](const char* what) {
    if (!r.token(&tok)) bad(std::string("it ends inside a ") + what + " (truncated?)");
    double d = 0;
    const char* end = tok.data() + tok.size();
    const auto res = std::from_chars(tok.data() + (tok[0] == '+' ? 1 : 0), end, d);
    if (res.ec == std::errc::invalid_argument || res.ptr != end)
      bad("'" + tok.substr(0, 40) + "' in a " + what + " is not a number");
  };
  bool ended = false;
  while (r.token(&tok)) {
    if (lower(tok) != "solid") bad("'" + tok.substr(0, 40) + "' where 'solid' should be");
    r.line(&rest);  // the solid's name
    ended = false;
    while (!ended) {
      if (!r.token(&tok))
        return "the ASCII STL file has no 'endsolid' at its end; it may be "
               "truncated after facet " +
               count_str(facets);
      const std::string kw = lower(tok);
      if (kw == "endsolid") {
        r.line(&rest);
        ended = true;
      } else if (kw == "facet") {
        next("normal");
        for (int k = 0; k < 3; ++k) number("facet normal");
        next("outer");
        next("loop");
        int n = 0;
        for (;;) {
          if (!r.token(&tok)) bad("it ends inside a facet (truncated?)");
          const std::string v = lower(tok);
          if (v == "endloop") break;
          if (v != "vertex")
            bad("'" + tok.substr(0, 40) + "' where 'vertex' or 'endloop' should be");
          for (int k = 0; k < 3; ++k) number("vertex");
          ++n;
        }
        if (n != 3) bad("a facet with " + std::to_string(n) + " vertices, not 3");
        next("endfacet");
        ++facets;
      } else {
        bad("'" + tok.substr(0, 40) + "' where 'facet' or 'endsolid' should be");
      }
    }
  }
  return "";
}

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
  return check_ascii_stl(path);
}

/// GLB: the header's lengths must fit the file (assimp 5.2 allocates what a
/// corrupt length says, up to 4 GB, before it fails).
void check_glb(const std::string& path, std::uintmax_t size) {
  const std::string h = read_head(path, 20);
  if (h.size() < 12 || h.compare(0, 4, "glTF") != 0) return;  // assimp refuses it
  auto u32 = [&](std::size_t o) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(h[o])) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(h[o + 1])) << 8) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(h[o + 2])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(h[o + 3])) << 24);
  };
  const std::uint32_t version = u32(4), length = u32(8);
  if (version != 2) return;  // glTF 1 binary: left to assimp
  if (length > size)
    refuse(path, "truncated GLB: its header says " + count_str(length) + " bytes, the file has " +
                     count_str(size) + "; re-export or re-download it");
  if (h.size() < 20) refuse(path, "truncated GLB: no JSON chunk after the header");
  const std::uint64_t json = u32(12);
  if (20 + json > length)
    refuse(path, "malformed GLB: its JSON chunk (" + count_str(json) +
                     " bytes) runs past the file's length; re-export or re-download it");
}

/// COLLADA: the <unit meter="..."> of the file's <asset>, which assimp applies to
/// the root node (this loader undoes it); 1 when absent.
/// A zip archive (a 3MF package), read far enough to check it: assimp 5.2 (as
/// Debian builds it, with assertions on) aborts the process on a corrupt or
/// truncated package, so every entry is inflated and its CRC checked first.
class Zip {
 public:
  struct Entry {
    std::string name;
    std::uint32_t method{0}, crc{0}, csize{0}, usize{0}, local{0};
  };

  Zip(const std::string& path, std::uintmax_t size) : path_(path), in_(path, std::ios::binary) {
    // The end of central directory record, within the last 64 kB + 22 bytes.
    const std::uint64_t tail_n = std::min<std::uint64_t>(size, 65557);
    const std::string tail = read_at(size - tail_n, static_cast<std::size_t>(tail_n));
    std::size_t eocd = std::string::npos;
    for (std::size_t i = tail.size() >= 22 ? tail.size() - 21 : 0; i-- > 0;)
      if (tail.compare(i, 4, "PK\x05\x06") == 0) {
        eocd = i;
        break;
      }
    if (eocd == std::string::npos)
      bad("no zip directory at its end (truncated, or not a zip file)" + content_hint(path, "3mf"));
    const std::uint32_t entries = u16(tail, eocd + 10), cd_size = u32(tail, eocd + 12),
                        cd_off = u32(tail, eocd + 16);
    if (entries == 0xFFFF || cd_off == 0xFFFFFFFFu) {
      zip64_ = true;  // leave ZIP64 to assimp
      return;
    }
    if (std::uint64_t{cd_off} + cd_size > size) bad("its zip directory points past the end");
    const std::string cd = read_at(cd_off, cd_size);
    std::size_t p = 0;
    for (std::uint32_t i = 0; i < entries; ++i) {
      if (p + 46 > cd.size() || cd.compare(p, 4, "PK\x01\x02") != 0)
        bad("its zip directory is damaged");
      Entry e;
      e.method = u16(cd, p + 10);
      e.crc = u32(cd, p + 16);
      e.csize = u32(cd, p + 20);
      e.usize = u32(cd, p + 24);
      const std::uint32_t nlen = u16(cd, p + 28), xlen = u16(cd, p + 30), clen = u16(cd, p + 32);
      e.local = u32(cd, p + 42);
      if (p + 46 + nlen > cd.size()) bad("its zip directory is damaged");
      e.name = cd.substr(p + 46, nlen);
      entries_.push_back(e);
      p += 46 + nlen + xlen + clen;
    }
  }
  bool zip64() const { return zip64_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* find(const std::string& name, bool exact = false) const {
    const std::string l = lower(name);
    for (const Entry& e : entries_)
      if (exact ? e.name == name : lower(e.name) == l) return &e;
    return nullptr;
  }

  /// The entry's bytes (up to `limit` of them; all, with the CRC checked, when
  /// limit is 0). Refuses a damaged entry.
  std::string extract(const Entry& e, std::size_t limit = 0) {
    const std::string lh = read_at(e.local, 30);
    if (lh.size() < 30 || lh.compare(0, 4, "PK\x03\x04") != 0)
      bad("the zip entry '" + e.name + "' is damaged");
    // The local header must agree with the directory (minizip, in assimp, reads
    // the local one): the name, and the sizes and CRC unless a data descriptor
    // follows the data (flag bit 3).
    const std::uint32_t nlen = u16(lh, 26);
    if (read_at(std::uint64_t{e.local} + 30, nlen) != e.name ||
        (!(u16(lh, 6) & 8) &&
         (u32(lh, 14) != e.crc || u32(lh, 18) != e.csize || u32(lh, 22) != e.usize)) ||
        u16(lh, 8) != e.method)
      bad("the zip entry '" + e.name + "' disagrees with the zip directory");
    const std::uint64_t data = std::uint64_t{e.local} + 30 + nlen + u16(lh, 28);
    const bool full = limit == 0;
    std::string out;
    std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, Z_NULL, 0));
    std::uint64_t total = 0;
    auto take = [&](const char* d, std::size_t n) {
      crc = static_cast<std::uint32_t>(
          crc32(crc, reinterpret_cast<const Bytef*>(d), static_cast<uInt>(n)));
      total += n;
      if (!full) out.append(d, std::min(n, limit - out.size()));
    };
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(data));
    std::vector<char> ibuf(1 << 16), obuf(1 << 16);
    std::uint64_t left = e.csize;
    if (e.method == 0) {
      while (left > 0 && (full || out.size() < limit)) {
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, ibuf.size()));
        in_.read(ibuf.data(), static_cast<std::streamsize>(n));
        if (static_cast<std::size_t>(in_.gcount()) != n)
          bad("the zip entry '" + e.name + "' is cut off");
        take(ibuf.data(), n);
        left -= n;
      }
    } else if (e.method == 8) {
      z_stream zs{};
      if (inflateInit2(&zs, -MAX_WBITS) != Z_OK) bad("cannot inflate '" + e.name + "'");
      int rc = Z_OK;
      while (rc != Z_STREAM_END && (full || out.size() < limit)) {
        if (zs.avail_in == 0) {
          if (left == 0) break;
          const std::size_t n =
              static_cast<std::size_t>(std::min<std::uint64_t>(left, ibuf.size()));
          in_.read(ibuf.data(), static_cast<std::streamsize>(n));
          if (static_cast<std::size_t>(in_.gcount()) != n) {
            inflateEnd(&zs);
            bad("the zip entry '" + e.name + "' is cut off");
          }
          left -= n;
          zs.next_in = reinterpret_cast<Bytef*>(ibuf.data());
          zs.avail_in = static_cast<uInt>(n);
        }
        zs.next_out = reinterpret_cast<Bytef*>(obuf.data());
        zs.avail_out = static_cast<uInt>(obuf.size());
        rc = inflate(&zs, Z_NO_FLUSH);
        if (rc != Z_OK && rc != Z_STREAM_END) {
          inflateEnd(&zs);
          bad("the zip entry '" + e.name + "' does not inflate (corrupt data)");
        }
        take(obuf.data(), obuf.size() - zs.avail_out);
      }
      inflateEnd(&zs);
      if (full && rc != Z_STREAM_END) bad("the zip entry '" + e.name + "' is cut off");
    } else {
      bad("the zip entry '" + e.name + "' uses compression method " + std::to_string(e.method) +
          "; re-save the package with deflate");
    }
    if (full && (total != e.usize || crc != e.crc))
      bad("the zip entry '" + e.name + "' fails its CRC check (corrupt data)");
    return out;
  }

 private:
  [[noreturn]] void bad(const std::string& what) const {
    refuse(path_, "corrupt 3MF package: " + what + "; re-export or re-download the file");
  }
  std::string read_at(std::uint64_t off, std::size_t n) {
    std::string s(n, '\0');
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(off));
    in_.read(&s[0], static_cast<std::streamsize>(n));
    s.resize(static_cast<std::size_t>(std::max<std::streamsize>(in_.gcount(), 0)));
    return s;
  }
  static std::uint32_t u16(const std::string& s, std::size_t o) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[o]) |
                                      (static_cast<unsigned char>(s[o + 1]) << 8));
  }
  static std::uint32_t u32(const std::string& s, std::size_t o) {
    return u16(s, o) | (u16(s, o + 2) << 16);
  }
  std::string path_;
  std::ifstream in_;
  std::vector<Entry> entries_;
  bool zip64_{false};
};

/// The value of attribute `key` in the XML tag text `tag` (e.g. `<model unit="mm"`).
std::optional<std::string> xml_attribute(const std::string& tag, const std::string& key) {
  for (std::size_t p = tag.find(key); p != std::string::npos; p = tag.find(key, p + 1)) {
    if (p == 0 || !std::isspace(static_cast<unsigned char>(tag[p - 1]))) continue;
    std::size_t q = p + key.size();
    while (q < tag.size() && std::isspace(static_cast<unsigned char>(tag[q]))) ++q;
    if (q >= tag.size() || tag[q] != '=') continue;
    ++q;
    while (q < tag.size() && std::isspace(static_cast<unsigned char>(tag[q]))) ++q;
    if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) continue;
    const std::size_t e = tag.find(tag[q], q + 1);
    if (e == std::string::npos) return std::nullopt;
    return tag.substr(q + 1, e - q - 1);
  }
  return std::nullopt;
}

/// 3MF: checks the package (see Zip) and returns the model's unit attribute
/// ("millimeter" when absent, per the specification), which assimp ignores;
/// nullopt for a ZIP64 package (left to assimp).
std::optional<std::string> check_3mf(const std::string& path, std::uintmax_t size) {
  Zip zip(path, size);
  if (zip.zip64()) return std::nullopt;
  for (const Zip::Entry& e : zip.entries()) zip.extract(e);  // every CRC
  // The model part the package's relationships name (assimp asserts it exists).
  const Zip::Entry* rels = zip.find("_rels/.rels", /*exact=*/true);
  if (rels == nullptr)
    refuse(path, "not a 3MF package: it has no _rels/.rels naming its 3D model; re-export it");
  const std::string r = zip.extract(*rels, 1 << 20);
  const Zip::Entry* model = nullptr;
  for (std::size_t p = r.find("<Relationship"); p != std::string::npos;
       p = r.find("<Relationship", p + 1)) {
    const std::string tag = r.substr(p, r.find('>', p) - p);
    const auto type = xml_attribute(tag, "Type");
    const auto target = xml_attribute(tag, "Target");
    if (!type || !target || *type != "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel")
      continue;
    std::string t = *target;
    if (!t.empty() && t[0] == '/') t.erase(0, 1);
    model = zip.find(t, /*exact=*/true);
    if (model == nullptr)
      refuse(path, "corrupt 3MF package: its 3D model part '" + *target +
                       "' is missing; re-export or re-download the file");
    break;
  }
  if (model == nullptr)
    refuse(path, "not a 3MF package: its _rels/.rels names no 3D model; re-export it");
  const std::string xml = zip.extract(*model, 1 << 16);
  const std::size_t m = xml.find("<model");
  if (m == std::string::npos)
    refuse(path, "corrupt 3MF package: the model part has no <model> element; re-export it");
  const std::size_t close = xml.find('>', m);
  const auto unit = xml_attribute(
      xml.substr(m, close == std::string::npos ? std::string::npos : close - m), "unit");
  return lower(unit ? *unit : std::string("millimeter"));
}

/// COLLADA: assimp 5.2's parser loops forever on an index list (<p>, <vcount>,
/// <v>, <h>) holding anything but digits and white space, so scan them first.
void check_collada(const std::string& path) {
  Reader r(path, 0);
  std::string name;
  std::uint64_t line = 1;
  for (int c = r.get(); c >= 0; c = r.get()) {
    if (c == '\n') ++line;
    if (c != '<') continue;
    name.clear();
    while ((c = r.peek()) >= 0 && (std::isalnum(c) || c == '_' || c == ':' || c == '-')) {
      name.push_back(static_cast<char>(c));
      r.get();
    }
    const std::size_t colon = name.rfind(':');
    const std::string local = colon == std::string::npos ? name : name.substr(colon + 1);
    if (local != "p" && local != "vcount" && local != "v" && local != "h") continue;
    int prev = 0;
    while ((c = r.get()) >= 0 && c != '>') {  // the attributes
      if (c == '\n') ++line;
      prev = c;
    }
    if (c < 0 || prev == '/') continue;  // the end, or an empty element
    while ((c = r.peek()) >= 0 && c != '<') {
      r.get();
      if (c == '\n') ++line;
      if (!std::isdigit(c) && c != ' ' && c != '\t' && c != '\r' && c != '\n') {
        std::string shown =
            std::isprint(c) ? std::string(1, static_cast<char>(c)) : "byte " + std::to_string(c);
        refuse(path, "malformed COLLADA: the <" + name + "> index list on line " +
                         std::to_string(line) + " holds '" + shown +
                         "', not only whole numbers; re-export or re-download the file");
      }
    }
  }
}

double collada_unit(const std::string& path, std::string* name) {
  const std::string head = read_head(path, 1 << 18);
  const std::size_t a = head.find("<asset");
  if (a == std::string::npos) return 1.0;
  const std::size_t a_end = head.find("</asset>", a);
  const std::size_t u = head.find("<unit", a);
  if (u == std::string::npos || (a_end != std::string::npos && u > a_end)) return 1.0;
  const std::size_t close = head.find('>', u);
  const std::string tag = head.substr(u, close == std::string::npos ? 256 : close - u);
  if (auto n = xml_attribute(tag, "name")) *name = *n;
  const auto m = xml_attribute(tag, "meter");
  if (!m) return 1.0;
  char* end = nullptr;
  const double v = std::strtod(m->c_str(), &end);
  return (end != m->c_str() && std::isfinite(v) && v > 0) ? v : 1.0;
}

std::optional<double> threemf_unit_metres(const std::string& unit) {
  if (unit == "micron") return 1e-6;
  if (unit == "millimeter") return 1e-3;
  if (unit == "centimeter") return 1e-2;
  if (unit == "inch") return 0.0254;
  if (unit == "foot") return 0.3048;
  if (unit == "meter") return 1.0;
  return std::nullopt;
}

bool same_scale(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

std::string unit_hint(double metres) {
  if (same_scale(metres, 1e-3)) return "--units mm (--scale 0.001)";
  if (same_scale(metres, 1e-2)) return "--units cm (--scale 0.01)";
  if (same_scale(metres, 0.0254)) return "--units in (--scale 0.0254)";
  if (same_scale(metres, 1.0)) return "--units m (--scale 1)";
  return "--scale " + fmt_double(metres);
}

// ---------------------------------------------------------------------------
// Welding by exact position: open addressing over the vertex array.

class Welder {
 public:
  explicit Welder(std::vector<Vector3d>* out, std::size_t expected) : out_(out) {
    std::size_t cap = 16;
    while (cap < 2 * expected) cap <<= 1;
    slots_.assign(cap, -1);
  }
  int insert(const Vector3d& p_in) {
    const Vector3d p = p_in + Vector3d::Zero();  // -0.0 -> +0.0: the same position
    if (2 * (out_->size() + 1) > slots_.size()) grow();
    std::size_t i = hash(p) & (slots_.size() - 1);
    while (slots_[i] >= 0) {
      if ((*out_)[static_cast<std::size_t>(slots_[i])] == p) return slots_[i];
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = static_cast<int>(out_->size());
    out_->push_back(p);
    return slots_[i];
  }

 private:
  static std::size_t hash(const Vector3d& p) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < 3; ++k) {
      std::uint64_t b;
      std::memcpy(&b, &p[k], sizeof b);
      h ^= b + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    }
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    h *= 0xC4CEB9FE1A85EC53ull;
    h ^= h >> 33;
    return static_cast<std::size_t>(h);
  }
  void grow() {
    slots_.assign(slots_.size() * 2, -1);
    for (std::size_t v = 0; v < out_->size(); ++v) {
      std::size_t i = hash((*out_)[v]) & (slots_.size() - 1);
      while (slots_[i] >= 0) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = static_cast<int>(v);
    }
  }
  std::vector<Vector3d>* out_;
  std::vector<int> slots_;
};

/// Finds the first vertex of a mesh at exactly the same file position, so each
/// distinct position is widened and transformed once (assimp's STL and OBJ
/// readers repeat a vertex for every face corner).
class SamePosition {
 public:
  explicit SamePosition(const aiVector3D* v) : v_(v), slots_(1024, -1) {}
  /// The first vertex seen at v's position, or v itself (then remembered).
  unsigned first(unsigned v) {
    if (2 * (n_ + 1) > slots_.size()) grow();
    std::size_t i = hash(v) & (slots_.size() - 1);
    while (slots_[i] >= 0) {
      const unsigned u = static_cast<unsigned>(slots_[i]);
      if (std::memcmp(&v_[u], &v_[v], sizeof(aiVector3D)) == 0) return u;
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = static_cast<int>(v);
    ++n_;
    return v;
  }

 private:
  std::size_t hash(unsigned v) const {
    std::uint32_t k[3];
    std::memcpy(k, &v_[v], sizeof k);
    std::uint64_t h = (std::uint64_t{k[0]} * 0x9E3779B97F4A7C15ull) ^
                      (std::uint64_t{k[1]} * 0xC2B2AE3D27D4EB4Full) ^
                      (std::uint64_t{k[2]} * 0x165667B19E3779F9ull);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
  void grow() {
    std::vector<int> old(slots_.size() * 2, -1);
    old.swap(slots_);
    for (int u : old)
      if (u >= 0) {
        std::size_t i = hash(static_cast<unsigned>(u)) & (slots_.size() - 1);
        while (slots_[i] >= 0) i = (i + 1) & (slots_.size() - 1);
        slots_[i] = u;
      }
  }
  const aiVector3D* v_;
  std::vector<int> slots_;
  std::size_t n_{0};
};

struct Instance {
  const aiMesh* mesh;
  unsigned index;      // in the scene's mesh list
  Matrix4d transform;  // mesh -> O, in file units
};

void collect(const aiScene* scene, const aiNode* node, const Matrix4d& parent,
             std::vector<Instance>* out, int depth, const std::string& path) {
  if (depth > 1000) refuse(path, "malformed scene: the node tree is deeper than 1000 levels");
  const Matrix4d t = parent * to_eigen(node->mTransformation);
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const unsigned m = node->mMeshes[i];
    if (m >= scene->mNumMeshes || scene->mMeshes[m] == nullptr)
      refuse(path, "malformed scene: a node refers to mesh " + std::to_string(m) + " of " +
                       std::to_string(scene->mNumMeshes));
    out->push_back({scene->mMeshes[m], m, t});
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    if (node->mChildren[c] != nullptr) collect(scene, node->mChildren[c], t, out, depth + 1, path);
}

std::string mesh_name(const aiMesh* m, std::size_t i) {
  const std::string n = m->mName.C_Str();
  return n.empty() ? "mesh " + std::to_string(i) : "mesh '" + n + "'";
}

}  // namespace

// ---------------------------------------------------------------------------

TriangleMesh load_mesh(const std::string& path, const LoadOptions& options, LoadReport* report) {
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    refuse(path, "the scale " + fmt_double(options.scale) +
                     " is not a positive, finite number of metres per file unit; fix --units "
                     "or --scale");
  const std::uintmax_t size = check_file(path);
  const std::string ext = extension_of(path);
  std::string stl_warning;
  if (ext == "stl") stl_warning = check_stl(path, size, options.max_triangles);
  if (ext == "ply") check_ply(path);
  if (ext == "off") check_off(path);
  if (ext == "glb") check_glb(path, size);
  if ((ext == "dae" || ext == "xml") &&
      lower(read_head(path, 4096)).find("<collada") != std::string::npos)
    check_collada(path);
  std::optional<std::string> threemf_unit;
  if (ext == "3mf") threemf_unit = check_3mf(path, size);

  LoadReport rep;
  if (!stl_warning.empty()) rep.warnings.push_back(stl_warning);
  install_logger();
  LogCapture log;
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, false);

  // Import without post-processing first: assimp's Triangulate step asserts (and
  // aborts the process) on some malformed meshes, so check them before it runs.
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, 0);
  } catch (const std::bad_alloc&) {
    refuse(path,
           "out of memory while reading it (the file declares more data than fits); "
           "check the file or raise --max-triangles only if it is genuine");
  } catch (const std::exception& e) {
    refuse(path, std::string("cannot read it: ") + e.what() + "; the file is malformed");
  }
  const bool known_ext = !ext.empty() && importer.IsExtensionSupported("." + ext);
  if (scene == nullptr) {
    const std::string err = trim(importer.GetErrorString());
    if (err.find("No suitable reader found") != std::string::npos) {
      if (!known_ext)
        refuse(path, "unknown format: assimp has no reader for " +
                         (ext.empty() ? std::string("files without an extension")
                                      : "'." + ext + "' files") +
                         " and none recognised the content; convert the mesh to STL, OBJ, PLY, "
                         "OFF, glTF/GLB, COLLADA (.dae) or 3MF");
      refuse(path, "not a valid ." + ext + " file: assimp's ." + ext +
                       " reader did not recognise the content (random or corrupt bytes, or a "
                       "wrong extension)" +
                       content_hint(path, ext) + "; re-export or re-download the mesh");
    }
    refuse(path, "malformed or truncated " +
                     (ext.empty() ? std::string("file") : "." + ext + " file") + ": assimp: " +
                     err + content_hint(path, ext) + "; re-export or re-download the mesh");
  }
  bool collada = false;
  {
    const int idx = importer.GetPropertyInteger("importerIndex", -1);
    const aiImporterDesc* desc =
        idx >= 0 ? importer.GetImporterInfo(static_cast<size_t>(idx)) : nullptr;
    collada = desc != nullptr && desc->mName != nullptr &&
              lower(desc->mName).find("collada") != std::string::npos;
    if (desc != nullptr && desc->mFileExtensions != nullptr) {
      std::istringstream exts(lower(desc->mFileExtensions));
      std::string first, e;
      while (exts >> e) {
        if (first.empty()) first = e;
        if (e == ext) {
          first = e;
          break;
        }
      }
      rep.format = first;
    } else {
      rep.format = ext;
    }
  }
  for (const std::string& m : log.messages)
    if (is_corruption(m))
      refuse(path, "malformed " + rep.format + " file: assimp: " + trim(m) +
                       "; re-export or re-download the mesh");

  // Check what the reader produced before post-processing touches it.
  if (scene->mRootNode == nullptr) refuse(path, "malformed scene: assimp built no node tree");
  std::size_t surface_meshes = 0, points_lines = 0, loose_vertices = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    aiMesh* m = scene->mMeshes[i];
    if (m == nullptr) refuse(path, "malformed scene: mesh " + std::to_string(i) + " is missing");
    if (m->mNumFaces > 0 && (m->mFaces == nullptr || m->mVertices == nullptr))
      refuse(path, "malformed " + mesh_name(m, i) + ": faces without vertex data");
    unsigned types = 0;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr)
        refuse(path, "malformed " + mesh_name(m, i) + ": face " + std::to_string(f) +
                         " has no vertices (truncated or corrupt data); re-export the mesh");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= m->mNumVertices)
          refuse(path, "malformed " + mesh_name(m, i) + ": face " + std::to_string(f) +
                           " uses vertex " + std::to_string(face.mIndices[k]) + " of " +
                           std::to_string(m->mNumVertices) + "; re-export the mesh");
      types |= face.mNumIndices == 1   ? aiPrimitiveType_POINT
               : face.mNumIndices == 2 ? aiPrimitiveType_LINE
               : face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE
                                       : aiPrimitiveType_POLYGON;
    }
    // Exact, as the triangulation step relies on it; a mesh without faces is a
    // point set.
    m->mPrimitiveTypes = types != 0 ? types : static_cast<unsigned>(aiPrimitiveType_POINT);
    if (types & (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON)) ++surface_meshes;
    loose_vertices += m->mNumFaces == 0 ? m->mNumVertices : 0;
    for (unsigned f = 0; f < m->mNumFaces; ++f) points_lines += m->mFaces[f].mNumIndices < 3;
  }
  if (surface_meshes == 0) {
    std::string what = "contains no triangles or polygons";
    if (points_lines > 0 || loose_vertices > 0) {
      what += " (only ";
      if (points_lines > 0) what += count_str(points_lines) + " points or lines";
      if (points_lines > 0 && loose_vertices > 0) what += " and ";
      if (loose_vertices > 0) what += count_str(loose_vertices) + " vertices without faces";
      what += ")";
    } else if (scene->mNumMeshes == 0) {
      what += " (no meshes at all)";
    }
    refuse(path, what + content_hint(path, ext) + "; a grasp needs a surface mesh");
  }
  try {
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  } catch (const std::exception& e) {
    refuse(path, std::string("cannot triangulate it: ") + e.what() + "; the file is malformed");
  }
  if (scene == nullptr)
    refuse(path, "malformed " + rep.format + " file: assimp: " + trim(importer.GetErrorString()) +
                     "; re-export the mesh");

  // Undo the unit COLLADA's reader applied, so that all formats mean the same by
  // "file unit"; warn when the file's unit is not what the caller assumes.
  Matrix4d root_fix = Matrix4d::Identity();
  if (collada && rep.format == "zae") {
    rep.warnings.push_back(
        "the unit inside a COLLADA archive (.zae) is not read here, and "
        "assimp applies it: coordinates are metres times " +
        fmt_double(options.scale) + " if the file declares its unit");
  } else if (collada) {
    std::string unit_name = "meter";
    const double unit = collada_unit(path, &unit_name);
    if (unit != 1.0) root_fix.topLeftCorner<3, 3>() /= unit;
    if (!same_scale(unit, options.scale))
      rep.warnings.push_back("the COLLADA file declares its unit as '" + unit_name + "' (" +
                             fmt_double(unit) + " m); coordinates are read as file units times " +
                             fmt_double(options.scale) + " m: if the unit is right, pass " +
                             unit_hint(unit));
  } else if (rep.format == "3mf") {
    const std::optional<std::string>& unit = threemf_unit;
    const std::optional<double> metres = unit ? threemf_unit_metres(*unit) : std::nullopt;
    if (!metres) {
      if (same_scale(options.scale, 1.0))
        rep.warnings.push_back(
            "cannot tell the 3MF file's unit (3MF's default is the "
            "millimetre); coordinates are read as metres: for a file in "
            "millimetres pass --units mm (--scale 0.001)");
    } else if (!same_scale(*metres, options.scale)) {
      rep.warnings.push_back("the 3MF file's unit is '" + *unit + "' (" + fmt_double(*metres) +
                             " m); coordinates are read as file units times " +
                             fmt_double(options.scale) + " m: if the unit is right, pass " +
                             unit_hint(*metres));
    }
  }

  std::vector<Instance> instances;
  collect(scene, scene->mRootNode, Matrix4d::Identity(), &instances, 0, path);
  if (!root_fix.isIdentity()) {
    const Matrix4d root = to_eigen(scene->mRootNode->mTransformation);
    const Matrix4d undo = root * root_fix * root.inverse();
    for (Instance& in : instances) in.transform = undo * in.transform;
  }

  std::size_t in_vertices = 0;  // of the meshes with triangles (a bound for reserving)
  for (const Instance& in : instances) {
    const aiMesh* m = in.mesh;
    bool has_tri = false;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      if (m->mFaces[f].mNumIndices == 3) {
        ++rep.input_triangles;
        has_tri = true;
      } else {
        ++rep.non_triangles_dropped;
      }
    }
    if (has_tri) {
      ++rep.mesh_instances;
      in_vertices += m->mNumVertices;
    }
  }
  if (rep.input_triangles > options.max_triangles)
    refuse(path, "has " + count_str(rep.input_triangles) +
                     " triangles, more than "
                     "--max-triangles " +
                     count_str(options.max_triangles) +
                     "; simplify the mesh or raise --max-triangles");

  if (rep.input_triangles > static_cast<std::size_t>(std::numeric_limits<int>::max() / 3))
    refuse(path, "has " + count_str(rep.input_triangles) +
                     " triangles, more than a mesh with "
                     "int indices can hold; simplify the mesh");
  if (rep.input_triangles == 0)  // (surface meshes exist, but no node uses them)
    refuse(path,
           "contains no triangles: the scene's nodes use none of its meshes; re-export "
           "the mesh with its objects visible");

  // Merge: transform, scale, weld by exact position.
  TriangleMesh out;
  out.triangles.reserve(rep.input_triangles);
  Welder welder(&out.vertices, 512);
  std::vector<int> map;
  std::size_t referenced = 0;  // vertices the triangles use, over all instances
  for (std::size_t n = 0; n < instances.size(); ++n) {
    const aiMesh* m = instances[n].mesh;
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const Matrix3d lin = options.scale * instances[n].transform.topLeftCorner<3, 3>();
    const Vector3d off = options.scale * instances[n].transform.topRightCorner<3, 1>();
    const bool mirror = lin.determinant() < 0;
    map.assign(m->mNumVertices, -1);
    SamePosition same(m->mVertices);
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned v = face.mIndices[k];
        if (map[v] >= 0) {
          t[static_cast<std::size_t>(k)] = map[v];
          continue;
        }
        ++referenced;
        const unsigned u = same.first(v);
        if (u != v) {
          map[v] = map[u];
        } else {
          const aiVector3D& a = m->mVertices[v];
          const Vector3d p_file(widen(a.x), widen(a.y), widen(a.z));
          if (!p_file.allFinite())
            refuse(path, "vertex " + std::to_string(v) + " of " + mesh_name(m, instances[n].index) +
                             " has a non-finite coordinate (" + fmt_double(p_file.x()) + ", " +
                             fmt_double(p_file.y()) + ", " + fmt_double(p_file.z()) +
                             "; values beyond 3.4e38 overflow assimp's float); fix or "
                             "re-export the mesh");
          const Vector3d p = lin * p_file + off;
          if (!p.allFinite())
            refuse(path, "vertex " + std::to_string(v) + " of " + mesh_name(m, instances[n].index) +
                             " is not finite after the node transforms and the scale " +
                             fmt_double(options.scale) +
                             "; check the file's transforms and "
                             "--scale");
          map[v] = welder.insert(p);
        }
        t[static_cast<std::size_t>(k)] = map[v];
      }
      if (mirror) std::swap(t[1], t[2]);
      out.triangles.push_back(t);
    }
  }
  rep.duplicate_vertices_welded = referenced - out.vertices.size();
  rep.unused_vertices_dropped = in_vertices - referenced;  // never used by a triangle

  // Drop degenerate triangles, then vertices no triangle uses.
  std::size_t kept = 0;
  for (const auto& t : out.triangles) {
    bool degenerate = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (!degenerate) {
      const Vector3d& a = out.vertices[static_cast<std::size_t>(t[0])];
      const Vector3d& b = out.vertices[static_cast<std::size_t>(t[1])];
      const Vector3d& c = out.vertices[static_cast<std::size_t>(t[2])];
      const double l2 =
          std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      degenerate = !((b - a).cross(c - a).norm() > 1e-12 * l2);
    }
    if (degenerate)
      ++rep.degenerate_dropped;
    else
      out.triangles[kept++] = t;
  }
  out.triangles.resize(kept);
  std::vector<int> remap(out.vertices.size(), -1);
  std::vector<Vector3d> used;
  used.reserve(out.vertices.size());
  for (auto& t : out.triangles)
    for (int& v : t) {
      int& r = remap[static_cast<std::size_t>(v)];
      if (r < 0) {
        r = static_cast<int>(used.size());
        used.push_back(out.vertices[static_cast<std::size_t>(v)]);
      }
      v = r;
    }
  rep.unused_vertices_dropped += out.vertices.size() - used.size();
  out.vertices = std::move(used);
  if (out.triangles.empty())
    refuse(path, "contains no triangles with area: all " + count_str(rep.input_triangles) +
                     " of its triangles are degenerate (repeated or collinear vertices); check "
                     "the file and --scale");

  if (rep.non_triangles_dropped > 0)
    rep.warnings.push_back("ignored " + count_str(rep.non_triangles_dropped) +
                           " point and line primitives; only triangles and polygons are used");
  // assimp's own warnings, once each (e.g. a material file that is not there).
  std::set<std::string> seen;
  std::size_t extra = 0;
  for (const std::string& m0 : log.messages) {
    const std::string m = trim(m0);
    if (m.empty() || is_noise(m) || !seen.insert(m).second) continue;
    if (seen.size() > 20) {
      ++extra;
      continue;
    }
    rep.warnings.push_back("assimp: " + m);
  }
  if (extra > 0) rep.warnings.push_back("assimp: and " + count_str(extra) + " more messages");

  if (report != nullptr) *report = std::move(rep);
  return out;
}

void save_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = extension_of(path);
  const std::size_t nv = mesh.vertices.size();
  for (const auto& t : mesh.triangles)
    for (int v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= nv)
        throw std::invalid_argument(path + ": cannot save the mesh: a triangle uses vertex " +
                                    std::to_string(v) + " of " + std::to_string(nv));
  std::string s;
  if (ext == "obj") {
    s.reserve(40 * nv + 24 * mesh.triangles.size() + 64);
    s += "# grasp mesh, units: metres\n";
    char buf[32];
    for (const Vector3d& p : mesh.vertices) {
      s += 'v';
      for (int k = 0; k < 3; ++k) {
        s += ' ';
        const double x = p[k] == 0.0 ? 0.0 : p[k];
        s.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
      }
      s += '\n';
    }
    for (const auto& t : mesh.triangles)
      s += "f " + std::to_string(t[0] + 1) + ' ' + std::to_string(t[1] + 1) + ' ' +
           std::to_string(t[2] + 1) + '\n';
  } else if (ext == "stl") {
    if (mesh.triangles.size() > 0xFFFFFFFFull)
      throw std::invalid_argument(path + ": too many triangles for binary STL");
    s.assign(80, ' ');
    const char title[] = "grasp mesh, binary STL, units: metres";
    std::memcpy(&s[0], title, sizeof title - 1);
    auto put32 = [&s](std::uint32_t u) {
      for (int k = 0; k < 4; ++k) s += static_cast<char>((u >> (8 * k)) & 0xFF);
    };
    auto putf = [&](double d) {
      const float f = static_cast<float>(d);
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      put32(u);
    };
    put32(static_cast<std::uint32_t>(mesh.triangles.size()));
    s.reserve(84 + 50 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
      const Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
      const Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
      const Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
      Vector3d n = (b - a).cross(c - a);
      n = n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::Zero();
      const Vector3d* const pts[] = {&n, &a, &b, &c};
      for (const Vector3d* p : pts)
        for (int k = 0; k < 3; ++k) putf((*p)[k]);
      s += '\0';
      s += '\0';
    }
  } else {
    throw std::invalid_argument(path + ": cannot save a mesh as '" + ext +
                                "'; use a .obj or .stl path");
  }
  write_file_atomically(path, s);
}

}  // namespace grasp
