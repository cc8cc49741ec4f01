#pragma once
// Shared by the io stage's JSON readers: errors that name the source and field.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grasp::json_read {

/// Throws std::invalid_argument "SOURCE: FIELD: WHAT".
[[noreturn]] inline void fail(const std::string& source, const std::string& field,
                              const std::string& what) {
  throw std::invalid_argument(source + ": " + field + ": " + what);
}

/// The JSON type's name for messages ("null", "string", "array"...).
inline std::string type_of(const nlohmann::json& j) { return j.is_null() ? "null" : j.type_name(); }

/// Parses `text` like nlohmann::json::parse (and throws what it throws), and refuses
/// a key that appears twice in one object, which the parser would silently resolve
/// to the last value: std::invalid_argument "SOURCE: the key "mu" appears twice in
/// one object; give each key once".
inline nlohmann::json parse_unique_keys(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> open;  // the keys of each object being read
  std::string twice;
  const nlohmann::json::parser_callback_t note = [&](int, nlohmann::json::parse_event_t event,
                                                     nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) open.emplace_back();
    if (event == E::object_end && !open.empty()) open.pop_back();
    if (event == E::key && !open.empty()) {
      const std::string key = parsed.get<std::string>();
      std::vector<std::string>& keys = open.back();
      if (twice.empty() && std::find(keys.begin(), keys.end(), key) != keys.end()) twice = key;
      keys.push_back(key);
    }
    return true;
  };
  nlohmann::json j = nlohmann::json::parse(text, note);
  if (!twice.empty())
    throw std::invalid_argument(source + ": the key \"" + twice +
                                "\" appears twice in one object; give each key once");
  return j;
}

}  // namespace grasp::json_read
