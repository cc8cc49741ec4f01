// The viewer pages: the HTML shell, the embedded scripts and the data (see
// grasp/io/viewer.hpp; the page's own code is src/io/viewer/viewer.js).

#include "grasp/io/viewer.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"
#include "grasp/io/file_hash.hpp"
#include "grasp/io/urdf_hand.hpp"
#include "grasp/mesh/mesh.hpp"
#include "io/viewer_assets.hpp"

namespace grasp {
namespace {

using nlohmann::ordered_json;

std::string base64(const unsigned char* data, std::size_t n) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b0 = data[i];
    const std::uint32_t b1 = i + 1 < n ? data[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < n ? data[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return out;
}

// The mesh as little-endian float32 positions and uint32 indices, base64 (the
// page decodes them straight into typed arrays).
ordered_json mesh_data(const TriangleMesh& mesh) {
  std::vector<float> v;
  v.reserve(3 * mesh.vertices.size());
  for (const Eigen::Vector3d& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(p(k)));
  std::vector<std::uint32_t> t;
  t.reserve(3 * mesh.triangles.size());
  for (const auto& tri : mesh.triangles)
    for (int k : tri) t.push_back(static_cast<std::uint32_t>(k));
  return {{"vertices",
           base64(reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(float))},
          {"triangles", base64(reinterpret_cast<const unsigned char*>(t.data()),
                               t.size() * sizeof(std::uint32_t))},
          {"triangle_count", mesh.triangles.size()}};
}

// A 4x4 pose, column-major as three.js's Matrix4.fromArray reads it.
ordered_json column_major(const Eigen::Isometry3d& X) {
  ordered_json m = ordered_json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(X.matrix()(r, c));
  return m;
}

ordered_json shape_data(const LinkShape& s, const std::string& link) {
  ordered_json j;
  j["link"] = link;
  switch (s.kind) {
    case LinkShape::Kind::kBox:
      j["kind"] = "box";
      j["size"] = {s.size.x(), s.size.y(), s.size.z()};
      break;
    case LinkShape::Kind::kSphere:
      j["kind"] = "sphere";
      j["radius"] = s.radius;
      break;
    case LinkShape::Kind::kCylinder:
      j["kind"] = "cylinder";
      j["radius"] = s.radius;
      j["length"] = s.length;
      break;
    case LinkShape::Kind::kMesh:
      j["kind"] = "mesh";
      j["mesh"] = mesh_data(*s.mesh);
      break;
  }
  return j;
}

// The grasp description a plan names: as written, else the shipped preset.
std::shared_ptr<const KinematicHand> plan_hand(const ordered_json& hand) {
  const std::string description = hand["urdf"].value("description", std::string());
  std::error_code ec;
  if (std::filesystem::exists(description, ec)) return load_kinematic_hand(description);
  const std::string preset = kinematic_preset_path(hand.value("name", std::string()));
  if (!preset.empty()) return load_kinematic_hand(preset, true);
  throw FileError("hand.urdf.description '" + description + "' does not exist here");
}

// A URDF hand's links for the page: every collision shape once, and its pose at
// each grasp's grasp and pre-grasp postures. Null for the fingertip model.
ordered_json hand_data(const ordered_json& plan) {
  const ordered_json& hand = plan.value("hand", ordered_json::object());
  if (!hand.contains("urdf")) return nullptr;
  ordered_json out;
  try {
    const std::shared_ptr<const KinematicHand> k = plan_hand(hand);
    ordered_json shapes = ordered_json::array();
    for (const HandLink& link : k->links)
      for (const LinkShape& s : link.shapes) shapes.push_back(shape_data(s, link.name));
    ordered_json poses = ordered_json::array();
    for (const ordered_json& g : plan["grasps"]) {
      Eigen::Isometry3d X_OR = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) X_OR.matrix()(r, c) = g["palm"]["transform"][r][c].get<double>();
      const auto names = g["joints"]["names"].get<std::vector<std::string>>();
      ordered_json at;
      for (const char* posture : {"grasp", "pregrasp"}) {
        Eigen::Isometry3d X = X_OR;
        if (std::string(posture) == "pregrasp")
          for (int i = 0; i < 3; ++i)
            X.translation()[i] -= g["pregrasp"]["distance"].get<double>() * g["approach"][i].get<double>();
        const Eigen::VectorXd q =
            dofs_from_joint_values(*k, names, g["joints"][posture].get<std::vector<double>>());
        ordered_json list = ordered_json::array();
        for (const PlacedShape& p : placed_shapes(*k, X, q)) list.push_back(column_major(p.X_OS));
        at[posture] = list;
      }
      poses.push_back(at);
    }
    out["shapes"] = shapes;
    out["poses"] = poses;
    out["error"] = nullptr;
  } catch (const std::exception& e) {  // the page still shows the plan, with the reason
    out = {{"error", std::string("the hand's links cannot be drawn: ") + e.what()}};
  }
  return out;
}

ordered_json item_data(const ViewerItem& item) {
  ordered_json j;
  j["name"] = item.name;
  if (!item.error.empty()) {
    j["error"] = item.error;
    return j;
  }
  j["plan"] = ordered_json::parse(item.plan_json);
  j["mesh"] = mesh_data(item.mesh);
  j["hand"] = hand_data(j["plan"]);
  j["error"] = nullptr;
  return j;
}

// JSON inside <script>: "</" would end the element; "<\/" is the same string.
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

std::string page(const char* mode, const ordered_json& items) {
  ordered_json data;
  data["mode"] = mode;
  data["items"] = items;
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"generator\" content=\"grasp view\">\n<title>grasp</title>\n<style>\n";
  html += viewer_assets::kViewerCss;
  html += "</style>\n</head>\n<body data-state=\"loading\">\n";
  html +=
      "<header><h1 id=\"title\">grasp</h1>"
      "<label><input type=\"checkbox\" id=\"paper\"> the paper's equilibrating and interaction "
      "parts (p)</label>"
      "<label><input type=\"checkbox\" id=\"cones\" checked> friction cones (c)</label>"
      "<label><input type=\"checkbox\" id=\"pregrasp\"> the hand at the pre-grasp (g)</label>"
      "<span>up/down or j/k: select; t: transparency; drag: orbit, right-drag: pan, wheel: "
      "zoom</span></header>\n";
  html += "<div id=\"error\" hidden></div>\n";
  html +=
      "<main><canvas id=\"view\"></canvas>"
      "<aside id=\"side\"><ol id=\"list\"></ol><div id=\"details\"></div>"
      "<div id=\"legend\">Black arrows: the forces to apply, on the object [N]. Fingertips and "
      "cones: green = no friction used, red = at the cone's edge (tan&phi; / &mu;). Cones are "
      "drawn outward from each contact. Magenta: the load at its point and its wrench axis. "
      "Axes (red x, green y, blue z): the TCP, and fainter the flange.</div></aside>"
      "<div id=\"gallery\" hidden></div></main>\n";
  html += "<!-- three.js r111 and its OrbitControls (MIT license), from Debian's libjs-three -->\n";
  html += "<script>\n";
  html += viewer_assets::kThreeJs;
  html += "\n</script>\n<script>\n";
  html += viewer_assets::kOrbitControlsJs;
  html += "\n</script>\n<script>\nwindow.GRASP_DATA = ";
  html += script_safe(data.dump());
  html += ";\n</script>\n<script>\n";
  html += viewer_assets::kViewerJs;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

[[noreturn]] void not_a_plan(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what +
                   "; give the JSON document that grasp plan writes (or grasp batch's .jsonl)");
}

// The mesh of a plan document (or a batch record, whose "mesh_info" is the plan's
// "mesh"): mesh.file at mesh.scale, with the hash checked.
TriangleMesh plan_mesh_of(const ordered_json& mesh, const std::string& source,
                          std::vector<std::string>* warnings) {
  if (!mesh.is_object()) not_a_plan(source, "mesh: missing or not an object");
  if (!mesh.contains("file") || !mesh["file"].is_string())
    not_a_plan(source, "mesh.file: missing or not a string");
  if (!mesh.contains("scale") || !mesh["scale"].is_number() || !(mesh["scale"].get<double>() > 0))
    not_a_plan(source, "mesh.scale: missing or not a positive number");
  std::string file = mesh["file"].get<std::string>();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    const std::filesystem::path beside = std::filesystem::path(source).parent_path() / file;
    if (std::filesystem::path(file).is_relative() && std::filesystem::exists(beside, ec))
      file = beside.string();
    else
      throw FileError(source + ": mesh.file '" + file +
                      "' does not exist here or beside the plan; run grasp view from the "
                      "directory the plan was made in, or fix mesh.file");
  }
  LoadOptions options;
  options.scale = mesh["scale"].get<double>();
  TriangleMesh out = load_mesh(file, options);
  if (mesh.contains("sha256") && mesh["sha256"].is_string() &&
      mesh["sha256"].get<std::string>() != sha256_file(file))
    warnings->push_back(source + ": " + file +
                        " has changed since the plan was made (its SHA-256 differs); the "
                        "view shows the file as it is now");
  return out;
}

}  // namespace

ViewerItem viewer_item_from_plan(const std::string& plan_json, const std::string& source,
                                 std::vector<std::string>* warnings) {
  ordered_json plan;
  try {
    plan = ordered_json::parse(plan_json);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + "); give a plan document");
  }
  if (!plan.is_object()) not_a_plan(source, "not a JSON object");
  if (!plan.contains("grasps") || !plan["grasps"].is_array())
    not_a_plan(source, "grasps: missing or not an array");
  ViewerItem item;
  item.name = plan.value("mesh", ordered_json::object()).value("file", source);
  item.mesh = plan_mesh_of(plan.value("mesh", ordered_json()), source, warnings);
  item.plan_json = plan_json;
  return item;
}

std::vector<ViewerItem> viewer_items_from_batch(const std::string& jsonl, const std::string& source,
                                                std::vector<std::string>* warnings) {
  std::vector<ViewerItem> items;
  std::istringstream lines(jsonl);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(number);
    ordered_json record;
    try {
      record = ordered_json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(where + ": not valid JSON (" + e.what() + "); give grasp batch's output");
    }
    if (!record.is_object() || !record.contains("mesh") || !record["mesh"].is_string() ||
        !record.contains("status"))
      not_a_plan(where, "not a batch record (no \"mesh\" and \"status\")");
    ViewerItem item;
    item.name = record["mesh"].get<std::string>();
    if (record["status"] != "ok" && record["status"] != "no_grasp") {  // no plan to show
      item.error = record.value("error", std::string("failed"));
      items.push_back(std::move(item));
      continue;
    }
    // A record is a plan document with "mesh_info" for "mesh".
    ordered_json plan = record;
    plan["mesh"] = record.value("mesh_info", ordered_json());
    plan.erase("mesh_info");
    try {
      item.mesh = plan_mesh_of(plan["mesh"], where, warnings);
      item.plan_json = plan.dump();
    } catch (const std::invalid_argument& e) {
      item.error = e.what();
    }
    items.push_back(std::move(item));
  }
  return items;
}

std::string plan_viewer_html(const ViewerItem& item) {
  return page("plan", ordered_json::array({item_data(item)}));
}

std::string gallery_html(const std::vector<ViewerItem>& items) {
  ordered_json all = ordered_json::array();
  for (const ViewerItem& item : items) all.push_back(item_data(item));
  return page("gallery", all);
}

}  // namespace grasp
