// Hand presets, validation and JSON reading/writing (nlohmann-json).

#include "grasp/reach/hand.hpp"
#include "grasp/io/json_io.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace grasp {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& what) {
  throw std::invalid_argument(source + ": " + field + ": " + what);
}

std::string preset_list() {
  std::string s;
  for (const std::string& n : hand_preset_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

void require_positive(double x, const std::string& source, const char* field,
                      const char* example) {
  if (!std::isfinite(x) || !(x > 0.0))
    fail(source, field,
         "must be a positive finite length in metres, got " + num(x) + "; use e.g. " + example);
}

std::string type_of(const json& j) { return j.is_null() ? "null" : j.type_name(); }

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

}  // namespace

std::vector<std::string> hand_preset_names() { return {"three-finger", "parallel-jaw"}; }

HandModel hand_preset(const std::string& name) {
  HandModel h;
  h.name = name;
  h.clearance = 0.0005;
  h.has_palm = true;
  h.palm_thickness = 0.01;
  if (name == "three-finger") {
    // Fingertip hand; the palm sits above the finger bases (0.0085 + 0.08 < 0.105).
    h.min_fingers = 3;
    h.max_fingers = 5;
    h.finger_radius = 0.008;
    h.finger_length = 0.08;
    h.aperture = 0.15;
    h.palm_radius = 0.04;
    h.palm_offset = 0.11;
  } else if (name == "parallel-jaw") {
    // Two jaws; the palm sits above the jaw bases (0.0065 + 0.05 < 0.065).
    h.min_fingers = 2;
    h.max_fingers = 2;
    h.finger_radius = 0.006;
    h.finger_length = 0.05;
    h.aperture = 0.085;
    h.palm_radius = 0.03;
    h.palm_offset = 0.07;
  } else {
    throw std::invalid_argument("unknown hand preset '" + name + "'; the presets are: " +
                                preset_list());
  }
  return h;
}

void validate_hand(const HandModel& h, const std::string& source) {
  if (h.name.empty()) fail(source, "name", "must not be empty; give the hand a name");
  if (h.min_fingers < 2 || h.min_fingers > 5)
    fail(source, "min_fingers",
         "must be in 2..5, got " + std::to_string(h.min_fingers) + "; use e.g. 3");
  if (h.max_fingers < h.min_fingers || h.max_fingers > 5)
    fail(source, "max_fingers",
         "must be in min_fingers..5 (" + std::to_string(h.min_fingers) + "..5), got " +
             std::to_string(h.max_fingers) + "; raise it or lower min_fingers");
  require_positive(h.finger_radius, source, "finger_radius", "0.008");
  require_positive(h.finger_length, source, "finger_length", "0.08");
  require_positive(h.aperture, source, "aperture", "0.15");
  require_positive(h.clearance, source, "clearance", "0.0005");
  if (h.clearance > h.finger_radius)
    fail(source, "clearance",
         "must not exceed finger_radius (" + num(h.finger_radius) + "), got " + num(h.clearance) +
             "; it is a contact tolerance, use e.g. 0.0005");
  require_positive(h.palm_radius, source, "palm_radius", "0.04");
  require_positive(h.palm_thickness, source, "palm_thickness", "0.01");
  require_positive(h.palm_offset, source, "palm_offset", "0.11");
}

HandModel parse_hand_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(source + ": not valid JSON (" + e.what() +
                                "); fix the syntax at that byte");
  }
  if (!j.is_object())
    throw std::invalid_argument(source + ": must be a JSON object {\"name\": ..., "
                                "\"finger_radius\": ...}, got " + type_of(j));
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
  if (const json* v = get("finger_radius")) h.finger_radius = read_double(*v, source, "finger_radius");
  if (const json* v = get("finger_length")) h.finger_length = read_double(*v, source, "finger_length");
  if (const json* v = get("aperture")) h.aperture = read_double(*v, source, "aperture");
  if (const json* v = get("clearance")) h.clearance = read_double(*v, source, "clearance");
  if (const json* v = get("has_palm")) h.has_palm = read_bool(*v, source, "has_palm");
  if (const json* v = get("palm_radius")) h.palm_radius = read_double(*v, source, "palm_radius");
  if (const json* v = get("palm_thickness")) h.palm_thickness = read_double(*v, source, "palm_thickness");
  if (const json* v = get("palm_offset")) h.palm_offset = read_double(*v, source, "palm_offset");
  validate_hand(h, source);
  return h;
}

std::string hand_to_json(const HandModel& h) {
  ordered_json j;
  j["name"] = h.name;
  j["min_fingers"] = h.min_fingers;
  j["max_fingers"] = h.max_fingers;
  j["finger_radius"] = h.finger_radius;
  j["finger_length"] = h.finger_length;
  j["aperture"] = h.aperture;
  j["clearance"] = h.clearance;
  j["has_palm"] = h.has_palm;
  j["palm_radius"] = h.palm_radius;
  j["palm_thickness"] = h.palm_thickness;
  j["palm_offset"] = h.palm_offset;
  return j.dump(2) + "\n";
}

HandModel load_hand(const std::string& name_or_path) {
  for (const std::string& n : hand_preset_names())
    if (n == name_or_path) return hand_preset(n);
  std::error_code ec;
  if (!std::filesystem::exists(name_or_path, ec))
    throw std::invalid_argument("hand '" + name_or_path +
                                "': not a preset and no such file; use one of: " + preset_list() +
                                ", or the path of a hand JSON file");
  return parse_hand_json(read_text_file(name_or_path), name_or_path);
}

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::kNone: return "none";
    case Rejection::kOutOfSpan: return "out_of_span";
    case Rejection::kFingerHitsObject: return "finger_hits_object";
    case Rejection::kFingersCollide: return "fingers_collide";
    case Rejection::kPalmHitsObject: return "palm_hits_object";
  }
  return "unknown";
}

}  // namespace grasp
