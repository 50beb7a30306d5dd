#!/usr/bin/python3
"""The figures of cases/plots on hand-made run folders (issue 13, item 13):

- an inflow scene, where the first outputs hold no particle: drying.png and zones.png must leave those
  outputs out instead of drawing a mean temperature of 0 K, and their +-1 std bands must stay inside
  the physical range (moisture >= 0);
- the title says which scene it is (the first sentence of the scene's comment), not only the folder;
- the drying-rate axis says it is the rate of all particles together (of the zone's, per zone);
- krischer.png: the drying rate -dX/dt against the moisture X, checked against a closed form: two
  particles losing water at constant rates r1, r2 give X(t) = (W0 - (r1 + r2) t) / (m1 + m2) and
  -dX/dt = (r1 + r2) / (m1 + m2) at every X.

Usage: test_plots.py WORK_DIR
"""
import pathlib
import shutil
import sys
import unittest

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "cases" / "plots"))
import figure  # noqa: E402

WORK = pathlib.Path(sys.argv.pop(1) if len(sys.argv) > 1 else "/tmp/kiln_test_plots").resolve()
SCENE = """# Hand-made inflow scene: wet beads enter a riser after the start. More words that follow.
[run]
mode = "coupled"
[drying]
model = "constant_rate"
[material]
critical_moisture_dry_basis = 0.1
"""
EMPTY_ROWS = 3  # the first outputs: no particle yet


def captured(module, run_dir):
    """The matplotlib figure module.plot draws for run_dir (figure.save is wrapped to keep it)."""
    kept = {}
    original = figure.save

    def keep(fig, *args, **kwargs):
        kept["fig"] = fig
        return original(fig, *args, **kwargs)

    figure.save = keep
    try:
        module.plot(run_dir, "")
    finally:
        figure.save = original
    return kept["fig"]


def line(fig, label, axis=""):
    """The panel (its y label holds `axis`) and the y values of its curve labelled `label`."""
    for ax in fig.axes:
        if axis not in ax.get_ylabel():
            continue
        for ln in ax.get_lines():
            if ln.get_label() == label:
                return ax, np.asarray(ln.get_ydata(), dtype=float)
    raise AssertionError(f"no curve labelled {label!r}")


def band_bottoms(ax):
    return [float(np.min(c.get_paths()[0].vertices[:, 1])) for c in ax.collections if c.get_paths()]


def inflow_run(name):
    run = WORK / name
    shutil.rmtree(run, ignore_errors=True)
    run.mkdir(parents=True)
    (run / "scene.toml").write_text(SCENE)
    t = np.arange(10) * 0.1
    n = np.where(np.arange(10) < EMPTY_ROWS, 0, 20)
    T = np.where(n > 0, 300.0 + t, 0.0)
    wb = np.where(n > 0, 0.01, 0.0)
    rows = ["time_s,T_mean_K,T_std_K,moisture_wb_mean,moisture_wb_std,drying_rate_kg_per_s,n_wet_surface,"
            "n_receding_core,n_dry,gas_temperature_K,gas_vapour_mass_fraction"]
    rows += [f"{t[k]},{T[k]},{2.0 if n[k] else 0},{wb[k]},{0.05 if n[k] else 0},{1e-6 * bool(n[k])},{n[k]},0,0,"
             f"{320.0 if n[k] else 0},0.01" for k in range(10)]
    (run / "summary.csv").write_text("\n".join(rows) + "\n")
    zrows = ["time_s,zone,particles,T_mean_K,T_std_K,moisture_wb_mean,moisture_wb_std,drying_rate_kg_per_s"]
    zrows += [f"{t[k]},bottom,{n[k]},{T[k]},{2.0 if n[k] else 0},{wb[k]},{0.05 if n[k] else 0},{1e-6 * bool(n[k])}"
              for k in range(10)]
    (run / "zones.csv").write_text("\n".join(zrows) + "\n")
    return run


class InflowFigures(unittest.TestCase):
    def check(self, fig, mean_label, moisture_label, rate_words):
        ax, T = line(fig, mean_label, "temperature")
        self.assertTrue(np.all(np.isnan(T[:EMPTY_ROWS])), f"outputs without particles drawn at {T[:EMPTY_ROWS]}")
        self.assertGreater(np.nanmin(T), 250.0)
        ax, _ = line(fig, moisture_label, "moisture")
        self.assertGreaterEqual(min(band_bottoms(ax)), 0.0, "the moisture band goes below 0")
        title = fig._suptitle.get_text() if fig._suptitle else ""
        self.assertIn("Hand-made inflow scene: wet beads enter a riser after the start.", title)
        labels = " ".join(a.get_ylabel().replace("\n", " ") for a in fig.axes)
        self.assertIn(rate_words, labels)

    def test_drying_png(self):
        import drying_curves
        self.check(captured(drying_curves, inflow_run("inflow_drying")), "mean particle T", "mean moisture",
                   "drying rate of all particles together")

    def test_zones_png(self):
        import zone_curves
        self.check(captured(zone_curves, inflow_run("inflow_zones")), "bottom (20 particles)", "bottom (20 particles)",
                   "drying rate of the zone's particles together")


class KrischerCurve(unittest.TestCase):
    def test_constant_rates_give_a_flat_curve_at_the_closed_form(self):
        import krischer_curve
        run = WORK / "krischer"
        shutil.rmtree(run, ignore_errors=True)
        run.mkdir(parents=True)
        (run / "scene.toml").write_text(SCENE.replace('mode = "coupled"', 'mode = "prescribed_gas"'))
        t = np.arange(11) * 10.0
        dry = np.array([1e-5, 2e-5])
        w0, r = np.array([4e-6, 6e-6]), np.array([2e-8, 3e-8])  # kg, kg/s
        water = w0[None, :] - r[None, :] * t[:, None]
        with h5py.File(run / "particles.h5", "w") as f:
            f["time_s"] = t.reshape(-1, 1)
            f["series/moisture_kg"] = water
            f["particles/dry_mass_kg"] = dry
        fig = captured(krischer_curve, run)
        ax, rate = line(fig, "batch")
        batch = next(ln for ln in ax.get_lines() if ln.get_label() == "batch")
        want_rate = r.sum() / dry.sum() * 1e3  # g water / (kg dry s)
        x_end = (w0.sum() - r.sum() * t) / dry.sum()
        want_x = 0.5 * (x_end[1:] + x_end[:-1])
        np.testing.assert_allclose(rate, want_rate, rtol=1e-12)
        np.testing.assert_allclose(np.asarray(batch.get_xdata(), dtype=float), want_x, rtol=1e-12)
        self.assertTrue((run / "krischer.png").exists())
        self.assertIn("critical moisture 0.1 kg/kg (scene)", [ln.get_label() for ln in ax.get_lines()])


if __name__ == "__main__":
    unittest.main(verbosity=2)
