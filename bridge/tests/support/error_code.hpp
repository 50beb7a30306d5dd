#pragma once
// The ErrorCode a call throws (ErrorCode::none when it does not throw a BridgeError).
#include "kiln/bridge/error.hpp"

namespace kiln::bridge::testing {

template <class F>
ErrorCode code_of(F&& f) {
  try {
    f();
  } catch (const BridgeError& e) {
    return e.code();
  }
  return ErrorCode::none;
}

}  // namespace kiln::bridge::testing
