#pragma once
// Shared by the io stage's JSON readers: errors that name the source and field.

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace grasp::json_read {

/// Throws std::invalid_argument "SOURCE: FIELD: WHAT".
[[noreturn]] inline void fail(const std::string& source, const std::string& field,
                              const std::string& what) {
  throw std::invalid_argument(source + ": " + field + ": " + what);
}

/// The JSON type's name for messages ("null", "string", "array"...).
inline std::string type_of(const nlohmann::json& j) { return j.is_null() ? "null" : j.type_name(); }

}  // namespace grasp::json_read
