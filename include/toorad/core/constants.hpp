#pragma once
/// @file
/// Mathematical constants.

namespace toorad {

/// π, the double nearest to it (the value of POSIX's M_PI, which standard C++17 does not have).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace toorad
