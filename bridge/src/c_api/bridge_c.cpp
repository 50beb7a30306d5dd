// The C API (include/kiln/bridge.h) over FluidPeer: every call catches every exception and turns
// it into a status and a text kept in the handle. No globals.
#include "kiln/bridge.h"

#include <cstring>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>

#include "kiln/bridge/fluid_peer.hpp"

using namespace kiln::bridge;

struct kiln_bridge {
  FluidSettings settings;
  FieldOffer offer;
  std::optional<CellLayout> cells;
  std::optional<FluidPeer> peer;
  std::optional<Outbox> out;
  std::optional<Fields> in;
  std::string error;
  int exit_status = 0;
};

namespace {

template <class F>
kiln_bridge_status guarded(kiln_bridge_t* h, F&& f) noexcept {
  if (!h) return KILN_BRIDGE_INVALID_ARGUMENT;
  try {
    h->error.clear();
    h->exit_status = 0;
    f();
    return KILN_BRIDGE_OK;
  } catch (const BridgeError& e) {
    h->error = e.what();
    h->exit_status = e.exit_status();
    return static_cast<kiln_bridge_status>(e.code());
  } catch (const std::bad_alloc&) {
    h->error = "out of memory";
    h->exit_status = 1;
    return KILN_BRIDGE_OUT_OF_MEMORY;
  } catch (const std::logic_error& e) {  // invalid_argument and out_of_range are logic errors too
    h->error = e.what();
    h->exit_status = 1;
    const bool argument = dynamic_cast<const std::invalid_argument*>(&e) || dynamic_cast<const std::out_of_range*>(&e);
    return argument ? KILN_BRIDGE_INVALID_ARGUMENT : KILN_BRIDGE_INVALID_STATE;
  } catch (const std::exception& e) {
    h->error = e.what();
    h->exit_status = 1;
    return KILN_BRIDGE_INTERNAL;
  } catch (...) {
    h->error = "unknown exception";
    h->exit_status = 1;
    return KILN_BRIDGE_INTERNAL;
  }
}

const char* need(const char* s, const char* what) {
  if (!s) throw std::invalid_argument(std::string(what) + " is NULL");
  return s;
}

FluidPeer& connected(kiln_bridge_t* h) {
  if (!h->peer) throw std::logic_error("kiln_bridge: call kiln_bridge_connect first");
  return *h->peer;
}

}  // namespace

extern "C" {

void kiln_bridge_fluid_settings_init(kiln_bridge_fluid_settings* s) {
  if (!s) return;
  *s = kiln_bridge_fluid_settings{};
  s->code_name = "c-fluid";
  s->connect_timeout_s = 60.0;
  s->exit_grace_s = 5.0;
  s->progress_timeout_s = kiln::bridge::default_progress_timeout_s;
  s->max_frame_bytes = default_max_frame_bytes;
  s->offer_serial = 1;
  s->offer_parallel = 1;
}

kiln_bridge_status kiln_bridge_fluid_create(const kiln_bridge_fluid_settings* s, kiln_bridge_t** out) {
  if (!out) return KILN_BRIDGE_INVALID_ARGUMENT;
  *out = new (std::nothrow) kiln_bridge();
  if (!*out) return KILN_BRIDGE_OUT_OF_MEMORY;
  return guarded(*out, [&] {
    if (!s) throw std::invalid_argument("settings is NULL");
    FluidSettings& f = (*out)->settings;
    f.endpoint = need(s->endpoint, "settings.endpoint");
    f.code_name = s->code_name ? s->code_name : "c-fluid";
    f.code_version = s->code_version ? s->code_version : "";
    f.connect_timeout_s = s->connect_timeout_s;
    f.exit_grace_s = s->exit_grace_s;
    f.progress_timeout_s = s->progress_timeout_s;
    f.max_frame_bytes = s->max_frame_bytes;
    f.schemes.clear();
    if (s->offer_serial) f.schemes.push_back(Scheme::serial);
    if (s->offer_parallel) f.schemes.push_back(Scheme::parallel);
    if (s->trace_path) f.trace = s->trace_path;
    if (s->curve_server_key) {
      f.curve_server_key = s->curve_server_key;
      if (s->curve_public_key && s->curve_secret_key) f.curve = CurveKeyPair{s->curve_public_key, s->curve_secret_key};
    }
  });
}

void kiln_bridge_destroy(kiln_bridge_t* h) {
  try {
    delete h;
  } catch (...) {
  }
}

const char* kiln_bridge_last_error(const kiln_bridge_t* h) { return h ? h->error.c_str() : "handle is NULL"; }
int kiln_bridge_exit_status(const kiln_bridge_t* h) { return h ? h->exit_status : 1; }

kiln_bridge_status kiln_bridge_write_field(kiln_bridge_t* h, const char* name, int components, const char* unit) {
  return guarded(h, [&] {
    if (components < 1 || components > 65535) throw std::invalid_argument("components must be 1..65535");
    h->offer.writes.push_back({need(name, "name"), Location::cell, static_cast<std::uint16_t>(components), need(unit, "unit")});
  });
}

kiln_bridge_status kiln_bridge_read_field(kiln_bridge_t* h, const char* name, int components, const char* unit,
                                          int required) {
  return guarded(h, [&] {
    if (components < 1 || components > 65535) throw std::invalid_argument("components must be 1..65535");
    h->offer.reads.push_back({{need(name, "name"), Location::cell, static_cast<std::uint16_t>(components), need(unit, "unit")},
                              required ? Need::required : Need::optional});
  });
}

kiln_bridge_status kiln_bridge_catalogue_write(kiln_bridge_t* h, const char* name) {
  return guarded(h, [&] { h->offer.writes.push_back(catalogue_field(need(name, "name"))); });
}

kiln_bridge_status kiln_bridge_catalogue_read(kiln_bridge_t* h, const char* name, int required) {
  return guarded(h, [&] {
    h->offer.reads.push_back({catalogue_field(need(name, "name")), required ? Need::required : Need::optional});
  });
}

kiln_bridge_status kiln_bridge_cells_block(kiln_bridge_t* h, const double origin[3], const double spacing[3],
                                           const uint64_t counts[3], const uint8_t* solid) {
  return guarded(h, [&] {
    if (!origin || !spacing || !counts) throw std::invalid_argument("origin, spacing and counts must not be NULL");
    auto b = make_block({origin[0], origin[1], origin[2]}, {spacing[0], spacing[1], spacing[2]},
                        {counts[0], counts[1], counts[2]});
    if (solid) std::memcpy(b.solid.data(), solid, b.solid.size());
    h->cells = std::move(b);
  });
}

kiln_bridge_status kiln_bridge_cells_cloud(kiln_bridge_t* h, uint64_t n, const double* centroids, const double* volumes) {
  return guarded(h, [&] {
    if (!centroids || !volumes) throw std::invalid_argument("centroids and volumes must not be NULL");
    h->cells = CellCloud{std::vector<double>(centroids, centroids + 3 * n), std::vector<double>(volumes, volumes + n)};
  });
}

kiln_bridge_status kiln_bridge_connect(kiln_bridge_t* h) {
  return guarded(h, [&] {
    if (h->peer) throw std::logic_error("kiln_bridge_connect called twice");
    if (!h->cells) throw std::logic_error("kiln_bridge: announce the cells (kiln_bridge_cells_block or _cloud) before connecting");
    h->peer.emplace(h->settings);
    h->peer->connect(h->offer, *h->cells);
  });
}

int kiln_bridge_scheme(const kiln_bridge_t* h) {
  return h && h->peer ? static_cast<int>(h->peer->schema().scheme) : 0;
}

namespace {
int listed(const kiln_bridge_t* h, const char* name, bool outgoing) {
  if (!h || !h->peer || !name) return 0;
  const auto& list = outgoing ? h->peer->schema().fluid_writes : h->peer->schema().controller_writes;
  for (const auto& f : list)
    if (f.name == name) return 1;
  return 0;
}
}  // namespace

int kiln_bridge_sends(const kiln_bridge_t* h, const char* name) { return listed(h, name, true); }
int kiln_bridge_receives(const kiln_bridge_t* h, const char* name) { return listed(h, name, false); }

kiln_bridge_status kiln_bridge_next_window(kiln_bridge_t* h, kiln_bridge_window* window, int* more) {
  return guarded(h, [&] {
    if (!window || !more) throw std::invalid_argument("window and more must not be NULL");
    const auto w = connected(h).next_window();
    *more = w ? 1 : 0;
    h->out.reset();
    if (!w) return;
    *window = kiln_bridge_window{w->index, w->t, w->dT, w->iteration};
    h->out = h->peer->outbox();
  });
}

kiln_bridge_status kiln_bridge_field_buffer(kiln_bridge_t* h, const char* name, double** values, size_t* n) {
  return guarded(h, [&] {
    if (!values || !n) throw std::invalid_argument("values and n must not be NULL");
    if (!h->out) throw std::logic_error("kiln_bridge: no outgoing fields now (call kiln_bridge_next_window; send once)");
    auto span = (*h->out)[need(name, "name")];
    *values = span.data();
    *n = span.size();
  });
}

kiln_bridge_status kiln_bridge_put_field(kiln_bridge_t* h, const char* name, const double* values, size_t n) {
  return guarded(h, [&] {
    if (!values && n) throw std::invalid_argument("values is NULL");
    if (!h->out) throw std::logic_error("kiln_bridge: no outgoing fields now (call kiln_bridge_next_window; send once)");
    h->out->set(need(name, "name"), std::span<const double>(values, n));
  });
}

kiln_bridge_status kiln_bridge_send(kiln_bridge_t* h) {
  return guarded(h, [&] {
    if (!h->out) throw std::logic_error("kiln_bridge: nothing to send (call kiln_bridge_next_window; send once)");
    connected(h).send(std::move(*h->out));
    h->out.reset();
  });
}

kiln_bridge_status kiln_bridge_receive(kiln_bridge_t* h) {
  return guarded(h, [&] {
    h->in.reset();
    h->in = connected(h).receive();
  });
}

kiln_bridge_status kiln_bridge_get_field(kiln_bridge_t* h, const char* name, const double** values, size_t* n) {
  return guarded(h, [&] {
    if (!values || !n) throw std::invalid_argument("values and n must not be NULL");
    if (!h->in) throw std::logic_error("kiln_bridge: nothing received (call kiln_bridge_receive)");
    const auto v = (*h->in)[need(name, "name")].values();
    *values = v.data();
    *n = v.size();
  });
}

kiln_bridge_status kiln_bridge_progress(kiln_bridge_t* h, double fraction) {
  return guarded(h, [&] { connected(h).progress(fraction); });
}

kiln_bridge_status kiln_bridge_check(kiln_bridge_t* h) {
  return guarded(h, [&] { connected(h).check(); });
}

kiln_bridge_status kiln_bridge_abort(kiln_bridge_t* h, const char* reason) {
  return guarded(h, [&] { connected(h).abort(reason ? reason : "aborted through the C API"); });
}

}  // extern "C"
