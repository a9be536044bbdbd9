#pragma once
/// @file
/// Two tiers of checks (after Drake):
/// - `TOORAD_CHECK(cond, parts...)` is always on and throws toorad::InvalidArgument whose message
///   is the concatenation of `parts` (name the field and the bad value). Use it only where user input
///   is validated: constructors, factories, parsers. Never in a noexcept hot path.
/// - `TOORAD_ASSERT(cond)` checks a developer precondition in hot paths. It is active when NDEBUG is
///   not defined (or TOORAD_ENABLE_ASSERTS is), like assert(); otherwise the condition is type-checked
///   but never evaluated.

#include <cassert>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#if defined(__GNUC__) || defined(__clang__)
#define TOORAD_COLD_NOINLINE __attribute__((noinline, cold))
#else
#define TOORAD_COLD_NOINLINE
#endif

namespace toorad {

namespace detail {

/// `text` safe to print: control characters (below U+0020, and DEL) and bytes that are not part of
/// well-formed UTF-8 become "\\xNN"; printable ASCII and well-formed UTF-8 sequences stay.
/// Allocation: the result. Complexity: O(text).
inline std::string printable(const std::string& text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  auto escape = [&](unsigned char c) {
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 15];
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += text[i++];
      continue;
    }
    // The length of a well-formed UTF-8 sequence starting here (0: none).
    std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    if (n > text.size() - i) n = 0;
    for (std::size_t k = 1; k < n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      const bool second_ok = k != 1 || ((c != 0xe0 || d >= 0xa0) && (c != 0xed || d < 0xa0) &&
                                        (c != 0xf0 || d >= 0x90) && (c != 0xf4 || d < 0x90));
      if ((d & 0xc0) != 0x80 || !second_ok) n = 0;
    }
    if (n == 0) {
      escape(c);
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

}  // namespace detail

/// The one exception type toorad throws for bad input. Its message names the offending field and
/// value, e.g. "CmaesOptions.sigma0 = -1: must be finite and > 0". The message is made printable
/// (detail::printable): a value echoed from a hostile file or argument never puts raw control
/// characters or broken UTF-8 on a terminal or into a log.
class InvalidArgument : public std::invalid_argument {
 public:
  explicit InvalidArgument(const std::string& what) : std::invalid_argument(detail::printable(what)) {}
  explicit InvalidArgument(const char* what) : InvalidArgument(std::string(what)) {}
};

namespace detail {

/// Writes a value for an error message; floating-point values in their shortest exact form.
template <class T>
void append_message_part(std::ostringstream& os, const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    os.write(buffer, result.ptr - buffer);
  } else {
    os << value;
  }
}

/// Cold, out-of-line throw so that inline code that checks stays small.
template <class... Parts>
[[noreturn]] TOORAD_COLD_NOINLINE void raise_invalid_argument(const Parts&... parts) {
  std::ostringstream os;
  (append_message_part(os, parts), ...);
  throw InvalidArgument(os.str());
}

}  // namespace detail

/// Checks a positive field: throws InvalidArgument "<owner>.<field> = <value>: must be finite and
/// > 0" unless it is. For validate() functions (not hot paths).
template <class Scalar>
void check_positive(const char* owner, const char* field, Scalar value) {
  if (!(std::isfinite(value) && value > 0))
    detail::raise_invalid_argument(owner, ".", field, " = ", value, ": must be finite and > 0");
}

/// Checks a non-negative field: "<owner>.<field> = <value>: must be finite and >= 0" unless it is.
template <class Scalar>
void check_nonnegative(const char* owner, const char* field, Scalar value) {
  if (!(std::isfinite(value) && value >= 0))
    detail::raise_invalid_argument(owner, ".", field, " = ", value, ": must be finite and >= 0");
}

}  // namespace toorad

#define TOORAD_CHECK(cond, ...)                                         \
  do {                                                                  \
    if (!(cond)) ::toorad::detail::raise_invalid_argument(__VA_ARGS__); \
  } while (false)

#if !defined(NDEBUG) || defined(TOORAD_ENABLE_ASSERTS)
#define TOORAD_ASSERT(cond) assert(cond)
#else
#define TOORAD_ASSERT(cond) static_cast<void>(sizeof(!(cond)))
#endif
