// The file-system check before any format check: see prechecks.hpp.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "mesh/common.hpp"
#include "mesh/prechecks.hpp"

namespace grasp::mesh_detail {
namespace {

namespace fs = std::filesystem;

/// Refuses a path that names nothing, a directory or a device.
void check_kind(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    refuse_file(path,
                "cannot access the file: " + ec.message() + "; check the path and permissions");
  if (!fs::exists(st)) {
    std::string where;
    if (fs::path(path).is_relative()) {
      std::error_code ec2;
      const fs::path cwd = fs::current_path(ec2);
      if (!ec2) where = " (relative to the working directory " + cwd.string() + ")";
    }
    refuse_file(path, "no such file" + where + "; check the path");
  }
  if (fs::is_directory(st))
    refuse_file(path,
                "is a directory, not a mesh file; give the path of a file in it (e.g. an "
                ".obj or .stl)");
  if (!fs::is_regular_file(st))
    refuse_file(path, "is not a regular file (a device, socket or pipe); give a mesh file");
}

}  // namespace

std::uintmax_t check_file(const std::string& path) {
  check_kind(path);
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      const int err = errno;
      refuse_file(path, std::string("cannot open the file: ") +
                            (err != 0 ? std::strerror(err) : "unknown error") +
                            "; check its permissions");
    }
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) refuse_file(path, "cannot read the file's size: " + ec.message());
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

}  // namespace grasp::mesh_detail
