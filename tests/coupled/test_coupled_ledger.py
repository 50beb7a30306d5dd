#!/usr/bin/python3
"""The cross-process ledger check (cases/runner/coupled_ledger.py) on books made up by hand.

The books below are built from conservation arithmetic chosen here (not from any solver): the
particles take 20 J from the gas, get 0.5 J of wall heat and lose 6 mg of water carrying 15.6 J;
the gas has an inflow, an outflow and a wall. A consistent pair must pass; each single leak must
be caught and named by the link it breaks; the parallel scheme's last window in transit is not a
leak. Run: /usr/bin/python3 -m unittest -v test_coupled_ledger   (from tests/coupled/)
"""
import csv
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "cases" / "runner"))
import coupled_ledger  # noqa: E402

PARTICLE_COLUMNS = ["time_s", "particles", "particle_enthalpy_J", "particle_water_kg", "particle_enthalpy_change_J",
                    "heat_from_gas_J", "external_heat_J", "vapour_enthalpy_J", "energy_residual_J", "water_lost_kg",
                    "vapour_released_kg", "water_residual_kg", "heat_to_gas_sent_J", "vapour_sent_kg",
                    "vapour_enthalpy_sent_J"]
FLUID_COLUMNS = ["windows", "time_s", "energy_in_J", "energy_out_J", "energy_wall_J", "energy_source_J",
                 "energy_stored_J", "vapour_in_kg", "vapour_out_kg", "vapour_source_kg", "vapour_stored_kg",
                 "heat_received_J", "vapour_received_kg", "vapour_enthalpy_received_J", "heat_in_solid_cells_J",
                 "vapour_in_solid_cells_kg", "mass_in_kg", "mass_out_kg", "mass_source_kg", "mass_stored_kg"]


def books(transit_heat_J=0.0, transit_vapour_kg=0.0, transit_hv_J=0.0):
    """A consistent pair of final rows; the transit terms were exchanged by the particles but not
    yet applied by the gas (parallel scheme)."""
    q_gas, q_ext, h_v, water = 20.0, 0.5, 15.6, 6.0e-6            # to the particles, J and kg
    heat_sent, vap_sent, hv_sent = -q_gas + transit_heat_J, water - transit_vapour_kg, h_v - transit_hv_J
    p = {"time_s": 400.0, "particles": 1, "particle_enthalpy_J": 1.0, "particle_water_kg": 1e-6,
         "particle_enthalpy_change_J": q_gas + q_ext - h_v, "heat_from_gas_J": q_gas, "external_heat_J": q_ext,
         "vapour_enthalpy_J": h_v, "energy_residual_J": 0.0, "water_lost_kg": water, "vapour_released_kg": water,
         "water_residual_kg": 0.0, "heat_to_gas_sent_J": heat_sent, "vapour_sent_kg": vap_sent,
         "vapour_enthalpy_sent_J": hv_sent}
    e_in, e_out, wall, e0 = 116000.0, 115990.0, -3.0, 86.0
    e_src = heat_sent + hv_sent
    v_in, v_out, v0 = 0.03, 0.0300042, 7.0e-6
    m_in, m_out, m0 = 4.6, 4.6 + 5.0e-6, 1.1
    f0 = {c: 0.0 for c in FLUID_COLUMNS}
    f0.update(energy_stored_J=e0, vapour_stored_kg=v0, mass_stored_kg=m0)
    f1 = {"windows": 400, "time_s": 400.0, "energy_in_J": e_in, "energy_out_J": e_out, "energy_wall_J": wall,
          "energy_source_J": e_src, "energy_stored_J": e0 + e_in - e_out + wall + e_src, "vapour_in_kg": v_in,
          "vapour_out_kg": v_out, "vapour_source_kg": vap_sent, "vapour_stored_kg": v0 + v_in - v_out + vap_sent,
          "heat_received_J": heat_sent, "vapour_received_kg": vap_sent, "vapour_enthalpy_received_J": hv_sent,
          "heat_in_solid_cells_J": 0.0, "vapour_in_solid_cells_kg": 0.0, "mass_in_kg": m_in, "mass_out_kg": m_out,
          "mass_source_kg": vap_sent, "mass_stored_kg": m0 + m_in - m_out + vap_sent}
    return p, [f0, f1]


def write(path, columns, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        for r in rows:
            w.writerow({k: repr(float(v)) for k, v in r.items()})


class LedgerCheck(unittest.TestCase):
    def run_books(self, p, fluid):
        with tempfile.TemporaryDirectory() as d:
            d = pathlib.Path(d)
            early = dict(p, time_s=200.0)  # an earlier row that must not be the one compared
            columns = PARTICLE_COLUMNS + [k for k in p if k not in PARTICLE_COLUMNS]  # the book scales, when given
            write(d / "ledger.csv", columns, [early, p])
            write(d / "balance.csv", FLUID_COLUMNS, fluid)
            code, message = coupled_ledger.run(d)
            with open(d / "ledger_summary.csv", newline="") as f:
                summary = list(csv.DictReader(f))
            return code, message, summary

    def test_consistent_books_close(self):
        code, message, summary = self.run_books(*books())
        self.assertEqual(code, 0, message)
        self.assertEqual({r["status"] for r in summary if r["quantity"] != "mass"}, {"ok"})
        self.assertEqual(len([r for r in summary if r["quantity"] == "water"]), 5)
        self.assertEqual(len([r for r in summary if r["quantity"] == "energy"]), 6)

    def test_parallel_scheme_window_in_transit_is_not_a_leak(self):
        code, message, _ = self.run_books(*books(transit_heat_J=-0.05, transit_vapour_kg=1.5e-8, transit_hv_J=0.04))
        self.assertEqual(code, 0, message)

    def leak(self, edit, link):
        p, fluid = books()
        edit(p, fluid[-1])
        code, message, summary = self.run_books(p, fluid)
        self.assertEqual(code, coupled_ledger.EXIT_LEAK, message)
        self.assertIn(link, message)
        return summary

    def test_vapour_lost_on_the_bridge(self):
        self.leak(lambda p, f: f.update(vapour_received_kg=f["vapour_received_kg"] * (1 + 1e-6)),
                  "water leaks at particles -> gas")

    def test_particles_lose_water_that_never_evaporated(self):
        self.leak(lambda p, f: p.update(water_lost_kg=p["water_lost_kg"] * (1 + 1e-6)), "water leaks at particles' books")

    def test_gas_applies_less_vapour_than_it_received(self):
        self.leak(lambda p, f: f.update(vapour_source_kg=f["vapour_source_kg"] * (1 - 1e-6)), "water leaks at gas source")

    def test_gas_vapour_store_drifts(self):
        # 1 ug in 30 g of boundary flow: 3e-8 relative
        self.leak(lambda p, f: f.update(vapour_stored_kg=f["vapour_stored_kg"] + 1e-9), "water leaks at gas books")

    def test_heat_lost_on_the_bridge(self):
        self.leak(lambda p, f: f.update(heat_received_J=f["heat_received_J"] * (1 + 1e-6)),
                  "energy leaks at particles -> gas (heat)")

    def test_vapour_enthalpy_lost_on_the_bridge(self):
        self.leak(lambda p, f: f.update(vapour_enthalpy_received_J=f["vapour_enthalpy_received_J"] + 1e-5),
                  "energy leaks at particles -> gas (vapour enthalpy)")

    def test_particle_enthalpy_drifts(self):
        self.leak(lambda p, f: p.update(particle_enthalpy_change_J=p["particle_enthalpy_change_J"] + 1e-6),
                  "energy leaks at particles' books")

    def test_gas_energy_store_drifts(self):
        # 0.01 J in 116 kJ of boundary flow: 9e-8 relative, above 1e-8
        self.leak(lambda p, f: f.update(energy_stored_J=f["energy_stored_J"] + 0.01), "energy leaks at gas books")

    def still_gas(self, drift_J):
        """No energy exchange at all (a scene without heat transfer): the gas holds 5e4 J relative to
        298.15 K and every flow is zero; the store changes only by drift_J."""
        p, fluid = books()
        for k in ("particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J", "vapour_enthalpy_J",
                  "heat_to_gas_sent_J", "vapour_enthalpy_sent_J"):
            p[k] = 0.0
        for f in fluid:
            f.update(energy_in_J=0.0, energy_out_J=0.0, energy_wall_J=0.0, energy_source_J=0.0, heat_received_J=0.0,
                     vapour_enthalpy_received_J=0.0, energy_stored_J=5.0e4)
        fluid[-1]["energy_stored_J"] += drift_J
        return self.run_books(p, fluid)

    def test_round_off_in_a_still_gas_store_is_not_a_leak(self):
        code, message, _ = self.still_gas(2e-11)  # 4e-16 of the holding: round-off of a sum over cells
        self.assertEqual(code, 0, message)

    def test_drift_of_a_still_gas_store_is_a_leak(self):
        code, message, _ = self.still_gas(1e-3)  # 2e-8 of the holding
        self.assertEqual(code, coupled_ledger.EXIT_LEAK, message)
        self.assertIn("energy leaks at gas books", message)

    def hot_particles(self, drift_J):
        """10 million particles at 1000 K hold 2e9 J relative to 298.15 K (energy_book_scale_J of
        ledger.csv: what their books hold and move); their enthalpy change, a difference of two such
        sums, is drift_J off the 20 J exchanged."""
        p, fluid = books()
        p.update(particle_enthalpy_J=2.0e9, energy_book_scale_J=4.0e9)
        p["particle_enthalpy_change_J"] += drift_J
        return self.run_books(p, fluid)

    def test_round_off_of_the_particles_holdings_is_not_a_leak(self):
        # Issue 13, item 4: two roundings of 2e9 J are 9e-7 J, 4e-8 of the 20 J exchanged; it is
        # 2e-16 of what the particle books hold and move
        code, message, _ = self.hot_particles(9e-7)
        self.assertEqual(code, 0, message)

    def test_drift_of_the_particles_holdings_is_a_leak(self):
        code, message, _ = self.hot_particles(100.0)  # 2.5e-8 of the book's scale
        self.assertEqual(code, coupled_ledger.EXIT_LEAK, message)
        self.assertIn("energy leaks at particles' books", message)

    def test_gas_mass_is_reported_not_enforced(self):
        p, fluid = books()
        fluid[-1]["mass_stored_kg"] += 1e-6
        code, message, summary = self.run_books(p, fluid)
        self.assertEqual(code, 0, message)
        self.assertEqual([r["status"] for r in summary if r["quantity"] == "mass"], ["info"])

    def test_missing_books_are_reported(self):
        with tempfile.TemporaryDirectory() as d:
            code, message = coupled_ledger.run(pathlib.Path(d))
        self.assertEqual(code, coupled_ledger.EXIT_MISSING)
        self.assertIn("ledger.csv", message)

    def test_no_common_time(self):
        p, fluid = books()
        fluid[-1]["time_s"] = 399.0
        with tempfile.TemporaryDirectory() as d:
            d = pathlib.Path(d)
            write(d / "ledger.csv", PARTICLE_COLUMNS, [p])
            write(d / "balance.csv", FLUID_COLUMNS, fluid)
            code, message = coupled_ledger.run(d)
        self.assertEqual(code, coupled_ledger.EXIT_MISSING)
        self.assertIn("no common time", message)


if __name__ == "__main__":
    unittest.main()
