// Hand presets and validation. Reading and writing hand files: io/hand_json.

#include "grasp/reach/hand.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grasp {
namespace {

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

// A hand's lengths are under 10 m: anything longer is a unit slip (millimetres).
constexpr double kMaxHandLength = 10.0;

void require_positive(double x, const std::string& source, const char* field, const char* example) {
  if (!(x > 0.0 && x <= kMaxHandLength))
    fail(
        source, field,
        "must be a positive length in metres, at most 10, got " + num(x) + "; use e.g. " + example);
}

}  // namespace

std::vector<std::string> hand_preset_names() { return {"fingertips", "fingertips-2"}; }

HandModel hand_model_of(std::shared_ptr<const KinematicHand> kin) {
  HandModel h;
  h.name = kin->name;
  h.min_fingers = h.max_fingers = static_cast<int>(kin->fingers.size());
  double radius = 1.0, limit = 1e6;
  const Eigen::VectorXd q_mid = 0.5 * (kin->q_open + kin->q_closed);
  std::vector<Eigen::Isometry3d> X_RL;
  forward_kinematics(*kin, q_mid, &X_RL);
  for (size_t f = 0; f < kin->fingers.size(); ++f) {
    const FingertipGeometry& t = kin->fingers[f].tip;
    radius = std::min(radius, t.kind == FingertipGeometry::Kind::kSphere ? t.radius
                                                                         : 0.5 * t.pad_size.minCoeff());
    const FingertipState s = fingertip_state(*kin, X_RL, static_cast<int>(f));
    limit = std::min(limit, finger_force_limit(*kin, X_RL, static_cast<int>(f), -s.normal_R));
  }
  h.finger_radius = radius;
  h.finger_length = 0.1;
  h.aperture = kMaxHandLength;  // the kinematics decide what spans
  h.clearance = std::min(kin->clearance, radius);
  h.has_palm = false;
  h.max_finger_force = limit;
  h.contact_radius = std::min(kin->contact_radius, radius);
  h.tcp_to_flange = std::max(1e-6, (kin->X_RT.translation() - kin->X_RF.translation()).norm());
  h.pregrasp_distance = kin->pregrasp_distance;
  h.retreat_distance = kin->retreat_distance;
  h.pregrasp_opening_margin = kin->pregrasp_opening_margin;
  h.kinematic = std::move(kin);
  return h;
}

HandModel hand_preset(const std::string& name) {
  HandModel h;
  h.name = name;
  h.clearance = 0.0005;
  h.has_palm = true;
  h.palm_thickness = 0.01;
  if (name == "fingertips") {
    // The parametric fingertip model (not a robot); the palm sits above the finger
    // bases (0.0085 + 0.08 < 0.105).
    h.min_fingers = 3;
    h.max_fingers = 5;
    h.finger_radius = 0.008;
    h.finger_length = 0.08;
    h.aperture = 0.15;
    h.palm_radius = 0.04;
    h.palm_offset = 0.11;
    h.max_finger_force = 40.0;
    h.contact_radius = 0.0;
    h.tcp_to_flange = 0.115;  // the palm's back face: 0.11 + 0.01 / 2
  } else if (name == "fingertips-2") {
    // The parametric model with two soft pads; the palm sits above the jaw bases
    // (0.0065 + 0.05 < 0.065).
    h.min_fingers = 2;
    h.max_fingers = 2;
    h.finger_radius = 0.006;
    h.finger_length = 0.05;
    h.aperture = 0.085;
    h.palm_radius = 0.03;
    h.palm_offset = 0.07;
    h.max_finger_force = 70.0;
    h.contact_radius = 0.005;
    h.tcp_to_flange = 0.075;  // the palm's back face: 0.07 + 0.01 / 2
  } else {
    throw std::invalid_argument("unknown hand preset '" + name +
                                "'; the presets are: " + preset_list());
  }
  return h;
}

void require_non_negative(double x, const std::string& source, const char* field,
                          const char* example) {
  if (!(x >= 0.0 && x <= kMaxHandLength))
    fail(source, field,
         "must be a length in [0, 10] metres, got " + num(x) + "; use e.g. " + example);
}

void validate_hand(const HandModel& h, const std::string& source) {
  if (h.name.empty()) fail(source, "name", "must not be empty; give the hand a name");
  if (h.min_fingers < 2 || h.min_fingers > 5)
    fail(source, "min_fingers",
         "must be in 2..5, got " + std::to_string(h.min_fingers) + "; use e.g. 3");
  if (h.max_fingers < h.min_fingers || h.max_fingers > 5)
    fail(source, "max_fingers",
         "must be in min_fingers..5 (" + std::to_string(h.min_fingers) + "..5), got " +
             std::to_string(h.max_fingers) +
             (h.max_fingers > 5 ? "; lower it to 5 or less" : "; raise it or lower min_fingers"));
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
  if (!(h.max_finger_force > 0.0 && h.max_finger_force <= 1e6))
    fail(source, "max_finger_force",
         "must be a positive force in newtons, at most 1e6, got " + num(h.max_finger_force) +
             "; use e.g. 20");
  if (!std::isfinite(h.contact_radius) || h.contact_radius < 0.0 ||
      h.contact_radius > h.finger_radius)
    fail(source, "contact_radius",
         "must be in [0, finger_radius] = [0, " + num(h.finger_radius) + "] metres, got " +
             num(h.contact_radius) + "; use 0 for point contacts or e.g. 0.005 for soft pads");
  require_positive(h.tcp_to_flange, source, "tcp_to_flange", "0.115");
  require_non_negative(h.pregrasp_distance, source, "pregrasp_distance", "0.05");
  require_non_negative(h.retreat_distance, source, "retreat_distance", "0.05");
  require_non_negative(h.pregrasp_opening_margin, source, "pregrasp_opening_margin", "0.01");
}

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::kNone:
      return "none";
    case Rejection::kOutOfSpan:
      return "out_of_span";
    case Rejection::kFingerHitsObject:
      return "finger_hits_object";
    case Rejection::kFingersCollide:
      return "fingers_collide";
    case Rejection::kPalmHitsObject:
      return "palm_hits_object";
    case Rejection::kTipCutsSurface:
      return "tip_cuts_surface";
    case Rejection::kUnreachable:
      return "unreachable";
    case Rejection::kTipMisaligned:
      return "tip_misaligned";
    case Rejection::kLinkHitsObject:
      return "link_hits_object";
    case Rejection::kPregraspHitsObject:
      return "pregrasp_hits_object";
    case Rejection::kApproachHitsObject:
      return "approach_hits_object";
    case Rejection::kClosingHitsObject:
      return "closing_hits_object";
  }
  return "unknown";
}

}  // namespace grasp
