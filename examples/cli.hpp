#pragma once
// Command-line helpers shared by the example programs (not part of the library).
#include <cerrno>
#include <cstdlib>
#include <string>

#include <toorad/core/check.hpp>

namespace toorad_examples {

/// The value that follows the option argv[i] (i then points at it), else InvalidArgument
/// "<option>: missing value".
inline std::string option_value(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw toorad::InvalidArgument(std::string(argv[i]) + ": missing value");
  return argv[++i];
}

/// `text` as an integer in [lo, hi], else InvalidArgument naming the option and the value.
inline long long parse_integer(const std::string& option, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || errno != 0 || *end != '\0' || v < lo || v > hi)
    throw toorad::InvalidArgument(option + " '" + text + "': must be an integer in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
  return v;
}

}  // namespace toorad_examples
