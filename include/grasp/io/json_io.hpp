#pragma once
/// @file
/// JSON in and out for `grasp solve`. The core never sees JSON; this layer turns
/// documents into the core's plain structs and back, naming fields in every error.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/optimal.hpp"
#include "grasp/solve/wrench.hpp"

namespace grasp {

/// A `grasp solve` problem as read from JSON.
struct SolveProblem {
  std::vector<Contact> contacts;
  Wrench load;
};

/// Reads {"contacts": [{"position", "normal"?, "mu"?}...], "load": {"force",
/// "point"?, "couple"?}, "mu"?}. Extra keys are ignored. `source` names the input
/// in messages ("hex_nut.json").
/// @throws std::invalid_argument naming the file and field, e.g.
///   "hex_nut.json: contacts[1].mu: must be a number > 0, got -0.2".
SolveProblem parse_solve_problem(const nlohmann::json& doc, const std::string& source);

/// Reads a wrench {"force": [..], "point"?: [..], "couple"?: [..]}; `field` names it
/// in messages. @throws std::invalid_argument.
Wrench parse_wrench(const nlohmann::json& j, const std::string& source, const std::string& field);

/// Reads a --load file: a wrench object, or any document with a "load" wrench.
/// @throws std::invalid_argument naming the file and field.
Wrench read_load_file(const std::string& path);

/// Parses text as JSON. @throws std::invalid_argument "source: not valid JSON: ...".
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// Reads a whole file, or standard input for "-".
/// @throws std::invalid_argument "path: cannot read: <reason>".
std::string read_text_file(const std::string& path);

/// Indented JSON with arrays of numbers (vectors, quaternions, 3x3 matrices) on one
/// line each, and a final newline.
std::string dump_pretty(const nlohmann::ordered_json& j);

/// A 3-vector as a JSON array; NaN and infinities become null.
nlohmann::ordered_json vec_json(const Eigen::Vector3d& v);
/// A number, or null when it is not finite (-0 is written as 0).
nlohmann::ordered_json num_json(double x);

/// A row-major 3x3 matrix as three arrays of three numbers.
nlohmann::ordered_json matrix_json(const Eigen::Matrix3d& R);
/// {"kind": "screw"|"pure_couple"|"zero", "direction", "point", "pitch"}.
nlohmann::ordered_json wrench_axis_json(const WrenchAxis& axis);

/// The fast solver's answer in the documented `grasp solve` output shape.
nlohmann::ordered_json to_json(const ForceDistribution& d, const SolveOptions& options);

/// The LP baseline's answer; `contacts` supplies the mu of each finger.
nlohmann::ordered_json to_json(const OptimalResult& r, const std::vector<Contact>& contacts);

}  // namespace grasp
