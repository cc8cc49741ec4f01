// A plan's grasps as moveit_msgs/Grasp YAML: see grasp/io/moveit.hpp.

#include "grasp/io/moveit.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"

namespace grasp {
namespace {

using nlohmann::json;

[[noreturn]] void not_a_plan(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what + "; give the JSON document that grasp plan writes");
}

const json& field(const json& j, const char* key, const std::string& where,
                  const std::string& source) {
  if (!j.is_object() || !j.contains(key)) not_a_plan(source, where + key + ": missing");
  return j[key];
}

double number(const json& j, const char* key, const std::string& where, const std::string& source) {
  const json& v = field(j, key, where, source);
  if (!v.is_number()) not_a_plan(source, where + key + ": not a number");
  return v.get<double>();
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

// A JSON string is a valid YAML flow scalar.
std::string quoted(const std::string& s) { return json(s).dump(); }

std::string xyz(const json& v) {
  return "{x: " + num(v[0].get<double>()) + ", y: " + num(v[1].get<double>()) +
         ", z: " + num(v[2].get<double>()) + "}";
}

std::string negated(const json& v) {
  return "{x: " + num(-v[0].get<double>()) + ", y: " + num(-v[1].get<double>()) +
         ", z: " + num(-v[2].get<double>()) + "}";
}

void translation(std::ostringstream& y, const char* name, const std::string& direction,
                 double distance, const MoveItOptions& o) {
  y << "  " << name << ":\n"
    << "    direction:\n"
    << "      header: {frame_id: " << quoted(o.frame_id) << "}\n"
    << "      vector: " << direction << "\n"
    << "    desired_distance: " << num(distance) << "\n"
    << "    min_distance: " << num(o.min_distance_fraction * distance) << "\n";
}

void posture(std::ostringstream& y, const char* name, const json& opening, const MoveItOptions& o) {
  y << "  " << name << ":\n";
  if (!opening.is_number()) {
    y << "    joint_names: []\n    points: []\n";
    return;
  }
  y << "    joint_names: [" << quoted(o.opening_joint) << "]\n"
    << "    points:\n"
    << "      - positions: [" << num(opening.get<double>()) << "]\n"
    << "        time_from_start: {sec: 0, nanosec: 0}\n";
}

void vec_check(const json& v, const std::string& where, const std::string& source) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    not_a_plan(source, where + ": not three numbers");
}

void one_grasp(std::ostringstream& y, const json& g, std::size_t k, double max_force,
               const std::string& source, const MoveItOptions& o) {
  const std::string at = "grasps[" + std::to_string(k) + "].";
  const json& flange = field(g, "flange", at, source);
  const json& position = field(flange, "position", at + "flange.", source);
  const json& q = field(flange, "quaternion_xyzw", at + "flange.", source);
  const json& approach = field(g, "approach", at, source);
  const json& pregrasp = field(g, "pregrasp", at, source);
  const json& retreat = field(g, "retreat", at, source);
  vec_check(position, at + "flange.position", source);
  vec_check(approach, at + "approach", source);
  vec_check(field(retreat, "direction", at + "retreat.", source), at + "retreat.direction", source);
  if (!q.is_array() || q.size() != 4 || !q[0].is_number() || !q[1].is_number() ||
      !q[2].is_number() || !q[3].is_number())
    not_a_plan(source, at + "flange.quaternion_xyzw: not 4 numbers");
  y << "- id: " << quoted("grasp_" + std::to_string(k + 1)) << "\n";
  posture(y, "pre_grasp_posture", field(pregrasp, "opening", at + "pregrasp.", source), o);
  posture(y, "grasp_posture", field(g, "opening", at, source), o);
  y << "  grasp_pose:\n"
    << "    header: {frame_id: " << quoted(o.frame_id) << "}\n"
    << "    pose:\n"
    << "      position: " << xyz(position) << "\n"
    << "      orientation: {x: " << num(q[0].get<double>()) << ", y: " << num(q[1].get<double>())
    << ", z: " << num(q[2].get<double>()) << ", w: " << num(q[3].get<double>()) << "}\n"
    << "  grasp_quality: " << num(number(g, "score", at, source)) << "\n";
  translation(y, "pre_grasp_approach", xyz(approach),
              number(pregrasp, "distance", at + "pregrasp.", source), o);
  const double lift = number(retreat, "distance", at + "retreat.", source);
  translation(y, "post_grasp_retreat", xyz(retreat["direction"]), lift, o);
  translation(y, "post_place_retreat", negated(approach), lift, o);
  y << "  max_contact_force: " << num(max_force) << "\n"
    << "  allowed_touch_objects: []\n";
}

}  // namespace

std::string moveit_grasps_yaml(const std::string& plan_json, const std::string& source,
                               const MoveItOptions& options) {
  json plan;
  try {
    plan = json::parse(plan_json);
  } catch (const json::parse_error& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + "); give a plan document");
  }
  const json& grasps = field(plan, "grasps", "", source);
  if (!grasps.is_array()) not_a_plan(source, "grasps: not an array");
  const double max_force =
      number(field(plan, "hand", "", source), "max_finger_force", "hand.", source);
  std::ostringstream y;
  const json& mesh = plan.value("mesh", json::object());
  y << "# moveit_msgs/Grasp[] written by grasp: " << mesh.value("file", std::string("?")) << ", "
    << grasps.size() << " grasps, best first. Poses and directions in frame "
    << quoted(options.frame_id) << "; grasp_pose is the flange's.\n";
  if (grasps.empty()) y << "[]\n";
  for (std::size_t k = 0; k < grasps.size(); ++k)
    one_grasp(y, grasps[k], k, max_force, source, options);
  return y.str();
}

}  // namespace grasp
