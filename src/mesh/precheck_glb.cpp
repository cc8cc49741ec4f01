// GLB before assimp reads it: assimp 5.2 allocates what a corrupt length in the
// header says, up to 4 GB, before it fails. See prechecks.hpp.

#include <cstdint>
#include <string>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

/// The little-endian 32-bit number at offset o of s.
std::uint32_t u32(const std::string& s, std::size_t o) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k)
    v = (v << 8) | static_cast<unsigned char>(s[o + static_cast<std::size_t>(k)]);
  return v;
}

}  // namespace

void check_glb(const std::string& path, std::uintmax_t size) {
  const std::string h = read_head(path, 20);  // magic, version, length; JSON chunk length, type
  if (h.size() < 12 || h.compare(0, 4, "glTF") != 0) return;  // assimp refuses it
  const std::uint32_t version = u32(h, 4), length = u32(h, 8);
  if (version != 2) return;  // glTF 1 binary: left to assimp
  if (length > size)
    refuse(path, "truncated GLB: its header says " + count_str(length) + " bytes, the file has " +
                     count_str(size) + "; re-export or re-download it");
  if (h.size() < 20) refuse(path, "truncated GLB: no JSON chunk after the header");
  const std::uint64_t json = u32(h, 12);
  if (20 + json > length)
    refuse(path, "malformed GLB: its JSON chunk (" + count_str(json) +
                     " bytes) runs past the file's length; re-export or re-download it");
}

}  // namespace grasp::mesh_detail
