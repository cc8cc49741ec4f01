#pragma once
/// @file
/// The numeric constants every stage shares: pi, and the NaN that marks a value
/// not yet set.

#include <limits>

namespace grasp {

/// pi as the nearest double (the value of M_PI, without relying on POSIX math.h).
inline constexpr double kPi = 3.14159265358979323846;

/// Quiet NaN: the initial value of a field that must be set, so that forgetting
/// it shows up in tests.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace grasp
