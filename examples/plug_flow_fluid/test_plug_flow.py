#!/usr/bin/python3
"""Tests of the plug-flow model (no bridge): its books close, and its steady states match the
closed-form balances of a heated pipe. Run: /usr/bin/python3 -m unittest -v test_plug_flow
(ctest: plug_flow_fluid.model)."""
import math
import pathlib
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from plug_flow_model import PlugFlow, PlugFlowError, Settings  # noqa: E402

RHO, CP, U, A, L = 1.1, 1010.0, 4.0, 0.005, 2.0  # kg/m3, J/(kg K), m/s superficial, m2, m
M_DOT = RHO * U * A                               # kg/s


def pipe(cells=40, **kw):
    s = dict(cells=cells, length_m=L, area_m2=A, perimeter_m=2 * math.sqrt(math.pi * A), inlet_velocity_m_s=U,
             inlet_temperature_K=420.0, inlet_vapour_mass_fraction=0.01, density_kg_m3=RHO, heat_capacity_J_kgK=CP)
    s.update(kw)
    return PlugFlow(Settings(**s))


def run_to_steady(model, sources, dT=0.02, windows=400, tol=1e-13):
    """Windows until the outlet temperature and humidity stop changing; sources(model) -> kwargs."""
    model.set_initial_solid_fraction(sources(model)["phi"])
    last = None
    for _ in range(windows):
        model.advance(dT, **sources(model))
        now = (model.T[-1], model.Y[-1])
        if last and abs(now[0] - last[0]) < tol * now[0] and abs(now[1] - last[1]) < tol:
            return model
        last = now
    raise AssertionError(f"not steady after {windows} windows: outlet T {model.T[-1]}")


class Books(unittest.TestCase):
    def test_books_close_every_window_with_changing_sources(self):
        rng = np.random.default_rng(7)
        m = pipe(cells=30, wall_heat_transfer_W_m2K=15.0, wall_temperature_K=300.0)
        n = m.s.cells
        m.set_initial_solid_fraction(np.full(n, 0.2))
        worst = 0.0
        for k in range(60):
            phi = np.clip(0.2 + 0.05 * np.sin(0.3 * k + np.arange(n) / 5.0), 0, 0.5)
            src = dict(phi=phi, q=rng.uniform(-3e4, 1e4, n), S_v=rng.uniform(0.0, 0.05, n), q_v=rng.uniform(0, 5e4, n),
                       beta=rng.uniform(0, 100, n), f_axial=rng.uniform(-5, 5, n))
            m.advance(rng.uniform(0.005, 0.05), **src)
            worst = max(worst, m.worst_relative_imbalance())
        b = m.books
        print(f"plug flow books after 60 windows: worst relative imbalance {worst:.2e}; wall heat {b.energy.wall:.4g} J")
        self.assertLess(worst, 1e-12)
        self.assertNotEqual(b.energy.wall, 0.0)
        # what was received is what the equations took (no solid cells in a plug flow)
        self.assertAlmostEqual(b.vapour.source, b.received["vapour_received_kg"], delta=1e-15 * b.vapour.source)
        self.assertAlmostEqual(b.energy.source, b.received["heat_received_J"] + b.received["vapour_enthalpy_received_J"],
                               delta=1e-12 * abs(b.energy.source))
        self.assertAlmostEqual(b.mass.source, b.vapour.source, delta=1e-18)


class BalanceFile(unittest.TestCase):
    def test_balance_rows_carry_the_columns_the_runner_ledger_reads(self):
        sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "cases" / "runner"))
        import coupled_ledger
        from plug_flow_model import BALANCE_COLUMNS, balance_row
        m = pipe(cells=5)
        m.set_initial_solid_fraction(np.full(5, 0.1))
        m.advance(0.01, phi=np.full(5, 0.1), q=np.full(5, -2e3))
        row = dict(zip(BALANCE_COLUMNS, balance_row(m, 0.01, 1)))
        self.assertEqual(len(row), len(balance_row(m, 0.01, 1)))
        self.assertFalse([c for c in coupled_ledger.REQUIRED_FLUID if c not in row])
        self.assertAlmostEqual(row["heat_received_J"], -2e3 * 5 * m.V * 0.01, delta=1e-12)
        self.assertEqual(row["heat_in_solid_cells_J"], 0.0)


class SteadyStates(unittest.TestCase):
    def test_uniform_heat_sink_outlet_temperature_is_the_energy_balance(self):
        # m c_p (T_out - T_in) = q A L for a uniform volumetric heat source q (here a sink)
        q = -4.0e4
        m = run_to_steady(pipe(), lambda m: dict(phi=np.full(m.s.cells, 0.1), q=np.full(m.s.cells, q)))
        expected = 420.0 + q * A * L / (M_DOT * CP)
        print(f"heat sink: outlet {m.T[-1]:.9f} K, energy balance {expected:.9f} K")
        self.assertAlmostEqual(m.T[-1], expected, delta=1e-9 * abs(expected - 420.0))
        # the profile is linear along the pipe: cell i holds the gas that left face i + 1
        faces = 420.0 + q * A * (np.arange(1, m.s.cells + 1) * L / m.s.cells) / (M_DOT * CP)
        self.assertLess(np.abs(m.T - faces).max(), 1e-8)

    def test_vapour_source_outlet_humidity_is_the_mass_balance(self):
        # vapour added to the stream: Y_out = (m_in Y_in + S V) / (m_in + S V)
        S = 0.02
        m = run_to_steady(pipe(), lambda m: dict(phi=np.full(m.s.cells, 0.3), S_v=np.full(m.s.cells, S)))
        added = S * A * L
        expected = (M_DOT * 0.01 + added) / (M_DOT + added)
        print(f"vapour source: outlet Y {m.Y[-1]:.12f}, mass balance {expected:.12f}")
        self.assertAlmostEqual(m.Y[-1], expected, delta=1e-12)
        self.assertAlmostEqual(m.F[-1], M_DOT + added, delta=1e-15)

    def test_evaporation_cools_the_gas_by_the_latent_heat(self):
        # Particles at 298.15 K evaporate S (kg/(m3 s)) taking the latent heat from the gas: they send
        # q = -S h_fg (heat from the gas) and q_v = +S h_fg (the vapour's enthalpy relative to liquid
        # water at 298.15 K, PROTOCOL.md section 5). First law for the stream: the vapour joins at
        # 298.15 K and the gas gives up the latent heat, (m_in + m_v) c_p T'_out = m_in c_p T'_in - m_v h_fg.
        S, h_fg = 2e-3, 2441.676e3  # IAPWS-95 at 298.15 K
        m = run_to_steady(pipe(), lambda m: dict(phi=np.full(m.s.cells, 0.2), q=np.full(m.s.cells, -S * h_fg),
                                                S_v=np.full(m.s.cells, S), q_v=np.full(m.s.cells, S * h_fg)))
        m_v = S * A * L
        expected = 298.15 + (M_DOT * (420.0 - 298.15) - m_v * h_fg / CP) / (M_DOT + m_v)
        print(f"evaporation: outlet {m.T[-1]:.9f} K, first law {expected:.9f} K (inlet 420 K)")
        self.assertAlmostEqual(m.T[-1], expected, delta=1e-6 * (420.0 - expected))
        self.assertLess(m.T[-1], 420.0 - 0.9 * m_v * h_fg / (M_DOT * CP))  # the gas did cool by it

    def test_vapour_at_the_reference_temperature_leaves_the_gas_temperature(self):
        S, h_fg = 2e-3, 2441.676e3
        m = run_to_steady(pipe(inlet_temperature_K=298.15),
                          lambda m: dict(phi=np.full(m.s.cells, 0.2), S_v=np.full(m.s.cells, S), q_v=np.full(m.s.cells, S * h_fg)))
        self.assertLess(np.abs(m.T - 298.15).max(), 1e-9)

    def test_relaxation_to_the_particle_temperature_converges_to_the_exponential(self):
        # q = -H (T - T_p): dT/ds = -H A (T - T_p) / (m c_p), so T_out = T_p + (T_in - T_p) exp(-H A L/(m c_p)).
        # First-order upwind: the error halves when the cells double.
        H, T_p = 2.0e3, 330.0
        exact = T_p + (420.0 - T_p) * math.exp(-H * A * L / (M_DOT * CP))
        errors = []
        for n in (25, 50, 100):
            m = run_to_steady(pipe(cells=n), lambda m: dict(phi=np.full(m.s.cells, 0.2), q=-H * (m.T - T_p)),
                              dT=0.01, windows=3000)
            errors.append(abs(m.T[-1] - exact))
        orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
        print(f"relaxation: exact outlet {exact:.6f} K, errors {errors}, orders {orders}")
        self.assertLess(errors[-1], 0.01 * (420.0 - exact))
        for o in orders:
            self.assertGreater(o, 0.9)
            self.assertLess(o, 1.1)

    def test_drag_pressure_drop_is_the_momentum_balance(self):
        # 0 = -eps dp/ds - beta u with u = U / eps: the pressure falls by beta U L / eps^2
        beta, eps = 500.0, 0.6
        m = pipe(cells=20)
        m.set_initial_solid_fraction(np.full(20, 1 - eps))
        m.advance(0.01, phi=np.full(20, 1 - eps), beta=np.full(20, beta))
        dz = L / 20
        self.assertAlmostEqual(m.pressure()[0] - 101325.0, beta * U / eps**2 * (L - dz / 2), delta=1e-9)
        self.assertAlmostEqual(m.velocity()[7], U / eps, delta=1e-12)


class Errors(unittest.TestCase):
    def test_a_heat_sink_larger_than_the_stream_is_a_clear_error(self):
        m = pipe(cells=10)
        m.set_initial_solid_fraction(np.zeros(10))
        with self.assertRaisesRegex(PlugFlowError, "gas temperature reached"):
            m.advance(0.5, phi=np.zeros(10), q=np.full(10, -1e8))

    def test_a_solid_fraction_falling_faster_than_the_inflow_fills_is_refused(self):
        m = pipe(cells=10)
        m.set_initial_solid_fraction(np.full(10, 0.6))
        with self.assertRaisesRegex(PlugFlowError, "backwards out of cell 0"):
            m.advance(1e-4, phi=np.zeros(10))


class Scene(unittest.TestCase):
    SCENE = """
[run]
mode = "coupled"
end_time_s = 1.0
window_s = 0.01
[coupling]
scheme = "parallel"
[fluid.plug_flow]
axis = "-y"
length_m = 2.0
width_m = 0.1
depth_m = 0.05
cells = 8
[fluid.plug_flow.inlet]
superficial_velocity_m_s = 3.0
temperature_K = 400.0
"""

    def config(self, text):
        import plug_flow
        with tempfile.TemporaryDirectory() as d:
            path = pathlib.Path(d) / "scene.toml"
            path.write_text(text)
            return plug_flow.Config(path, pathlib.Path(d) / "out"), plug_flow

    def test_a_column_is_a_block_and_flows_the_way_the_axis_says(self):
        cfg, pf = self.config(self.SCENE)
        cells = pf.Cells(cfg)
        self.assertEqual(cells.layout.counts, [1, 8, 1])
        self.assertEqual(cells.layout.origin, [-0.05, -2.0, -0.025])
        self.assertEqual(list(cells.order), list(range(7, -1, -1)))  # the inlet is the top block cell
        self.assertAlmostEqual(cfg.settings.density_kg_m3, 101325 * 0.0289647 / (8.314462618 * 400.0))
        self.assertTrue(cfg.endpoint.endswith("/out/kiln-bridge.sock"))

    def test_a_pipe_is_a_cloud_of_cell_volumes_that_fill_the_pipe(self):
        # the particle side divides every source by these volumes (m3): they must add up to A L
        scene = self.SCENE.replace("width_m = 0.1\ndepth_m = 0.05", "diameter_m = 0.02")
        cfg, pf = self.config(scene)
        cells = pf.Cells(cfg)
        volumes = cells.layout.volumes
        self.assertEqual(len(volumes), 8)
        self.assertAlmostEqual(float(np.sum(volumes)), math.pi * 0.02 ** 2 / 4 * 2.0, delta=1e-15)
        self.assertAlmostEqual(float(volumes[0]), math.pi * 0.02 ** 2 / 4 * 2.0 / 8, delta=1e-16)
        self.assertAlmostEqual(float(cells.centres[0][1]), -0.125)  # axis -y, 8 cells of 0.25 m from y = 0

    def test_an_unknown_key_names_the_table_and_the_key(self):
        import plug_flow
        with self.assertRaisesRegex(plug_flow.SceneError, r"\[fluid.plug_flow.inlet\] temperatur_K: unknown key"):
            self.config(self.SCENE.replace("temperature_K = 400.0", "temperature_K = 400.0\ntemperatur_K = 3.0"))


if __name__ == "__main__":
    unittest.main()
