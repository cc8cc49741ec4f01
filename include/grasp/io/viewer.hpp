#pragma once
/// @file
/// Self-contained HTML pages that show plans in 3D (three.js and the meshes are
/// embedded: the page makes no network request and works opened from disk).
/// The page's code is src/io/viewer/viewer.js; three.js comes from Debian's
/// libjs-three, embedded at build time.

#include <string>
#include <vector>

#include "grasp/mesh/mesh.hpp"

namespace grasp {

/// One object of a page: the plan document as `grasp plan` writes it (JSON text)
/// and its mesh in the plan's object frame, or the error that stands in its place.
struct ViewerItem {
  std::string name;
  std::string plan_json;  ///< empty when `error` is set
  TriangleMesh mesh;
  std::string error;
};

/// The item for a plan document (the JSON `grasp plan` writes): its mesh is
/// loaded from mesh.file at mesh.scale (a relative path is tried from the current
/// directory, then from the directory of `source`, the plan file). A mesh whose
/// SHA-256 differs from mesh.sha256 adds a warning.
/// @throws InputError naming `source` and the field for a document that is not a
///   plan; FileError (or InputError) from the loader for a mesh that cannot be read.
ViewerItem viewer_item_from_plan(const std::string& plan_json, const std::string& source,
                                 std::vector<std::string>* warnings);

/// The items for `grasp batch` output (JSON Lines): an ok record becomes its plan
/// (with its mesh loaded as above), an error record, or a mesh that cannot be read
/// now, an item with its error. @throws InputError for a line that is not a record.
std::vector<ViewerItem> viewer_items_from_batch(const std::string& jsonl, const std::string& source,
                                                std::vector<std::string>* warnings);

/// The page for one plan: the object, the grasps in a side list (click or the arrow
/// keys to select), the selected grasp's fingers, palm, forces, friction cones, the
/// load and its wrench axis, the TCP and flange frames.
std::string plan_viewer_html(const ViewerItem& item);

/// A gallery for batch results: per object a thumbnail with its best grasp; the
/// failed objects listed with their errors.
std::string gallery_html(const std::vector<ViewerItem>& items);

}  // namespace grasp
