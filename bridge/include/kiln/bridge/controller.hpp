#pragma once
// The coupling controller (the particle side): binds, waits for the fluid, negotiates the schema,
// receives the cell layout and then drives the windows. A background I/O thread keeps the session
// alive while the solver computes (heartbeats, STATUS, failure detection); send() and receive()
// use the socket directly, zero-copy, without a thread hand-off.
//
//   Controller bridge({.endpoint = "ipc://run/kiln-bridge.sock", .scheme = Scheme::serial});
//   bridge.accept({.writes = sources, .reads = gas_fields});  // HELLO, WELCOME, cells
//   for (each window w) {
//     bridge.begin_window(w);                                  // WINDOW
//     serial:   Fields gas = bridge.receive(); ...advance...; bridge.send(std::move(sources));
//     parallel: bridge.send(std::move(previous_sources)); Fields gas = bridge.receive(); ...advance...
//   }
//   bridge.finish();                                           // GOODBYE, wait for the fluid's
//
// Every failure is a BridgeError naming the fluid and the cause. The destructor of an unfinished
// controller sends ABORT so the fluid stops within seconds.
#include <memory>
#include <string>
#include <string_view>

#include "kiln/bridge/cells.hpp"
#include "kiln/bridge/data.hpp"
#include "kiln/bridge/error.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::bridge {

class Controller {
 public:
  /// Binds the endpoint (throws BridgeError{bad_settings} for a bad or non-loopback endpoint).
  explicit Controller(ControllerSettings settings);
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;
  ~Controller();

  /// The bound endpoint, with the port filled in for "tcp://host:*".
  [[nodiscard]] const std::string& endpoint() const;

  /// Waits up to connect_timeout_s for the fluid's HELLO, answers WELCOME or REJECT (then throws),
  /// and waits for the cell layout. `offer` is what this side's models write and read.
  void accept(const FieldOffer& offer);

  [[nodiscard]] const Schema& schema() const;
  [[nodiscard]] const CellLayout& cells() const;
  [[nodiscard]] const PeerInfo& peer() const;

  /// Opens window `w` (indices increase by one; t and dT are the controller's choice). The WINDOW
  /// message leaves with the next send() or receive(), in one batch with the fields.
  void begin_window(const Window& w);
  /// Empty arrays for every field this side writes, one value (vector) per cell.
  [[nodiscard]] Outbox outbox(Outbox::Init init = Outbox::Init::zero);
  /// Sends the controller's fields for the current window.
  void send(Outbox&& fields);
  /// Waits (stall_timeout_s) for the fluid's fields of the current window.
  [[nodiscard]] Fields receive();

  /// Optional progress in [0, 1] of the current window, shown in STATUS to the fluid.
  void progress(double fraction);
  /// Throws the pending failure (peer lost, ABORT received, ...) if there is one. Cheap.
  void check();
  /// Ends the run: GOODBYE, then waits for the fluid's GOODBYE.
  void finish();
  /// Tells the fluid this side gives up (ABORT with `reason`); the controller is unusable afterwards.
  void abort(std::string_view reason, ErrorCode code = ErrorCode::local_failure) noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kiln::bridge
