#pragma once
/// @file
/// toorad's version. CMake's project() version must equal these numbers (a test checks it).

#define TOORAD_VERSION_MAJOR 0
#define TOORAD_VERSION_MINOR 1
#define TOORAD_VERSION_PATCH 0
#define TOORAD_VERSION_STRING "0.1.0"

namespace toorad {
/// The library version as "major.minor.patch".
inline constexpr const char* kVersion = TOORAD_VERSION_STRING;
}  // namespace toorad
