#pragma once
// Schema negotiation (PROTOCOL.md section 5): what the controller writes meets what the fluid
// reads and the reverse. Only fields that the reader asked for are exchanged, in the reader's order.
#include <vector>

#include "kiln/bridge/settings.hpp"

namespace kiln::bridge::wire {

struct Negotiation {
  FieldOffer controller;
  FieldOffer fluid;
  std::string controller_name = "the controller";
  std::string fluid_name = "the fluid";
};

/// The exchanged fields, or BridgeError{missing_field | schema_mismatch | unsupported} that lists
/// every problem at once.
Schema negotiate(const Negotiation& n, Scheme scheme, std::uint16_t version, const Liveness& liveness);

/// Checks one side's own offer (no duplicates, components > 0, names present). Throws bad_settings.
void check_offer(const FieldOffer& offer, std::string_view side);

}  // namespace kiln::bridge::wire
