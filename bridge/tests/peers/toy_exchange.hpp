#pragma once
// The toy exchange of the conformance suite, with its exact result (PROTOCOL.md section 11).
//
// Cells: a 16 x 12 x 10 block (1920 cells), origin 0, spacing (0.5, 0.25, 0.125) m; cell i is solid
// when i % 11 == 0. The fluid holds a temperature T_i, initially 300 + i K. In window k:
//   fluid -> controller: gas_temperature T_i(k), gas_velocity (i, -i/2, k) (interleaved x,y,z)
//   controller -> fluid: heat_source q_i(k - lag) with q_i(j) = 2 (i mod 5) + j, solid_volume_fraction (i mod 8)/8
//   the fluid then sets T_i(k+1) = T_i(k) + q / 2
// lag = 0 for the serial scheme (the controller answers with this window's source) and 1 for the
// parallel scheme (it sends the previous window's source with WINDOW; q(-1) is the initial guess).
// Summing the series: T_i(k) = 300 + i + k (i mod 5) + k (k - 1 - 2 lag) / 4.
// All values are multiples of 1/4 far below 2^52, so every operation above is exact in binary64
// and the comparison is bitwise.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kiln/bridge/cells.hpp"
#include "kiln/bridge/controller.hpp"
#include "kiln/bridge/fluid_peer.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::bridge::toy {

inline constexpr std::uint64_t nx = 16, ny = 12, nz = 10, cells = nx * ny * nz;
inline constexpr double window_s = 0.5;

CartesianBlock block();
FieldOffer fluid_offer();
FieldOffer controller_offer();

inline int lag(Scheme s) { return s == Scheme::parallel ? 1 : 0; }
inline double initial_temperature(std::uint64_t i) { return 300.0 + static_cast<double>(i); }
inline double heat_source(std::uint64_t i, std::int64_t j) { return 2.0 * static_cast<double>(i % 5) + static_cast<double>(j); }
inline double solid_fraction(std::uint64_t i) { return static_cast<double>(i % 8) / 8.0; }
/// Closed form of T_i at the start of window k.
inline double temperature(std::uint64_t i, std::int64_t k, Scheme s) {
  const double kk = static_cast<double>(k);
  return 300.0 + static_cast<double>(i) + kk * static_cast<double>(i % 5) + kk * (kk - 1.0 - 2.0 * lag(s)) / 4.0;
}

/// Called in window k after the peer's fields arrived (fault injection); may throw or never return.
using Hook = std::function<void(std::int64_t k)>;

/// The controller side for `windows` windows, then GOODBYE. Returns "" when every received value
/// matched the closed form, else the first difference (after ABORTing the fluid).
std::string run_controller(Controller& bridge, int windows, const Hook& hook = {});

/// The fluid side until GOODBYE; `T` ends as the final temperature. Returns "" or the first
/// difference. `tamper` may change the outgoing velocity in window k (to test replay checks).
std::string run_fluid(FluidPeer& bridge, std::vector<double>& T, const Hook& hook = {},
                      const std::function<void(std::int64_t, std::span<double>)>& tamper = {});

}  // namespace kiln::bridge::toy
