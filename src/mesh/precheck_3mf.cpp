// 3MF before assimp reads it, with minizip (the zip library assimp itself reads
// packages with) and pugixml: assimp 5.2, as Debian builds it (with assertions
// on), aborts the process when a package entry does not read back whole, or the
// 3D model part that _rels/.rels names is not there. See prechecks.hpp.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <minizip/unzip.h>
#include <pugixml.hpp>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

constexpr const char* kModelType = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";
constexpr std::size_t kModelHead = 1 << 16;  // [bytes] of the model part searched for <model>

[[noreturn]] void corrupt(const std::string& path, const std::string& what) {
  refuse(path, "corrupt 3MF package: " + what + "; re-export or re-download the file");
}

/// A zip archive open for reading, entry by entry.
class Package {
 public:
  explicit Package(const std::string& path) : path_(path), zip_(unzOpen64(path.c_str())) {
    if (zip_ == nullptr)
      corrupt(path, "no zip directory at its end (truncated, or not a zip file)" +
                        content_hint(path, "3mf"));
  }
  ~Package() { unzClose(zip_); }
  Package(const Package&) = delete;
  Package& operator=(const Package&) = delete;

  /// Reads every entry to its end: each must inflate and pass its CRC check.
  void check_entries() {
    unz_global_info64 global{};
    if (unzGetGlobalInfo64(zip_, &global) != UNZ_OK) corrupt(path_, "its zip directory is damaged");
    if (global.number_entry == 0) return;
    int rc = unzGoToFirstFile(zip_);
    for (; rc == UNZ_OK; rc = unzGoToNextFile(zip_)) read(0, /*whole=*/true);
    if (rc != UNZ_END_OF_LIST_OF_FILE) corrupt(path_, "its zip directory is damaged");
  }

  /// Makes the entry named exactly `name` the current one; false if there is none.
  bool locate(const std::string& name) {
    return unzLocateFile(zip_, name.c_str(), /*case sensitive*/ 1) == UNZ_OK;
  }

  /// The current entry's size when inflated [bytes].
  ZPOS64_T current_size() { return current_info().uncompressed_size; }

  /// Reads the current entry, keeping its first `keep` bytes: to its end, with
  /// its length and CRC checked (whole), or only as far as `keep`.
  std::string read(std::size_t keep, bool whole) {
    std::string name;
    const unz_file_info64 info = current_info(&name);
    if (name.empty()) name = "(no name)";
    if (info.compression_method != 0 && info.compression_method != Z_DEFLATED)
      corrupt(path_, "the zip entry '" + name + "' uses compression method " +
                         std::to_string(info.compression_method) +
                         "; re-save the package with deflate");
    if (unzOpenCurrentFile(zip_) != UNZ_OK)
      corrupt(path_, "the zip entry '" + name + "' is damaged");
    std::string out;
    std::vector<char> buf(1 << 16);
    ZPOS64_T total = 0;
    while (whole || out.size() < keep) {
      const int n = unzReadCurrentFile(zip_, buf.data(), static_cast<unsigned>(buf.size()));
      if (n == 0) break;
      if (n < 0) {
        unzCloseCurrentFile(zip_);
        corrupt(path_, "the zip entry '" + name + "' " +
                           (n == Z_DATA_ERROR ? "does not inflate (corrupt data)" : "is cut off"));
      }
      total += static_cast<ZPOS64_T>(n);
      out.append(buf.data(), std::min(static_cast<std::size_t>(n), keep - out.size()));
    }
    const int closed = unzCloseCurrentFile(zip_);
    if (whole && (total != info.uncompressed_size || closed == UNZ_CRCERROR))
      corrupt(path_, "the zip entry '" + name + "' fails its CRC check (corrupt data)");
    return out;
  }

 private:
  unz_file_info64 current_info(std::string* name = nullptr) {
    unz_file_info64 info{};
    if (unzGetCurrentFileInfo64(zip_, &info, nullptr, 0, nullptr, 0, nullptr, 0) != UNZ_OK)
      corrupt(path_, "its zip directory is damaged");
    if (name != nullptr) {
      std::vector<char> buf(info.size_filename + 1, '\0');
      unzGetCurrentFileInfo64(zip_, nullptr, buf.data(), static_cast<uLong>(buf.size()), nullptr, 0,
                              nullptr, 0);
      *name = std::string(buf.data(), info.size_filename);
    }
    return info;
  }

  const std::string& path_;
  unzFile zip_;
};

/// The Target of the model part, as assimp 5.2 finds it: the first
/// <Relationships><Relationship> with an Id, a Target and the 3D model Type; ""
/// if there is none.
std::string model_target(const std::string& path, const std::string& rels) {
  pugi::xml_document doc;
  if (doc.load_string(rels.c_str(), pugi::parse_full).status != pugi::status_ok)
    corrupt(path, "its _rels/.rels is not well-formed XML");
  for (const pugi::xml_node& list : doc.children("Relationships"))
    for (const pugi::xml_node& r : list.children("Relationship")) {
      const std::string id = r.attribute("Id").value(), type = r.attribute("Type").value();
      const std::string target = r.attribute("Target").value();
      if (!id.empty() && !target.empty() && type == kModelType) return target;
    }
  return "";
}

/// The zip entry a Target names: without (up to two, as assimp) leading slashes.
std::string entry_name(std::string target) {
  for (int k = 0; k < 2 && !target.empty() && target[0] == '/'; ++k) target.erase(0, 1);
  return target;
}

/// The unit attribute of the model part's <model> element, in lower case;
/// "millimeter" when absent.
std::string model_unit(const std::string& path, const std::string& model_head) {
  pugi::xml_document doc;
  doc.load_string(model_head.c_str(), pugi::parse_full);  // a head: the tree up to its end
  const pugi::xml_node model =
      doc.find_node([](const pugi::xml_node& n) { return std::strcmp(n.name(), "model") == 0; });
  if (!model)
    refuse(path, "corrupt 3MF package: the model part has no <model> element; re-export it");
  const pugi::xml_attribute unit = model.attribute("unit");
  return lower(unit ? unit.value() : "millimeter");
}

}  // namespace

std::string check_3mf(const std::string& path) {
  Package zip(path);
  zip.check_entries();
  if (!zip.locate("_rels/.rels"))
    refuse(path, "not a 3MF package: it has no _rels/.rels naming its 3D model; re-export it");
  const std::string target = model_target(path, zip.read(SIZE_MAX, /*whole=*/true));
  if (target.empty())
    refuse(path, "not a 3MF package: its _rels/.rels names no 3D model; re-export it");
  // assimp's zip reader skips empty entries: an empty model part is missing to it.
  if (!zip.locate(entry_name(target)) || zip.current_size() == 0)
    corrupt(path, "its 3D model part '" + target + "' is missing");
  return model_unit(path, zip.read(kModelHead, /*whole=*/false));
}

}  // namespace grasp::mesh_detail
