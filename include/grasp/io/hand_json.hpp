#pragma once
/// @file
/// Hand files (hands/*.json) in and out, and the hand as `grasp plan` prints it.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "grasp/reach/hand.hpp"

namespace grasp {

/// Reads a hand from JSON text: an object with the field names of HandModel
/// (snake_case); a missing field keeps its default, unknown keys are ignored, the
/// result is validated as validate_hand does.
/// @throws std::invalid_argument "SOURCE: field: what is wrong, how to fix".
HandModel parse_hand_json(const std::string& text, const std::string& source);

/// The hand as pretty JSON text that parse_hand_json reads back to the same values.
std::string hand_to_json(const HandModel& hand);

/// The hand `grasp plan` uses without --hand: "parallel-jaw" for 2 fingers,
/// "three-finger" for 3, "four-finger" for 4, "fingertips" for 5.
std::string default_hand_name(int fingers);
/// A preset name (the fingertip model "fingertips", or a shipped URDF hand), else the path of a JSON file (parse_hand_json with the path as
/// source). @throws std::invalid_argument (an unknown name that is not a file gets a
/// message listing the presets).
HandModel load_hand(const std::string& name_or_path);

/// The plan's "hand" object: the model's dimensions and the finger count used.
nlohmann::ordered_json hand_json(const HandModel& hand, int fingers);

}  // namespace grasp
