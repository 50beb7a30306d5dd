#include "peers/toy_exchange.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace kiln::bridge::toy {

CartesianBlock block() {
  auto b = make_block({0.0, 0.0, 0.0}, {0.5, 0.25, 0.125}, {nx, ny, nz});
  for (std::uint64_t i = 0; i < cells; ++i) b.solid[i] = i % 11 == 0 ? 1 : 0;
  return b;
}

FieldOffer fluid_offer() {
  FieldOffer o{catalogue_fields({"gas_temperature", "gas_velocity", "gas_pressure"}), catalogue_reads({"heat_source"})};
  o.reads.push_back({catalogue_field("solid_volume_fraction"), Need::optional});
  o.reads.push_back({catalogue_field("vapour_source"), Need::optional});  // nobody writes it: not exchanged
  return o;
}

FieldOffer controller_offer() {
  return {catalogue_fields({"heat_source", "solid_volume_fraction"}), catalogue_reads({"gas_temperature", "gas_velocity"})};
}

std::string run_controller(Controller& bridge, int windows, const Hook& hook) {
  const Scheme scheme = bridge.schema().scheme;
  for (int k = 0; k < windows; ++k) {
    bridge.begin_window({static_cast<std::uint64_t>(k), k * window_s, window_s, 0});
    auto sources = [&] {
      Outbox out = bridge.outbox();
      auto q = out["heat_source"];
      auto phi = out["solid_volume_fraction"];
      for (std::uint64_t i = 0; i < cells; ++i) {
        q[i] = heat_source(i, k - lag(scheme));
        phi[i] = solid_fraction(i);
      }
      return out;
    };
    if (scheme == Scheme::parallel) bridge.send(sources());
    const Fields gas = bridge.receive();
    if (hook) hook(k);
    const auto T = gas["gas_temperature"].values();
    const auto u = gas["gas_velocity"].values();
    for (std::uint64_t i = 0; i < cells; ++i) {
      const double ui[3] = {static_cast<double>(i), -0.5 * static_cast<double>(i), static_cast<double>(k)};
      if (T[i] != temperature(i, k, scheme) || u[3 * i] != ui[0] || u[3 * i + 1] != ui[1] || u[3 * i + 2] != ui[2]) {
        const auto what = fmt::format("window {} cell {}: T = {} u = ({}, {}, {}), expected T = {} u = ({}, {}, {})", k, i,
                                      T[i], u[3 * i], u[3 * i + 1], u[3 * i + 2], temperature(i, k, scheme), ui[0],
                                      ui[1], ui[2]);
        bridge.abort("toy controller: received values differ from the closed form: " + what);
        return what;
      }
    }
    if (scheme == Scheme::serial) bridge.send(sources());
  }
  bridge.finish();
  return "";
}

std::string run_fluid(FluidPeer& bridge, std::vector<double>& T, const Hook& hook,
                      const std::function<void(std::int64_t, std::span<double>)>& tamper) {
  const Scheme scheme = bridge.schema().scheme;
  T.resize(cells);
  for (std::uint64_t i = 0; i < cells; ++i) T[i] = initial_temperature(i);
  while (const auto w = bridge.next_window()) {
    const auto k = static_cast<std::int64_t>(w->index);
    Outbox gas = bridge.outbox();
    gas.set("gas_temperature", T);
    auto u = gas["gas_velocity"];
    for (std::uint64_t i = 0; i < cells; ++i) {
      u[3 * i] = static_cast<double>(i);
      u[3 * i + 1] = -0.5 * static_cast<double>(i);
      u[3 * i + 2] = static_cast<double>(k);
    }
    // Offered but read by nobody: not negotiated, so not in the outbox (absent means absent).
    if (gas.has("gas_pressure")) std::ranges::fill(gas["gas_pressure"], 101325.0);
    if (tamper) tamper(k, u);
    bridge.send(std::move(gas));
    if (hook) hook(k);
    const Fields src = bridge.receive();
    const auto q = src["heat_source"].values();
    const auto phi = src["solid_volume_fraction"].values();
    for (std::uint64_t i = 0; i < cells; ++i) {
      if (q[i] != heat_source(i, k - lag(scheme)) || phi[i] != solid_fraction(i)) {
        const auto what = fmt::format("window {} cell {}: q = {}, phi = {}, expected {} and {}", k, i, q[i], phi[i],
                                      heat_source(i, k - lag(scheme)), solid_fraction(i));
        bridge.abort("toy fluid: received sources differ from the closed form: " + what);
        return what;
      }
      T[i] += 0.5 * q[i];
    }
  }
  return "";
}

}  // namespace kiln::bridge::toy
