#include "grasp/io/hand_json.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_read.hpp"

#include "grasp/io/json_io.hpp"
#include "grasp/io/urdf_hand.hpp"

namespace grasp {
namespace {

using json_read::fail;
using json_read::type_of;
using nlohmann::json;
using nlohmann::ordered_json;

std::string preset_list() {
  std::string s;
  for (const std::string& n : hand_preset_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

double read_double(const json& j, const std::string& source, const char* field) {
  if (!j.is_number())
    fail(source, field,
         "must be a number (metres), got " + type_of(j) + " " + j.dump() + "; write e.g. 0.01");
  return j.get<double>();
}

int read_int(const json& j, const std::string& source, const char* field) {
  if (!j.is_number_integer())
    fail(source, field,
         "must be an integer, got " + type_of(j) + " " + j.dump() + "; write e.g. 3");
  const auto v = j.get<std::int64_t>();
  if (v < -1000 || v > 1000) fail(source, field, "out of range, got " + j.dump() + "; use 2..5");
  return static_cast<int>(v);
}

bool read_bool(const json& j, const std::string& source, const char* field) {
  if (!j.is_boolean())
    fail(source, field,
         "must be true or false, got " + type_of(j) + " " + j.dump() + "; write true or false");
  return j.get<bool>();
}

// The fields a hand file may have, as hand_to_json writes them.
const char* const kHandFields[] = {"name",
                                   "min_fingers",
                                   "max_fingers",
                                   "finger_radius",
                                   "finger_length",
                                   "aperture",
                                   "clearance",
                                   "max_finger_force",
                                   "contact_radius",
                                   "has_palm",
                                   "palm_radius",
                                   "palm_thickness",
                                   "palm_offset",
                                   "tcp_to_flange",
                                   "pregrasp_distance",
                                   "retreat_distance",
                                   "pregrasp_opening_margin"};

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A key hand files do not have is a typo or a misunderstanding: refuse it, with
// the nearest field's name when one is close.
void refuse_unknown_fields(const json& j, const std::string& source) {
  for (const auto& item : j.items()) {
    bool known = false;
    std::string nearest;
    std::size_t best = 4;  // suggest within three edits
    for (const char* f : kHandFields) {
      known = known || item.key() == f;
      const std::size_t d = edit_distance(item.key(), f);
      if (d < best) {
        best = d;
        nearest = f;
      }
    }
    if (known) continue;
    fail(source, item.key(),
         "not a hand field" +
             (nearest.empty() ? std::string("") : "; did you mean " + nearest + "?") +
             " (the fields are those of hands/three-finger.json)");
  }
}

void add_finger_dimensions(const HandModel& h, ordered_json* j) {
  (*j)["finger_radius"] = h.finger_radius;
  (*j)["finger_length"] = h.finger_length;
  (*j)["aperture"] = h.aperture;
  (*j)["clearance"] = h.clearance;
  (*j)["max_finger_force"] = h.max_finger_force;
  (*j)["contact_radius"] = h.contact_radius;
}

void add_frame_contract(const HandModel& h, ordered_json* j) {
  (*j)["tcp_to_flange"] = h.tcp_to_flange;
  (*j)["pregrasp_distance"] = h.pregrasp_distance;
  (*j)["retreat_distance"] = h.retreat_distance;
  (*j)["pregrasp_opening_margin"] = h.pregrasp_opening_margin;
}

}  // namespace

HandModel parse_hand_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json_read::parse_unique_keys(text, source);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(source + ": not valid JSON (" + e.what() +
                                "); fix the syntax at that byte");
  }
  if (!j.is_object())
    throw std::invalid_argument(source +
                                ": must be a JSON object {\"name\": ..., "
                                "\"finger_radius\": ...}, got " +
                                type_of(j));
  if (j.empty())
    throw std::invalid_argument(source +
                                ": an empty hand file; give the hand's fields, as in "
                                "hands/three-finger.json");
  refuse_unknown_fields(j, source);
  HandModel h;
  auto get = [&](const char* key) -> const json* {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  };
  if (const json* v = get("name")) {
    if (!v->is_string())
      fail(source, "name", "must be a string, got " + type_of(*v) + " " + v->dump());
    h.name = v->get<std::string>();
  }
  if (const json* v = get("min_fingers")) h.min_fingers = read_int(*v, source, "min_fingers");
  if (const json* v = get("max_fingers")) h.max_fingers = read_int(*v, source, "max_fingers");
  if (const json* v = get("finger_radius"))
    h.finger_radius = read_double(*v, source, "finger_radius");
  if (const json* v = get("finger_length"))
    h.finger_length = read_double(*v, source, "finger_length");
  if (const json* v = get("aperture")) h.aperture = read_double(*v, source, "aperture");
  if (const json* v = get("clearance")) h.clearance = read_double(*v, source, "clearance");
  if (const json* v = get("has_palm")) h.has_palm = read_bool(*v, source, "has_palm");
  if (const json* v = get("palm_radius")) h.palm_radius = read_double(*v, source, "palm_radius");
  if (const json* v = get("palm_thickness"))
    h.palm_thickness = read_double(*v, source, "palm_thickness");
  if (const json* v = get("palm_offset")) h.palm_offset = read_double(*v, source, "palm_offset");
  if (const json* v = get("max_finger_force")) {
    if (!v->is_number())
      fail(source, "max_finger_force",
           "must be a number (newtons), got " + type_of(*v) + " " + v->dump() + "; write e.g. 20");
    h.max_finger_force = v->get<double>();
  }
  if (const json* v = get("contact_radius"))
    h.contact_radius = read_double(*v, source, "contact_radius");
  h.tcp_to_flange = h.palm_offset + 0.5 * h.palm_thickness;  // unless given
  if (const json* v = get("tcp_to_flange"))
    h.tcp_to_flange = read_double(*v, source, "tcp_to_flange");
  if (const json* v = get("pregrasp_distance"))
    h.pregrasp_distance = read_double(*v, source, "pregrasp_distance");
  if (const json* v = get("retreat_distance"))
    h.retreat_distance = read_double(*v, source, "retreat_distance");
  if (const json* v = get("pregrasp_opening_margin"))
    h.pregrasp_opening_margin = read_double(*v, source, "pregrasp_opening_margin");
  validate_hand(h, source);
  return h;
}

std::string hand_to_json(const HandModel& h) {
  ordered_json j;
  j["name"] = h.name;
  j["min_fingers"] = h.min_fingers;
  j["max_fingers"] = h.max_fingers;
  add_finger_dimensions(h, &j);
  j["has_palm"] = h.has_palm;
  j["palm_radius"] = h.palm_radius;
  j["palm_thickness"] = h.palm_thickness;
  j["palm_offset"] = h.palm_offset;
  add_frame_contract(h, &j);
  return j.dump(2) + "\n";
}

std::string default_hand_name(int fingers) {
  switch (fingers) {
    case 2:
      return "parallel-jaw";
    case 3:
      return "three-finger";
    case 4:
      return "four-finger";
    default:
      return "fingertips";  // 5 fingers: no shipped hand has them
  }
}

HandModel load_hand(const std::string& name_or_path) {
  for (const std::string& n : hand_preset_names())
    if (n == name_or_path) return hand_preset(n);
  const std::string preset = kinematic_preset_path(name_or_path);
  if (!preset.empty()) return hand_model_of(load_kinematic_hand(preset, true));
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec))
    throw std::invalid_argument("hand '" + name_or_path + "': not a preset and no such file; use one of: " +
                                preset_list() +
                                ", parallel-jaw, three-finger, four-finger, or the path of a hand file "
                                "(a URDF's grasp description, or a fingertip-model JSON)");
  if (is_kinematic_hand_file(name_or_path)) return hand_model_of(load_kinematic_hand(name_or_path));
  return parse_hand_json(read_text_file(name_or_path), name_or_path);
}

namespace {

const char* joint_type(JointType t) {
  return t == JointType::kRevolute ? "revolute" : t == JointType::kPrismatic ? "prismatic" : "fixed";
}

// What a kinematic hand is made of: its URDF, moving joints and fingers.
ordered_json kinematic_json(const KinematicHand& k) {
  ordered_json joints = ordered_json::array();
  for (const HandJoint& j : k.joints) {
    if (j.dof < 0) continue;
    ordered_json e = {{"name", j.name},     {"type", joint_type(j.type)}, {"lower", j.lower},
                      {"upper", j.upper},   {"effort", j.effort},         {"actuated", !j.mimic}};
    if (j.mimic) e["mimic"] = k.joints[k.dof_joint[j.dof]].name;
    joints.push_back(e);
  }
  ordered_json fingers = ordered_json::array();
  for (const KinematicFinger& f : k.fingers)
    fingers.push_back({{"name", f.name},
                       {"base_link", k.links[f.base_link].name},
                       {"tip_link", k.links[f.tip_link].name},
                       {"tip", f.tip.kind == FingertipGeometry::Kind::kSphere ? "sphere" : "pad"}});
  return {{"path", k.urdf_path},
          {"sha256", k.urdf_sha256},
          {"description", k.description_path},
          {"root_link", k.links[0].name},
          {"joints", joints},
          {"fingers", fingers}};
}

}  // namespace

ordered_json hand_json(const HandModel& h, int fingers) {
  ordered_json j;
  j["name"] = h.name;
  j["fingers"] = fingers;
  j["model"] = h.kinematic ? "urdf" : "fingertips";
  if (h.kinematic) j["urdf"] = kinematic_json(*h.kinematic);
  add_finger_dimensions(h, &j);
  j["palm"] = h.has_palm ? ordered_json{{"radius", h.palm_radius},
                                        {"thickness", h.palm_thickness},
                                        {"offset", h.palm_offset}}
                         : ordered_json(nullptr);
  add_frame_contract(h, &j);
  return j;
}

}  // namespace grasp
