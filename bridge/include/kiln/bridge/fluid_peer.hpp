#pragma once
// The fluid role: connects to the controller, introduces itself with HELLO (fields it writes and
// reads, its cells), then per window receives the window, sends its gas fields and receives sources.
//
//   FluidPeer bridge({.endpoint = "ipc://run/kiln-bridge.sock", .code_name = "my-cfd"});
//   bridge.connect({.writes = gas_fields, .reads = sources}, make_block(origin, spacing, counts));
//   while (auto w = bridge.next_window()) {           // nullopt after the controller's GOODBYE
//     Outbox gas = bridge.outbox();  ...fill at w->t...;  bridge.send(std::move(gas));
//     Fields src = bridge.receive();                    // serial: window w; parallel: lagged one window
//     ...advance w->t -> w->t + w->dT with src...
//   }
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "kiln/bridge/cells.hpp"
#include "kiln/bridge/data.hpp"
#include "kiln/bridge/error.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::bridge {

class FluidPeer {
 public:
  explicit FluidPeer(FluidSettings settings);
  FluidPeer(FluidPeer&&) noexcept;
  FluidPeer& operator=(FluidPeer&&) noexcept;
  ~FluidPeer();

  /// HELLO, wait for WELCOME (connect_timeout_s; REJECT throws), then send the cells.
  void connect(const FieldOffer& offer, const CellLayout& cells);

  [[nodiscard]] const Schema& schema() const;
  [[nodiscard]] const PeerInfo& peer() const;

  /// Waits (stall_timeout_s) for the next WINDOW. After GOODBYE it answers GOODBYE and returns nullopt.
  [[nodiscard]] std::optional<Window> next_window();
  [[nodiscard]] Outbox outbox(Outbox::Init init = Outbox::Init::zero);
  void send(Outbox&& fields);
  [[nodiscard]] Fields receive();
  /// Waits up to timeout_s (0: just looks) for the controller's next message: true when the next
  /// next_window() or receive() will not block. The stall timeout counts across repeated waits.
  [[nodiscard]] bool wait(double timeout_s);

  void progress(double fraction);
  void check();
  void abort(std::string_view reason, ErrorCode code = ErrorCode::local_failure) noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kiln::bridge
