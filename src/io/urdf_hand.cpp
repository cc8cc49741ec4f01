// A kinematic hand from a URDF and its grasp description: see
// grasp/io/urdf_hand.hpp. liburdfdom is used in this file only.

#include "grasp/io/urdf_hand.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <nlohmann/json.hpp>
#include <urdf_parser/urdf_parser.h>

#include "io/json_read.hpp"

#include "grasp/common/errors.hpp"
#include "grasp/io/file_hash.hpp"
#include "grasp/io/json_io.hpp"
#include "grasp/mesh/mesh.hpp"

namespace grasp {
namespace {

namespace fs = std::filesystem;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using nlohmann::json;

[[noreturn]] void bad(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

// liburdfdom reports why a file does not parse through console_bridge: keep the
// messages for our own error instead of letting them reach stderr.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, const std::string& source) {
  static std::mutex mutex;  // console_bridge's handler is global
  const std::lock_guard<std::mutex> lock(mutex);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    capture.text_ += (capture.text_.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    bad(source, "not a valid URDF (" + (capture.text_.empty() ? "liburdfdom gave no reason" : capture.text_) +
                    "); fix the element named");
  return model;
}

Isometry3d pose_of(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

Isometry3d xyz_rpy(const Vector3d& xyz, const Vector3d& rpy) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

std::vector<std::string> split_path_list(const char* value) {
  std::vector<std::string> out;
  if (value == nullptr) return out;
  std::string s = value;
  for (size_t start = 0; start <= s.size();) {
    const size_t end = std::min(s.find(':', start), s.size());
    if (end > start) out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// A mesh file named in the URDF: relative to the URDF's folder, or package://PKG/PATH
// found as PKG/PATH under the URDF's folder's ancestors or the package path folders.
std::string resolve_mesh(const std::string& filename, const fs::path& urdf_dir,
                         const std::string& source, const std::string& link) {
  std::vector<fs::path> tried;
  auto found = [&](const fs::path& p) {
    tried.push_back(p);
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  const std::string package = "package://", file = "file://";
  if (filename.rfind(package, 0) == 0) {
    const std::string rest = filename.substr(package.size());
    const std::string inside = rest.substr(std::min(rest.find('/'), rest.size()));
    std::vector<fs::path> roots;
    for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
      roots.push_back(d);
      if (d == d.parent_path()) break;
    }
    for (const char* var : {"GRASP_PACKAGE_PATH", "ROS_PACKAGE_PATH"})
      for (const std::string& d : split_path_list(std::getenv(var))) roots.push_back(d);
    for (const fs::path& r : roots)
      if (found(r / rest)) return (r / rest).string();
    // The package folder itself may be the URDF's folder or one above it.
    for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
      if (found(d / fs::path(inside).relative_path())) return (d / fs::path(inside).relative_path()).string();
      if (d == d.parent_path()) break;
    }
  } else {
    const std::string plain = filename.rfind(file, 0) == 0 ? filename.substr(file.size()) : filename;
    const fs::path p = fs::path(plain).is_absolute() ? fs::path(plain) : urdf_dir / plain;
    if (found(p)) return p.string();
  }
  std::string list;
  for (size_t i = 0; i < tried.size() && i < 4; ++i) list += (i ? ", " : "") + tried[i].string();
  bad(source, "link '" + link + "': mesh '" + filename + "' not found (looked at " + list +
                  (tried.size() > 4 ? ", ..." : "") +
                  "); put it next to the URDF or add its package's parent folder to GRASP_PACKAGE_PATH");
}

LinkShape shape_of(const urdf::Collision& c, const fs::path& urdf_dir, const std::string& source,
                   const std::string& link) {
  LinkShape s;
  s.X_LS = pose_of(c.origin);
  if (!c.geometry) bad(source, "link '" + link + "': a <collision> without <geometry>");
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE:
      s.kind = LinkShape::Kind::kSphere;
      s.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(*c.geometry).dim;
      s.kind = LinkShape::Kind::kBox;
      s.size = Vector3d(d.x, d.y, d.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = LinkShape::Kind::kCylinder;
      s.radius = cyl.radius;
      s.length = cyl.length;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      s.kind = LinkShape::Kind::kMesh;
      s.size = Vector3d(m.scale.x, m.scale.y, m.scale.z);
      s.mesh_file = resolve_mesh(m.filename, urdf_dir, source, link);
      TriangleMesh mesh;
      try {
        mesh = load_mesh(s.mesh_file);
      } catch (const std::exception& e) {
        bad(source, "link '" + link + "': mesh '" + m.filename + "': " + e.what());
      }
      for (Vector3d& v : mesh.vertices) v = v.cwiseProduct(s.size);
      s.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
      break;
    }
  }
  const bool bad_size =
      (s.kind == LinkShape::Kind::kBox && !(s.size.minCoeff() > 0 && s.size.allFinite())) ||
      ((s.kind == LinkShape::Kind::kSphere || s.kind == LinkShape::Kind::kCylinder) &&
       !(s.radius > 0 && std::isfinite(s.radius))) ||
      (s.kind == LinkShape::Kind::kCylinder && !(s.length > 0 && std::isfinite(s.length)));
  if (bad_size) bad(source, "link '" + link + "': a collision shape with a zero or negative size");
  return s;
}

// The URDF's links and joints, root first, parents before children.
void build_tree(const urdf::ModelInterface& model, const fs::path& urdf_dir, const std::string& source,
                KinematicHand* hand) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) bad(source, "the URDF has no root link");
  std::vector<urdf::LinkConstSharedPtr> queue{root};
  std::map<std::string, int> joint_index;
  for (size_t k = 0; k < queue.size(); ++k) {
    const urdf::Link& l = *queue[k];
    HandLink link;
    link.name = l.name;
    for (const auto& c : l.collision_array)
      if (c) link.shapes.push_back(shape_of(*c, urdf_dir, source, l.name));
    if (l.parent_joint) link.parent_joint = joint_index.at(l.parent_joint->name);
    hand->links.push_back(std::move(link));
    for (const auto& jp : l.child_joints) {
      const urdf::Joint& uj = *jp;
      const std::string at = "joint '" + uj.name + "'";
      HandJoint j;
      j.name = uj.name;
      j.parent_link = static_cast<int>(k);
      j.X_PJ = pose_of(uj.parent_to_joint_origin_transform);
      j.axis_J = Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
      switch (uj.type) {
        case urdf::Joint::FIXED:
          j.type = JointType::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          j.type = JointType::kRevolute;
          break;
        case urdf::Joint::PRISMATIC:
          j.type = JointType::kPrismatic;
          break;
        default:
          bad(source, at + ": type floating or planar is not a hand joint; use revolute, prismatic or fixed");
      }
      if (j.type != JointType::kFixed) {
        if (!(j.axis_J.norm() > 1e-9)) bad(source, at + ": a zero <axis>; give its direction");
        j.axis_J.normalize();
        if (!uj.limits) bad(source, at + ": no <limit>; give lower, upper and effort");
        j.lower = uj.type == urdf::Joint::CONTINUOUS ? -kPi : uj.limits->lower;
        j.upper = uj.type == urdf::Joint::CONTINUOUS ? kPi : uj.limits->upper;
        j.effort = uj.limits->effort;
        if (!(j.lower < j.upper))
          bad(source, at + ": <limit> lower " + num(j.lower) + " is not below upper " + num(j.upper) +
                          "; give the joint's range");
        if (!(j.effort > 0))
          bad(source, at + ": <limit> effort is " + num(j.effort) +
                          "; give the joint's effort limit (N m or N), which bounds the grasp forces");
      }
      if (uj.mimic) {
        j.mimic = true;
        j.multiplier = uj.mimic->multiplier;
        j.offset = uj.mimic->offset;
      }
      joint_index[uj.name] = static_cast<int>(hand->joints.size());
      hand->joints.push_back(j);
      queue.push_back(model.getLink(uj.child_link_name));
      if (!queue.back()) bad(source, at + ": child link '" + uj.child_link_name + "' does not exist");
    }
  }
  for (HandJoint& j : hand->joints)
    for (size_t l = 0; l < hand->links.size(); ++l)
      if (hand->links[l].parent_joint >= 0 && hand->joints[hand->links[l].parent_joint].name == j.name)
        j.child_link = static_cast<int>(l);
}

// Degrees of freedom: one per moving joint that mimics none; a mimic joint follows
// its master's (through chains of mimics), and a cycle is refused.
void assign_dofs(const urdf::ModelInterface& model, const std::string& source, KinematicHand* hand) {
  std::map<std::string, int> index;
  for (size_t i = 0; i < hand->joints.size(); ++i) index[hand->joints[i].name] = static_cast<int>(i);
  for (size_t i = 0; i < hand->joints.size(); ++i) {
    HandJoint& j = hand->joints[i];
    if (j.type == JointType::kFixed || j.mimic) continue;
    j.dof = hand->dofs();
    hand->dof_joint.push_back(static_cast<int>(i));
  }
  for (HandJoint& j : hand->joints) {
    if (!j.mimic || j.type == JointType::kFixed) continue;
    double multiplier = 1.0, offset = 0.0;
    std::set<std::string> seen{j.name};
    const HandJoint* at = &j;
    while (at->mimic) {
      const urdf::JointConstSharedPtr uj = model.getJoint(at->name);
      const std::string master = uj->mimic->joint_name;
      if (!index.count(master))
        bad(source, "joint '" + at->name + "': <mimic joint=\"" + master + "\"> names no joint");
      if (!seen.insert(master).second)
        bad(source, "joint '" + j.name + "': a mimic cycle through '" + master +
                        "'; one joint of the cycle must be independent");
      offset = multiplier * uj->mimic->offset + offset;
      multiplier *= uj->mimic->multiplier;
      at = &hand->joints[index[master]];
      if (at->type == JointType::kFixed)
        bad(source, "joint '" + j.name + "': mimics fixed joint '" + at->name + "'");
    }
    j.dof = at->dof;
    j.multiplier = multiplier;
    j.offset = offset;
  }
}

// JSON fields of the description.
const json& need(const json& j, const char* key, const std::string& where, const std::string& source) {
  if (!j.is_object() || !j.contains(key)) bad(source, where + key + ": missing");
  return j[key];
}

double number(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_number()) bad(source, where + ": must be a number, got " + j.dump());
  return j.get<double>();
}

Vector3d vector3(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_array() || j.size() != 3) bad(source, where + ": must be three numbers, got " + j.dump());
  Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = number(j[i], where + "[" + std::to_string(i) + "]", source);
  return v;
}

std::string text(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_string()) bad(source, where + ": must be a string, got " + j.dump());
  return j.get<std::string>();
}

int link_named(const KinematicHand& hand, const std::string& name, const std::string& where,
               const std::string& source) {
  const int l = hand.link_index(name);
  if (l < 0) bad(source, where + ": no link '" + name + "' in " + hand.urdf_path);
  return l;
}

void refuse_unknown(const json& j, std::initializer_list<const char*> keys, const std::string& where,
                    const std::string& source) {
  for (const auto& item : j.items())
    if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return item.key() == k; })) {
      std::string list;
      for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
      bad(source, where + item.key() + ": not a field here; the fields are " + list);
    }
}

// A frame fixed in a link that no joint moves relative to the root.
Isometry3d fixed_frame(const KinematicHand& hand, const json& j, const std::string& where,
                       const std::string& source) {
  refuse_unknown(j, {"link", "xyz", "rpy"}, where + ".", source);
  const int link = link_named(hand, text(need(j, "link", where + ".", source), where + ".link", source),
                              where + ".link", source);
  Isometry3d X = Isometry3d::Identity();
  for (int l = link; hand.links[l].parent_joint >= 0;) {
    const HandJoint& joint = hand.joints[hand.links[l].parent_joint];
    if (joint.type != JointType::kFixed)
      bad(source, where + ".link: '" + hand.links[link].name + "' moves with joint '" + joint.name +
                      "'; name a link of the palm");
    X = joint.X_PJ * X;
    l = joint.parent_link;
  }
  const Vector3d xyz = j.contains("xyz") ? vector3(j["xyz"], where + ".xyz", source) : Vector3d::Zero();
  const Vector3d rpy = j.contains("rpy") ? vector3(j["rpy"], where + ".rpy", source) : Vector3d::Zero();
  return X * xyz_rpy(xyz, rpy);
}

FingertipGeometry tip_of(const json& j, const std::string& where, const std::string& source) {
  refuse_unknown(j, {"type", "center", "normal", "radius", "size", "max_angle_deg"}, where + ".", source);
  FingertipGeometry t;
  const std::string type = text(need(j, "type", where + ".", source), where + ".type", source);
  if (type == "sphere") {
    t.kind = FingertipGeometry::Kind::kSphere;
    t.radius = number(need(j, "radius", where + ".", source), where + ".radius", source);
    if (!(t.radius > 0 && t.radius < 0.2)) bad(source, where + ".radius: must be in (0, 0.2) m");
  } else if (type == "pad") {
    t.kind = FingertipGeometry::Kind::kPad;
    const json& size = need(j, "size", where + ".", source);
    if (!size.is_array() || size.size() != 2) bad(source, where + ".size: must be [width, height] in m");
    t.pad_size = Eigen::Vector2d(number(size[0], where + ".size[0]", source),
                                 number(size[1], where + ".size[1]", source));
    if (!(t.pad_size.minCoeff() > 0)) bad(source, where + ".size: must be positive");
  } else {
    bad(source, where + ".type: '" + type + "' is not a fingertip; use \"sphere\" or \"pad\"");
  }
  t.center_L = vector3(need(j, "center", where + ".", source), where + ".center", source);
  t.normal_L = vector3(need(j, "normal", where + ".", source), where + ".normal", source);
  if (!(t.normal_L.norm() > 1e-9)) bad(source, where + ".normal: must not be zero");
  t.normal_L.normalize();
  const double deg = number(need(j, "max_angle_deg", where + ".", source), where + ".max_angle_deg", source);
  if (!(deg > 0 && deg <= 90)) bad(source, where + ".max_angle_deg: must be in (0, 90], got " + num(deg));
  t.max_angle = deg * kPi / 180.0;
  return t;
}

// Finger k: its chain from base_link down to tip_link, which must connect.
KinematicFinger finger_of(KinematicHand* hand, const json& j, int k, const std::string& source) {
  const std::string where = "fingers[" + std::to_string(k) + "]";
  refuse_unknown(j, {"name", "base_link", "tip_link", "tip"}, where + ".", source);
  KinematicFinger f;
  f.name = j.contains("name") ? text(j["name"], where + ".name", source) : "finger_" + std::to_string(k);
  f.base_link = link_named(*hand, text(need(j, "base_link", where + ".", source), where + ".base_link", source),
                           where + ".base_link", source);
  f.tip_link = link_named(*hand, text(need(j, "tip_link", where + ".", source), where + ".tip_link", source),
                          where + ".tip_link", source);
  std::vector<int> chain_links;
  int l = f.tip_link;
  for (; l != f.base_link && hand->links[l].parent_joint >= 0;) {
    chain_links.push_back(l);
    const HandJoint& joint = hand->joints[hand->links[l].parent_joint];
    if (joint.dof >= 0) f.joints.insert(f.joints.begin(), hand->links[l].parent_joint);
    l = joint.parent_link;
  }
  if (l != f.base_link)
    bad(source, where + ": the chain does not connect: tip_link '" + hand->links[f.tip_link].name +
                    "' is not below base_link '" + hand->links[f.base_link].name + "'");
  if (f.joints.empty()) bad(source, where + ": no moving joint between base_link and tip_link");
  for (int c : chain_links) {
    if (hand->links[c].finger >= 0 && hand->links[c].finger != k)
      bad(source, where + ": link '" + hand->links[c].name + "' is in two fingers' chains");
    hand->links[c].finger = k;
  }
  f.tip = tip_of(need(j, "tip", where + ".", source), where + ".tip", source);
  return f;
}

Eigen::VectorXd posture_of(const KinematicHand& hand, const json& j, const std::string& where,
                           const std::string& source) {
  if (!j.is_object()) bad(source, where + ": must be an object {\"JOINT\": value, ...}");
  Eigen::VectorXd q(hand.dofs());
  for (int d = 0; d < hand.dofs(); ++d) {
    const HandJoint& joint = hand.joints[hand.dof_joint[d]];
    if (!j.contains(joint.name))
      bad(source, where + ": joint '" + joint.name + "' missing; give every independent joint a value");
    q[d] = number(j[joint.name], where + "." + joint.name, source);
    if (!(q[d] >= joint.lower && q[d] <= joint.upper))
      bad(source, where + "." + joint.name + ": " + num(q[d]) + " is outside its limits [" + num(joint.lower) +
                      ", " + num(joint.upper) + "]");
  }
  for (const auto& item : j.items())
    if (std::none_of(hand.dof_joint.begin(), hand.dof_joint.end(),
                     [&](int i) { return hand.joints[i].name == item.key(); }))
      bad(source, where + "." + item.key() +
                      ": not an independent joint of the URDF (mimic joints follow their master)");
  return q;
}

double optional_length(const json& j, const char* key, double fallback, const std::string& source) {
  if (!j.contains(key)) return fallback;
  const double v = number(j[key], key, source);
  if (!(v >= 0 && v <= 1.0)) bad(source, std::string(key) + ": must be in [0, 1] m, got " + num(v));
  return v;
}

void read_description(const json& d, const std::string& source, KinematicHand* hand) {
  refuse_unknown(d,
                 {"name", "urdf", "palm_link", "flange", "tcp", "approach_axis", "fingers", "open", "closed",
                  "clearance", "pregrasp_distance", "retreat_distance", "pregrasp_opening_margin",
                  "contact_radius"},
                 "", source);
  hand->name = d.contains("name") ? text(d["name"], "name", source) : fs::path(source).stem().string();
  hand->palm_link = link_named(*hand, text(need(d, "palm_link", "", source), "palm_link", source), "palm_link", source);
  hand->X_RF = fixed_frame(*hand, need(d, "flange", "", source), "flange", source);
  hand->X_RT = fixed_frame(*hand, need(d, "tcp", "", source), "tcp", source);
  const Vector3d approach =
      d.contains("approach_axis") ? vector3(d["approach_axis"], "approach_axis", source) : Vector3d::UnitZ();
  if (!(approach.norm() > 1e-9)) bad(source, "approach_axis: must not be zero");
  // The TCP frame's z is the approach (the frame contract).
  hand->X_RT.linear() =
      hand->X_RT.linear() * Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), approach.normalized()).toRotationMatrix();
  const json& fingers = need(d, "fingers", "", source);
  if (!fingers.is_array() || fingers.size() < 2 || fingers.size() > 5)
    bad(source, "fingers: must list 2 to 5 fingers");
  for (size_t k = 0; k < fingers.size(); ++k)
    hand->fingers.push_back(finger_of(hand, fingers[k], static_cast<int>(k), source));
  hand->q_open = posture_of(*hand, need(d, "open", "", source), "open", source);
  hand->q_closed = posture_of(*hand, need(d, "closed", "", source), "closed", source);
  hand->clearance = optional_length(d, "clearance", hand->clearance, source);
  if (!(hand->clearance > 0 && hand->clearance <= 0.0005))
    bad(source, "clearance: must be in (0, 0.0005] m: the fingertip stands off its contact by it");
  hand->pregrasp_distance = optional_length(d, "pregrasp_distance", hand->pregrasp_distance, source);
  hand->retreat_distance = optional_length(d, "retreat_distance", hand->retreat_distance, source);
  hand->pregrasp_opening_margin =
      optional_length(d, "pregrasp_opening_margin", hand->pregrasp_opening_margin, source);
  hand->contact_radius = optional_length(d, "contact_radius", 0.0, source);
}

fs::path hands_dir() {
  if (const char* d = std::getenv("GRASP_HANDS_DIR")) return d;
#ifdef GRASP_SOURCE_HANDS_DIR
  return GRASP_SOURCE_HANDS_DIR;
#else
  return "hands";
#endif
}

}  // namespace

std::string kinematic_preset_path(const std::string& name) {
  for (const char* preset : {"parallel-jaw", "three-finger", "four-finger"})
    if (name == preset) return (hands_dir() / (name + ".grasp.json")).string();
  return "";
}

bool is_kinematic_hand_file(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".urdf") return true;
  try {
    const json j = json::parse(read_text_file(path));
    return j.is_object() && j.contains("urdf");
  } catch (const std::exception&) {
    return false;  // the fingertip-model reader reports what is wrong
  }
}

std::shared_ptr<const KinematicHand> load_kinematic_hand(const std::string& path, bool preset) {
  std::string description_path = path;
  if (fs::path(path).extension() == ".urdf")
    description_path = (fs::path(path).parent_path() / fs::path(path).stem()).string() + ".grasp.json";
  std::error_code ec;
  if (!fs::is_regular_file(description_path, ec))
    throw FileError(description_path + ": no such grasp description; a URDF hand needs NAME.grasp.json next to "
                                       "NAME.urdf (hands/README.md)");
  const std::string source = description_path;
  json d;
  try {
    d = json_read::parse_unique_keys(read_text_file(description_path), source);
  } catch (const json::parse_error& e) {
    bad(source, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!d.is_object()) bad(source, "must be a JSON object with \"urdf\", \"palm_link\", \"fingers\", ...");
  auto hand = std::make_shared<KinematicHand>();
  hand->description_path = description_path;
  const fs::path urdf = fs::path(description_path).parent_path() / text(need(d, "urdf", "", source), "urdf", source);
  if (!fs::is_regular_file(urdf, ec))
    throw FileError(source + ": urdf: no such file '" + urdf.string() + "'");
  hand->urdf_path = urdf.string();
  hand->urdf_sha256 = sha256_file(hand->urdf_path);
  const urdf::ModelInterfaceSharedPtr model = parse_urdf(read_text_file(hand->urdf_path), hand->urdf_path);
  build_tree(*model, urdf.parent_path(), hand->urdf_path, hand.get());
  assign_dofs(*model, hand->urdf_path, hand.get());
  read_description(d, source, hand.get());
  if (preset) {  // the same text in every checkout
    hand->urdf_path = "hands/" + urdf.filename().string();
    hand->description_path = "hands/" + fs::path(description_path).filename().string();
  }
  return hand;
}

}  // namespace grasp
