// A plan's grasps as moveit_msgs/Grasp YAML: see grasp/io/moveit.hpp.

#include "grasp/io/moveit.hpp"

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <sstream>
#include <vector>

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

std::string duration(double seconds, const MoveItOptions& o) {
  const long long whole = static_cast<long long>(std::floor(seconds));
  const long long nanos = static_cast<long long>(std::llround((seconds - whole) * 1e9));
  return o.ros == 1 ? "{secs: " + std::to_string(whole) + ", nsecs: " + std::to_string(nanos) + "}"
                    : "{sec: " + std::to_string(whole) + ", nanosec: " + std::to_string(nanos) + "}";
}

std::string number_list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + num(x);
  return "[" + s + "]";
}

// One trajectory_msgs/JointTrajectory with one point.
void trajectory(std::ostringstream& y, const char* name, const std::vector<std::string>& joints,
                const std::vector<double>& positions, const std::vector<double>& efforts,
                const MoveItOptions& o) {
  y << "  " << name << ":\n";
  if (joints.empty()) {
    y << "    joint_names: []\n    points: []\n";
    return;
  }
  std::string names;
  for (const std::string& j : joints) names += (names.empty() ? "" : ", ") + quoted(j);
  y << "    joint_names: [" << names << "]\n"
    << "    points:\n"
    << "      - positions: " << number_list(positions) << "\n";
  if (!efforts.empty()) y << "        effort: " << number_list(efforts) << "\n";  // magnitudes
  y << "        time_from_start: " << duration(o.posture_time, o) << "\n";
}

// The fingertip model: the two-finger jaw opening on one made-up joint.
void opening_posture(std::ostringstream& y, const char* name, const json& opening,
                     const MoveItOptions& o) {
  if (!opening.is_number()) return trajectory(y, name, {}, {}, {}, o);
  trajectory(y, name, {o.opening_joint}, {opening.get<double>()}, {}, o);
}

// A URDF hand: its actuated joints' values (by name) from the grasp's joints.
struct JointPostures {
  std::vector<std::string> names;
  std::vector<double> grasp, pregrasp, effort;
};
JointPostures joint_postures(const json& g, const std::vector<std::string>& actuated,
                             const std::string& at, const std::string& source) {
  const json& joints = field(g, "joints", at, source);
  const json& names = field(joints, "names", at + "joints.", source);
  JointPostures p;
  for (const std::string& a : actuated) {
    std::size_t i = 0;
    while (i < names.size() && names[i] != a) ++i;
    if (i == names.size()) not_a_plan(source, at + "joints.names: no joint '" + a + "'");
    auto value = [&](const char* key) {
      const json& v = field(joints, key, at + "joints.", source);
      if (!v.is_array() || v.size() != names.size() || !v[i].is_number())
        not_a_plan(source, at + "joints." + key + ": not one number per joint");
      return v[i].get<double>();
    };
    p.names.push_back(a);
    p.grasp.push_back(value("grasp"));
    p.pregrasp.push_back(value("pregrasp"));
    p.effort.push_back(std::abs(value("effort")));  // MoveIt reads it as the effort to apply
  }
  return p;
}

// The largest planned finger force [N].
double largest_force(const json& g, const std::string& at, const std::string& source) {
  double largest = 0.0;
  const json& contacts = field(g, "contacts", at, source);
  if (!contacts.is_array()) not_a_plan(source, at + "contacts: not an array");
  for (const json& c : contacts) {
    const json& f = field(c, "force", at + "contacts[].", source);
    if (!f.is_array() || f.size() != 3 || !f[0].is_number() || !f[1].is_number() || !f[2].is_number())
      not_a_plan(source, at + "contacts[].force: not three numbers");
    largest = std::max(largest, std::hypot(f[0].get<double>(), f[1].get<double>(), f[2].get<double>()));
  }
  return largest;
}

void vec_check(const json& v, const std::string& where, const std::string& source) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    not_a_plan(source, where + ": not three numbers");
}

void one_grasp(std::ostringstream& y, const json& g, std::size_t k,
               const std::vector<std::string>& actuated, const std::string& source,
               const MoveItOptions& o) {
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
  if (!actuated.empty()) {
    const JointPostures p = joint_postures(g, actuated, at, source);
    trajectory(y, "pre_grasp_posture", p.names, p.pregrasp, {}, o);
    trajectory(y, "grasp_posture", p.names, p.grasp, p.effort, o);
  } else {
    opening_posture(y, "pre_grasp_posture", field(pregrasp, "opening", at + "pregrasp.", source), o);
    opening_posture(y, "grasp_posture", field(g, "opening", at, source), o);
  }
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
  y << "  max_contact_force: " << num(largest_force(g, at, source)) << "\n"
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
  if (options.ros != 1 && options.ros != 2)
    throw InputError("ros: must be 1 or 2, got " + std::to_string(options.ros));
  if (!(options.posture_time >= 0 && options.posture_time <= 3600))
    throw InputError("posture_time: must be in [0, 3600] s, got " + num(options.posture_time));
  // A URDF hand lists its joints; the actuated ones drive the postures.
  std::vector<std::string> actuated;
  const json& hand = field(plan, "hand", "", source);
  if (hand.contains("urdf")) {
    const json& joints = field(hand["urdf"], "joints", "hand.urdf.", source);
    if (!joints.is_array()) not_a_plan(source, "hand.urdf.joints: not an array");
    for (const json& j : joints)
      if (j.is_object() && j.value("actuated", false) && j.contains("name") && j["name"].is_string())
        actuated.push_back(j["name"].get<std::string>());
  }
  std::ostringstream y;
  const json& mesh = plan.value("mesh", json::object());
  y << "# moveit_msgs/Grasp[] written by grasp: " << mesh.value("file", std::string("?")) << ", "
    << grasps.size() << " grasps, best first. Poses and directions in frame "
    << quoted(options.frame_id) << "; grasp_pose is the flange's.\n";
  if (grasps.empty()) y << "[]\n";
  for (std::size_t k = 0; k < grasps.size(); ++k)
    one_grasp(y, grasps[k], k, actuated, source, options);
  return y.str();
}

}  // namespace grasp
