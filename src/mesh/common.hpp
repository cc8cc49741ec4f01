#pragma once
/// @file
/// Helpers that the mesh loader's files share (private to src/mesh/): the
/// refusal every check throws, number and text formatting, and reading a file's
/// bytes.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace grasp::mesh_detail {

/// Throws std::invalid_argument "<path>: <what>"; `what` names the problem and the fix.
[[noreturn]] void refuse(const std::string& path, const std::string& what);
/// The same for a file that cannot be read at all (missing, a directory, no
/// permission): throws grasp::FileError.
[[noreturn]] void refuse_file(const std::string& path, const std::string& what);

/// `s` in ASCII lower case.
std::string lower(std::string s);

/// `s` without leading and trailing white space.
std::string trim(std::string s);

/// The path's extension without the dot, in lower case ("" if none).
std::string extension_of(const std::string& path);

/// `n` with thousands separators: 12345 -> "12,345".
std::string count_str(std::size_t n);

/// The shortest decimal that reads back as `x`.
std::string fmt_double(double x);

/// The double nearest the shortest decimal that reads back as f: float(0.03) ->
/// 0.03. Injective, so welding by exact position is unaffected.
double widen(float f);

/// Parses all of `s` as a decimal unsigned integer; false if it is not one.
bool parse_u64(const std::string& s, std::uint64_t* out);

/// Parses all of `s` (an optional leading '+' allowed) as a decimal number;
/// false if it is not one. Out-of-range values count as numbers.
bool is_number(const std::string& s);

/// Up to `n` bytes from the start of the file.
std::string read_head(const std::string& path, std::size_t n);

/// All bytes of the file ("" if it cannot be read).
std::string read_file(const std::string& path);

/// A hint for a file that is not what its extension `ext` says ("; it holds
/// binary data, ..."), or "" when the start of the file looks plausible.
std::string content_hint(const std::string& path, const std::string& ext);

/// Buffered sequential reading of a whole file, by byte, token or line.
class Reader {
 public:
  /// Reads `path` from byte `start` on.
  Reader(const std::string& path, std::uint64_t start);
  /// The next byte, or -1 at the end.
  int get();
  /// The next byte without consuming it, or -1 at the end.
  int peek();
  /// Skips n bytes; false if the file ends first.
  bool skip(std::uint64_t n);
  /// Reads n bytes into out; false if the file ends first.
  bool read(unsigned char* out, std::size_t n);
  /// The next white-space separated token into tok; false at the end.
  bool token(std::string* tok);
  /// The rest of the current line (without the line break); false at the end.
  bool line(std::string* out);

 private:
  bool fill();
  std::ifstream in_;
  std::vector<char> buf_;
  std::size_t pos_{0}, end_{0};
};

}  // namespace grasp::mesh_detail
