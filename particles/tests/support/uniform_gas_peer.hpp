#pragma once
// A fluid peer for coupled-run tests: serves the same uniform gas to every cell in every window and
// integrates what it receives (sum over cells and windows of source x V_cell x dT), as an independent
// check of the particle side's books. Runs on a thread of the test (or in a forked child that dies).
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "kiln/bridge/fluid_peer.hpp"

namespace kiln::particles::testing {

struct UniformGas {
  double temperature_K = 373.15;
  double vapour_mass_fraction = 0.0;
  double velocity[3] = {1.0, 0.0, 0.0};  // m/s
  double density = 0.95, viscosity = 2.2e-5, pressure = 101325.0;
};

struct PeerReport {
  bridge::Schema schema;
  int windows = 0;
  double volume_time = 0, heat_J = 0, vapour_kg = 0, vapour_enthalpy_J = 0;
  double momentum[3] = {0, 0, 0};  // N s into the gas: V dT (explicit - beta u_g)
  std::string error;
};

inline PeerReport serve_uniform_gas(const std::string& endpoint, const bridge::CartesianBlock& cells, const UniformGas& g,
                                    int die_in_window = -1) {
  PeerReport r;
  try {
    bridge::FluidPeer f({.endpoint = endpoint, .code_name = "uniform-gas", .connect_timeout_s = 30,
                         .liveness = {0.2, 3.0, 60.0}, .exit_grace_s = -1});
    f.connect({bridge::catalogue_fields({"gas_velocity", "gas_pressure_gradient", "gas_temperature",
                                         "vapour_mass_fraction", "gas_density", "gas_viscosity", "gas_pressure"}),
               bridge::catalogue_reads({"solid_volume_fraction", "drag_coefficient", "drag_momentum_explicit",
                                        "heat_source", "vapour_source", "vapour_enthalpy_source"},
                                       bridge::Need::optional)},
              cells);
    r.schema = f.schema();
    const double V = cells.spacing[0] * cells.spacing[1] * cells.spacing[2];
    while (auto w = f.next_window()) {
      if (static_cast<int>(w->index) == die_in_window) ::_exit(9);  // dies without a word (forked child)
      bridge::Outbox out = f.outbox();
      auto fill = [&](std::string_view name, auto value) {
        if (!out.has(name)) return;
        auto v = out[name];
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = value(i);
      };
      fill("gas_velocity", [&](std::size_t i) { return g.velocity[i % 3]; });
      fill("gas_pressure_gradient", [](std::size_t) { return 0.0; });
      fill("gas_temperature", [&](std::size_t) { return g.temperature_K; });
      fill("vapour_mass_fraction", [&](std::size_t) { return g.vapour_mass_fraction; });
      fill("gas_density", [&](std::size_t) { return g.density; });
      fill("gas_viscosity", [&](std::size_t) { return g.viscosity; });
      fill("gas_pressure", [&](std::size_t) { return g.pressure; });
      f.send(std::move(out));
      const bridge::Fields src = f.receive();
      const double vdt = V * w->dT;
      auto integrate = [&](std::string_view name, double& total) {
        if (!src.has(name)) return;
        for (double x : src[name].values()) total += x * vdt;
      };
      integrate("solid_volume_fraction", r.volume_time);
      integrate("heat_source", r.heat_J);
      integrate("vapour_source", r.vapour_kg);
      integrate("vapour_enthalpy_source", r.vapour_enthalpy_J);
      if (src.has("drag_coefficient")) {
        const auto beta = src["drag_coefficient"].values();
        const auto e = src["drag_momentum_explicit"].values();
        for (std::size_t c = 0; c < beta.size(); ++c)
          for (int k = 0; k < 3; ++k) r.momentum[k] += (e[3 * c + k] - beta[c] * g.velocity[k]) * vdt;
      }
      ++r.windows;
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace kiln::particles::testing
