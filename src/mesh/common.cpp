// Helpers that the mesh loader's files share: see common.hpp.

#include "mesh/common.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "grasp/common/errors.hpp"

namespace grasp::mesh_detail {

void refuse(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": " + what);
}

void refuse_file(const std::string& path, const std::string& what) {
  throw FileError(path + ": " + what);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string extension_of(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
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

double widen(float f) {
  if (!std::isfinite(f)) return static_cast<double>(f);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  double d = static_cast<double>(f);
  std::from_chars(buf, r.ptr, d);
  return d;
}

bool parse_u64(const std::string& s, std::uint64_t* out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  double d = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data() + (s[0] == '+' ? 1 : 0), end, d);
  return r.ec != std::errc::invalid_argument && r.ptr == end;
}

std::string read_head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(&s[0], static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return s;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string content_hint(const std::string& path, const std::string& ext) {
  const std::string head = read_head(path, 4096);
  const std::string dot_ext = ext.empty() ? std::string("mesh") : "." + ext;
  const bool text_format = ext == "obj" || ext == "off" || ext == "dae" || ext == "gltf";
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

Reader::Reader(const std::string& path, std::uint64_t start)
    : in_(path, std::ios::binary), buf_(1 << 20) {
  in_.seekg(static_cast<std::streamoff>(start));
}

int Reader::get() {
  if (pos_ == end_ && !fill()) return -1;
  return static_cast<unsigned char>(buf_[pos_++]);
}

int Reader::peek() {
  if (pos_ == end_ && !fill()) return -1;
  return static_cast<unsigned char>(buf_[pos_]);
}

bool Reader::skip(std::uint64_t n) {
  while (n > 0) {
    if (pos_ == end_ && !fill()) return false;
    const std::uint64_t k = std::min<std::uint64_t>(n, end_ - pos_);
    pos_ += static_cast<std::size_t>(k);
    n -= k;
  }
  return true;
}

bool Reader::read(unsigned char* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int c = get();
    if (c < 0) return false;
    out[i] = static_cast<unsigned char>(c);
  }
  return true;
}

bool Reader::token(std::string* tok) {
  tok->clear();
  int c;
  while ((c = get()) >= 0 && std::isspace(c)) {
  }
  if (c < 0) return false;
  do tok->push_back(static_cast<char>(c));
  while ((c = peek()) >= 0 && !std::isspace(c) && (get(), true));
  return true;
}

bool Reader::line(std::string* out) {
  out->clear();
  int c = get();
  if (c < 0) return false;
  while (c >= 0 && c != '\n') {
    if (c != '\r') out->push_back(static_cast<char>(c));
    c = get();
  }
  return true;
}

bool Reader::fill() {
  in_.read(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  end_ = static_cast<std::size_t>(std::max<std::streamsize>(in_.gcount(), 0));
  pos_ = 0;
  return end_ > 0;
}

}  // namespace grasp::mesh_detail
