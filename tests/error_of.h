#pragma once
// The message a failing call gives, for tests of bad input.

#include <string>

#include "util/error.h"

namespace cf::test {

/// The message of the cf::Error that `f()` throws, or "" when it throws none.
template <typename F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace cf::test
