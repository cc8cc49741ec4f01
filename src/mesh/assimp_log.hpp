#pragma once
/// @file
/// assimp's log, caught (private to src/mesh/): assimp prints nothing, and each
/// loading thread gets its own messages.

#include <string>
#include <vector>

namespace grasp::mesh_detail {

/// Collects assimp's warnings and errors on the calling thread while it lives
/// (assimp imports on the calling thread). One per load; not nested.
class AssimpLog {
 public:
  AssimpLog();
  ~AssimpLog();
  AssimpLog(const AssimpLog&) = delete;
  AssimpLog& operator=(const AssimpLog&) = delete;

  /// The first message saying that the geometry assimp returned is wrong though
  /// the import "succeeded" (it logs them and carries on with clamped or missing
  /// data), trimmed; "" if none.
  std::string corruption() const;

  /// The messages a user should see, trimmed, once each, prefixed "assimp: ";
  /// after 20 of them, one saying how many more there were.
  std::vector<std::string> warnings() const;

 private:
  std::vector<std::string> messages_;
};

}  // namespace grasp::mesh_detail
