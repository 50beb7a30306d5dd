#pragma once
// The C API's handle and the one wrapper every call goes through (status and error text).
#include <list>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "kiln/bridge.h"
#include "kiln/bridge/fluid_peer.hpp"

namespace kiln::bridge::c_api {

/// A failure of the C API's own (codes 100..): thrown inside a call, returned as its status.
struct ApiError : std::runtime_error {
  ApiError(kiln_bridge_status s, const std::string& what) : std::runtime_error(what), status(s) {}
  kiln_bridge_status status;
};

}  // namespace kiln::bridge::c_api

struct kiln_bridge {
  kiln::bridge::FluidSettings settings;
  kiln::bridge::FieldOffer offer;
  std::optional<kiln::bridge::CellLayout> cells;
  std::optional<kiln::bridge::FluidPeer> peer;
  std::optional<kiln::bridge::Outbox> out;
  std::vector<std::string> unfilled;  // this window's outgoing fields not yet put or taken
  std::optional<kiln::bridge::Fields> in;
  // Every distinct failure text, kept until destroy, so kiln_bridge_last_error's pointer stays valid.
  std::list<std::string> errors{""};
  int exit_status = 0;
  // After a protocol failure the session is over: the exit status of that failure, for every later call.
  std::optional<int> ended_exit_status;
  std::set<std::string> ledgers_started;  // balance.csv files with their header written
};

namespace kiln::bridge::c_api {

inline void set_error(kiln_bridge_t* h, std::string text) {
  if (h->errors.back() != text) h->errors.push_back(std::move(text));
}

inline kiln_bridge_status fail(kiln_bridge_t* h, kiln_bridge_status status, std::string text, int exit_status) {
  set_error(h, std::move(text));
  h->exit_status = exit_status;
  return status;
}

template <class F>
inline kiln_bridge_status guarded(kiln_bridge_t* h, F&& f) noexcept {
  if (!h) return KILN_BRIDGE_INVALID_ARGUMENT;
  try {
    if (h->ended_exit_status)
      return fail(h, KILN_BRIDGE_SESSION_ENDED,
                  fmt::format("kiln_bridge: the session already ended ({}); destroy the handle", h->errors.back()),
                  *h->ended_exit_status);
    f();
    h->exit_status = 0;
    return KILN_BRIDGE_OK;
  } catch (const BridgeError& e) {
    // A protocol failure ends the session: the handle says so at every later call.
    h->ended_exit_status = e.exit_status();
    return fail(h, static_cast<kiln_bridge_status>(e.code()), e.what(), e.exit_status());
  } catch (const ApiError& e) {
    return fail(h, e.status, e.what(), 1);
  } catch (const std::bad_alloc&) {
    return fail(h, KILN_BRIDGE_OUT_OF_MEMORY, "out of memory", 1);
  } catch (const std::logic_error& e) {  // invalid_argument and out_of_range are logic errors too
    const bool argument = dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e);
    return fail(h, argument ? KILN_BRIDGE_INVALID_ARGUMENT : KILN_BRIDGE_INVALID_STATE, e.what(), 1);
  } catch (const std::exception& e) {
    return fail(h, KILN_BRIDGE_INTERNAL, e.what(), 1);
  } catch (...) {
    return fail(h, KILN_BRIDGE_INTERNAL, "unknown exception", 1);
  }
}

}  // namespace kiln::bridge::c_api
