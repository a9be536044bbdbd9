#pragma once
// invalid_argument_message(f): the message of the toorad::InvalidArgument that f() throws, or
// "no exception" — so that a test can check both the type and the named field in one expression:
//   REQUIRE(invalid_argument_message([&] { fit(bad); }).find("points(2, 1) = inf") != std::string::npos);

#include <string>

#include <toorad/core/check.hpp>

namespace toorad::test {

template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace toorad::test
