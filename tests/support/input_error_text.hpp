// The message of the telos::InputError a callable throws, for tests of error texts.
#pragma once

#include <string>

#include "telos/core/input_error.hpp"

namespace telos::test {

/// Calls f and returns the what() of the InputError it throws, or "" when it throws none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace telos::test
