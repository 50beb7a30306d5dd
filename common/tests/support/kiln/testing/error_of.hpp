#pragma once
// The message of the error (a SceneError unless named) that a call throws, or "no error" when it
// throws none: refusal tests look for the words and the file:line of the message in it. Part of
// kiln_test_support.
#include <string>

#include "kiln/scene/scene_error.hpp"

namespace kiln::testing {

template <class Error = SceneError, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace kiln::testing
