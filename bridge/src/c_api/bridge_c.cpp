// The C API (include/kiln/bridge.h) over FluidPeer: every call catches every exception and turns
// it into a status and a text kept in the handle. No globals. Embedded defaults: the process is
// never ended, malloc is left alone, messages go through the handle's log callback.
#include "kiln/bridge.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <list>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "kiln/bridge/fluid_peer.hpp"
#include "c_api/handle.hpp"
#include "kiln/bridge/settings_file.hpp"

using namespace kiln::bridge;
using namespace kiln::bridge::c_api;

namespace {

const char* need(const char* s, const char* what) {
  if (!s) throw std::invalid_argument(std::string(what) + " is NULL");
  return s;
}

FluidPeer& connected(kiln_bridge_t* h) {
  if (!h->peer) throw std::logic_error("kiln_bridge: call kiln_bridge_connect first");
  return *h->peer;
}

void require_not_connected(const kiln_bridge_t* h, const char* call) {
  if (h->peer) throw std::logic_error(fmt::format("kiln_bridge: {} after kiln_bridge_connect", call));
}

/// A field may be offered once per direction: a second declaration is an error at the call.
void require_new(const kiln_bridge_t* h, const std::string& name) {
  const auto same = [&](const auto& f) { return f.name == name; };
  const bool written = std::any_of(h->offer.writes.begin(), h->offer.writes.end(), same);
  const bool read = std::any_of(h->offer.reads.begin(), h->offer.reads.end(), [&](const FieldRead& r) { return same(r.field); });
  if (written || read)
    throw std::invalid_argument(fmt::format("kiln_bridge: field '{}' is already declared (as {} by this code)", name,
                                            written ? "written" : "read"));
}

void mark_filled(kiln_bridge_t* h, const std::string& name) { std::erase(h->unfilled, name); }

LogSink c_log_sink(const kiln_bridge_fluid_settings& s) {
  LogSink sink;
  sink.level = static_cast<LogLevel>(std::clamp(s.log_level, 0, 4));
  if (s.log) {
    const auto fn = s.log;
    void* const user = s.log_user;
    sink.write = [fn, user](LogLevel level, std::string_view text) {
      const std::string line(text);
      fn(static_cast<int>(level), line.c_str(), user);
    };
  }
  return sink;
}

}  // namespace

extern "C" {

void kiln_bridge_fluid_settings_init(kiln_bridge_fluid_settings* s) {
  if (!s) return;
  *s = kiln_bridge_fluid_settings{};
  s->code_name = "c-fluid";
  s->connect_timeout_s = 60.0;
  s->exit_grace_s = -1.0;  // embedded: never end the host process
  s->progress_timeout_s = kiln::bridge::default_progress_timeout_s;
  s->max_frame_bytes = default_max_frame_bytes;
  s->offer_serial = 1;
  s->offer_parallel = 1;
  s->tune_malloc = 0;
  s->log_level = KILN_BRIDGE_LOG_INFO;
}

kiln_bridge_status kiln_bridge_fluid_create(const kiln_bridge_fluid_settings* s, kiln_bridge_t** out) {
  if (!out) return KILN_BRIDGE_INVALID_ARGUMENT;
  *out = new (std::nothrow) kiln_bridge();
  if (!*out) return KILN_BRIDGE_OUT_OF_MEMORY;
  return guarded(*out, [&] {
    if (!s) throw std::invalid_argument("settings is NULL");
    FluidSettings& f = (*out)->settings;
    f.code_name = s->code_name ? s->code_name : "c-fluid";
    f.code_version = s->code_version ? s->code_version : "";
    f.connect_timeout_s = s->connect_timeout_s;
    f.exit_grace_s = s->exit_grace_s;
    f.progress_timeout_s = s->progress_timeout_s;
    f.max_frame_bytes = s->max_frame_bytes;
    f.tune_malloc = s->tune_malloc != 0;
    f.log = c_log_sink(*s);
    f.schemes.clear();
    if (s->offer_serial) f.schemes.push_back(Scheme::serial);
    if (s->offer_parallel) f.schemes.push_back(Scheme::parallel);
    if (s->trace_path)
      throw ApiError(KILN_BRIDGE_UNSUPPORTED,
                     "kiln_bridge: trace_path: libkiln_bridge records no traces (that needs HDF5, in kiln's "
                     "kiln_bridge_trace); record on the controller side with [coupling] record_trace = true");
    if (s->curve_server_key) {
      f.curve_server_key = s->curve_server_key;
      if (s->curve_public_key && s->curve_secret_key) f.curve = CurveKeyPair{s->curve_public_key, s->curve_secret_key};
    }
    if (s->run_folder) {
      const auto file = std::filesystem::path(s->run_folder) / fluid_settings_file_name;
      apply_fluid_settings_file(read_fluid_settings_file(file, f.connect_timeout_s), f);
    } else {
      f.endpoint = need(s->endpoint, "settings.endpoint (or settings.run_folder)");
    }
  });
}

void kiln_bridge_destroy(kiln_bridge_t* h) {
  try {
    delete h;
  } catch (...) {
  }
}

const char* kiln_bridge_last_error(const kiln_bridge_t* h) { return h ? h->errors.back().c_str() : "handle is NULL"; }

size_t kiln_bridge_error_text(const kiln_bridge_t* h, char* buf, size_t size) {
  const std::string_view text = kiln_bridge_last_error(h);
  if (buf && size > 0) {
    const size_t n = std::min(size - 1, text.size());
    std::memcpy(buf, text.data(), n);
    buf[n] = '\0';
  }
  return text.size();
}

int kiln_bridge_exit_status(const kiln_bridge_t* h) { return h ? h->exit_status : 1; }

kiln_bridge_status kiln_bridge_write_field(kiln_bridge_t* h, const char* name, int components, const char* unit) {
  return guarded(h, [&] {
    require_not_connected(h, "kiln_bridge_write_field");
    if (components < 1 || components > 65535) throw std::invalid_argument("components must be 1..65535");
    require_new(h, need(name, "name"));
    h->offer.writes.push_back({name, Location::cell, static_cast<std::uint16_t>(components), need(unit, "unit")});
  });
}

kiln_bridge_status kiln_bridge_read_field(kiln_bridge_t* h, const char* name, int components, const char* unit,
                                          int required) {
  return guarded(h, [&] {
    require_not_connected(h, "kiln_bridge_read_field");
    if (components < 1 || components > 65535) throw std::invalid_argument("components must be 1..65535");
    require_new(h, need(name, "name"));
    h->offer.reads.push_back({{name, Location::cell, static_cast<std::uint16_t>(components), need(unit, "unit")},
                              required ? Need::required : Need::optional});
  });
}

kiln_bridge_status kiln_bridge_catalogue_write(kiln_bridge_t* h, const char* name) {
  return guarded(h, [&] {
    require_not_connected(h, "kiln_bridge_catalogue_write");
    auto spec = catalogue_field(need(name, "name"));
    require_new(h, spec.name);
    h->offer.writes.push_back(std::move(spec));
  });
}

kiln_bridge_status kiln_bridge_catalogue_read(kiln_bridge_t* h, const char* name, int required) {
  return guarded(h, [&] {
    require_not_connected(h, "kiln_bridge_catalogue_read");
    auto spec = catalogue_field(need(name, "name"));
    require_new(h, spec.name);
    h->offer.reads.push_back({std::move(spec), required ? Need::required : Need::optional});
  });
}

kiln_bridge_status kiln_bridge_cells_block(kiln_bridge_t* h, const double origin[3], const double spacing[3],
                                           const uint64_t counts[3], const uint8_t* solid) {
  return guarded(h, [&] {
    require_not_connected(h, "kiln_bridge_cells_block");
    if (!origin || !spacing || !counts) throw std::invalid_argument("origin, spacing and counts must not be NULL");
    auto b = make_block({origin[0], origin[1], origin[2]}, {spacing[0], spacing[1], spacing[2]},
                        {counts[0], counts[1], counts[2]});
    if (solid) std::memcpy(b.solid.data(), solid, b.solid.size());
    h->cells = std::move(b);
  });
}

kiln_bridge_status kiln_bridge_cells_cloud(kiln_bridge_t* h, uint64_t n, const double* centroids, const double* volumes) {
  return guarded(h, [&] {
    require_not_connected(h, "kiln_bridge_cells_cloud");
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
  return h && h->peer && !h->ended_exit_status ? static_cast<int>(h->peer->schema().scheme) : 0;
}

namespace {
int listed(const kiln_bridge_t* h, const char* name, bool outgoing) {
  if (!h || !h->peer || h->ended_exit_status || !name) return 0;
  const auto& list = outgoing ? h->peer->schema().fluid_writes : h->peer->schema().controller_writes;
  for (const auto& f : list)
    if (f.name == name) return 1;
  return 0;
}
}  // namespace

int kiln_bridge_sends(const kiln_bridge_t* h, const char* name) { return listed(h, name, true); }
int kiln_bridge_receives(const kiln_bridge_t* h, const char* name) { return listed(h, name, false); }

kiln_bridge_status kiln_bridge_wait(kiln_bridge_t* h, double timeout_s, int* ready) {
  return guarded(h, [&] {
    if (!ready) throw std::invalid_argument("ready must not be NULL");
    if (!(timeout_s >= 0)) throw std::invalid_argument("timeout_s must be >= 0");
    *ready = connected(h).wait(timeout_s) ? 1 : 0;
  });
}

kiln_bridge_status kiln_bridge_next_window(kiln_bridge_t* h, kiln_bridge_window* window, int* more) {
  return guarded(h, [&] {
    if (!window || !more) throw std::invalid_argument("window and more must not be NULL");
    const auto w = connected(h).next_window();
    *more = w ? 1 : 0;
    h->out.reset();
    h->in.reset();  // last window's fields are not this window's
    h->unfilled.clear();
    if (!w) return;
    *window = kiln_bridge_window{w->index, w->t, w->dT, w->iteration};
    h->out = h->peer->outbox();
    for (const auto& f : h->out->fields()) h->unfilled.push_back(f.name);
  });
}

kiln_bridge_status kiln_bridge_field_buffer(kiln_bridge_t* h, const char* name, double** values, size_t* n) {
  return guarded(h, [&] {
    if (!values || !n) throw std::invalid_argument("values and n must not be NULL");
    if (!h->out) throw std::logic_error("kiln_bridge: no outgoing fields now (call kiln_bridge_next_window; send once)");
    auto span = (*h->out)[need(name, "name")];
    *values = span.data();
    *n = span.size();
    mark_filled(h, name);
  });
}

kiln_bridge_status kiln_bridge_put_field(kiln_bridge_t* h, const char* name, const double* values, size_t n) {
  return guarded(h, [&] {
    if (!values && n) throw std::invalid_argument("values is NULL");
    if (!h->out) throw std::logic_error("kiln_bridge: no outgoing fields now (call kiln_bridge_next_window; send once)");
    h->out->set(need(name, "name"), std::span<const double>(values, n));
    mark_filled(h, name);
  });
}

kiln_bridge_status kiln_bridge_send(kiln_bridge_t* h) {
  return guarded(h, [&] {
    if (!h->out) throw std::logic_error("kiln_bridge: nothing to send (call kiln_bridge_next_window; send once)");
    if (!h->unfilled.empty())
      throw ApiError(KILN_BRIDGE_UNFILLED_FIELD,
                     fmt::format("kiln_bridge_send: outgoing field(s) {} were not filled in this window (put them "
                                 "with kiln_bridge_put_field or take their buffer with kiln_bridge_field_buffer); "
                                 "nothing was sent",
                                 fmt::join(h->unfilled, ", ")));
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
    if (!h->in) throw std::logic_error("kiln_bridge: nothing received in this window (call kiln_bridge_receive)");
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
  return guarded(h, [&] {
    connected(h).abort(reason ? reason : "aborted through the C API");
    h->ended_exit_status = 64 + KILN_BRIDGE_LOCAL_FAILURE;
    set_error(h, "kiln_bridge: aborted by this code");
  });
}

}  // extern "C"
