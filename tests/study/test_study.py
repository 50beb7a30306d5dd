#!/usr/bin/python3
"""kiln study on small prescribed-gas scenes (ctest study.runner).

The physics oracle: a dry 3 mm bead heating from 300 K in still air at 302 K (Nu = 2, h = 2 k / d)
follows T(t) = T_g - (T_g - T_0) exp(-t / tau), tau = rho c d^2 / (12 k), with the conductivity of
air at the mean film temperature from IAPWS (Lemmon et al. 2000, python3-iapws), not from kiln;
over 2 K the conductivity changes by 0.2 %, so the exponential holds to about 1e-5 K here.
"""
import csv
import math
import os
import pathlib
import shutil
import subprocess
import sys
import unittest

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("KILN_BUILD", ROOT / "build"))
WORK = pathlib.Path(os.environ.get("KILN_TEST_WORK", "/tmp/kiln_study_test"))
STUDY = ROOT / "cases" / "runner" / "kiln_study.py"

T0, TG, D, RHO, CP = 300.0, 302.0, 3e-3, 1200.0, 900.0

HEATING = f"""# A dry bead heating in still air (the lumped-heating oracle)
[run]
mode = "prescribed_gas"
end_time_s = 120.0
window_s = 4.0

[prescribed_gas]
temperature_K = {TG}

[particles]
count = 1
diameter_m = {D}
temperature_K = {T0}

[material]
dry_density_kg_per_m3 = {RHO}
solid_heat_capacity_J_per_kgK = {CP}

[heat_transfer]
model = "ranz_marshall"

[integrator]
model = "implicit_euler"
step_s = 1.0
"""

DRYING = """# A wet bead in hot air, in one window of 400 s
[run]
mode = "prescribed_gas"
end_time_s = 400.0
window_s = 400.0

[prescribed_gas]
temperature_K = 373.15
relative_humidity = 0.01
slip_speed_m_per_s = 0.5

[particles]
count = 1
diameter_m = 3.0e-3
temperature_K = 293.15
moisture_dry_basis = 0.40

[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
porosity = 0.5
critical_moisture_dry_basis = 0.20

[heat_transfer]
model = "ranz_marshall"

[drying]
model = "receding_core"
crust_porosity = 0.3

[integrator]
model = "cvode"
rtol = 1e-6
"""


def oracle_temperature(t):
    from iapws.humidAir import Air
    k = Air(T=0.5 * (T0 + TG), P=0.101325).k
    tau = RHO * CP * D * D / (12.0 * k)
    return TG - (TG - T0) * np.exp(-np.asarray(t) / tau)


def study(name, scene_text, *args):
    folder = WORK / name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    scene = folder / "scene.toml"
    scene.write_text(scene_text)
    done = subprocess.run([sys.executable, str(STUDY), "--build", str(BUILD), str(scene), "--out",
                           str(folder / "study"), "--jobs", "2", *args], capture_output=True, text=True)
    return done, folder / "study"


def table(out):
    with open(out / "study.csv", newline="") as f:
        return list(csv.DictReader(f))


def summary(run_dir):
    return np.genfromtxt(run_dir / "summary.csv", delimiter=",", names=True)


class ImplicitEulerStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.done, cls.out = study("steps", HEATING, "--vary", "integrator.step_s=4,2,1,0.5", "--metric",
                                  "temperature_mean_linf", "--tolerance", "0.02")
        cls.rows = table(cls.out) if cls.done.returncode == 0 else []

    def test_runs_every_setting_and_names_the_smallest_step_the_reference(self):
        self.assertEqual(self.done.returncode, 0, self.done.stderr)
        self.assertEqual([r["integrator.step_s"] for r in self.rows], ["4", "2", "1", "0.5"])
        self.assertEqual([r["reference"] for r in self.rows], ["", "", "", "yes"])
        self.assertTrue(all(r["status"] == "ok" for r in self.rows))
        for r in self.rows:
            self.assertGreater(float(r["wall_s"]), 0)
            self.assertGreater(float(r["peak_memory_MB"]), 1)
        # each run's scene is written with its override
        scene = (self.out / "scenes" / "run_002.toml").read_text()
        self.assertIn("step_s = 2", scene)
        self.assertTrue((self.out / "pareto.png").stat().st_size > 1000)

    def test_error_is_zero_at_the_reference_and_first_order_in_the_step(self):
        e = [float(r["temperature_mean_linf"]) for r in self.rows]
        self.assertEqual(e[3], 0.0)
        # implicit Euler is first order: the global error is C h + O(h^2), so against the run at 0.5 s
        # the errors go as (h - 0.5): (4 - 0.5) / (2 - 0.5) = 2.3, (2 - 0.5) / (1 - 0.5) = 3
        self.assertGreater(e[0], e[1])
        self.assertGreater(e[1], e[2])
        self.assertGreater(e[2], 0.0)
        self.assertTrue(1.6 < e[0] / e[1] < 3.2, e)
        self.assertTrue(2.0 < e[1] / e[2] < 4.0, e)

    def test_the_finest_run_approaches_the_analytical_solution(self):
        errors = []
        for name in ("run_001", "run_004"):
            s = summary(self.out / "runs" / name)
            errors.append(float(np.max(np.abs(s["T_mean_K"] - oracle_temperature(s["time_s"])))))
        coarse, fine = errors
        self.assertLess(fine, 0.005 * (TG - T0), errors)  # h = 0.5 s against tau = 30.6 s
        self.assertGreater(coarse, 4 * fine, errors)
        # the study's error of the coarse run is its distance from the oracle, up to the reference's own
        study_error = float(self.rows[0]["temperature_mean_linf"])
        self.assertLess(abs(study_error - coarse), fine + 1e-9, (study_error, errors))

    def test_recommends_the_cheapest_setting_within_the_tolerance(self):
        e = {r["run"]: float(r["temperature_mean_linf"]) for r in self.rows}
        text = (self.out / "study.md").read_text()
        line = [ln for ln in text.splitlines() if ln.startswith("Recommendation:")][0]
        chosen = line.split()[1]
        self.assertLessEqual(e[chosen], 0.02)
        wall = {r["run"]: float(r["wall_s"]) for r in self.rows}
        self.assertEqual(chosen, min((r for r in e if e[r] <= 0.02), key=wall.get))


class NamedReference(unittest.TestCase):
    def test_a_reference_outside_the_matrix_is_run_as_its_own_row(self):
        done, out = study("named", HEATING, "--vary", "integrator.step_s=4,2", "--reference", "integrator.step_s=0.25")
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = table(out)
        self.assertEqual([(r["integrator.step_s"], r["reference"]) for r in rows], [("4", ""), ("2", ""), ("0.25", "yes")])
        self.assertEqual(float(rows[2]["temperature_mean_linf"]), 0.0)
        self.assertGreater(float(rows[0]["temperature_mean_linf"]), float(rows[1]["temperature_mean_linf"]))

    def test_a_table_value_switches_the_integrator(self):
        done, out = study("tables", HEATING, "--vary",
                          'integrator={model="implicit_euler",step_s=2},{model="cvode",rtol=1e-9}',
                          "--reference", 'integrator={model="cvode",rtol=1e-9}')
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = table(out)
        self.assertEqual([r["reference"] for r in rows], ["", "yes"])
        s = summary(out / "runs" / "run_002")
        self.assertLess(np.max(np.abs(s["T_mean_K"] - oracle_temperature(s["time_s"]))), 1e-3)


class FailingSetting(unittest.TestCase):
    def test_a_failing_run_is_a_row_with_its_error_and_the_study_goes_on(self):
        done, out = study("failing", DRYING, "--vary", "integrator.max_steps_per_window=10,100000", "--reference",
                          "integrator.max_steps_per_window=100000", "--moisture", "0.05")
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = table(out)
        self.assertEqual([r["status"] for r in rows], ["failed", "ok"])
        self.assertIn("CV_TOO_MUCH_WORK", rows[0]["error"])
        self.assertEqual(len(rows[0]["error"].splitlines()), 1)
        self.assertIn("run_001", done.stderr)
        self.assertGreater(float(rows[1]["time_to_moisture_s"]), 0)

    def test_a_failing_reference_ends_the_study_with_status_1(self):
        done, _ = study("failing_ref", DRYING, "--vary", "integrator.max_steps_per_window=10,100000", "--reference",
                        "integrator.max_steps_per_window=10")
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("the reference run_001", done.stderr)


class StudyTable(unittest.TestCase):
    def test_a_study_table_in_the_scene_is_a_study(self):
        text = HEATING + '\n[study]\nvary = { "integrator.step_s" = [2.0, 1.0] }\nmetrics = ["temperature_mean_l2"]\n'
        done, out = study("table", text)
        self.assertEqual(done.returncode, 0, done.stderr)
        rows = table(out)
        self.assertEqual([r["reference"] for r in rows], ["", "yes"])
        self.assertGreater(float(rows[0]["temperature_mean_l2"]), 0)

    def test_the_solver_accepts_a_scene_with_a_study_table(self):
        folder = WORK / "check"
        folder.mkdir(parents=True, exist_ok=True)
        scene = folder / "scene.toml"
        scene.write_text(HEATING + '\n[study]\nvary = { "integrator.step_s" = [2.0, 1.0] }\n')
        done = subprocess.run([str(BUILD / "particles" / "kiln-particles"), str(scene), "--check"],
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)


class BadInput(unittest.TestCase):
    def refused(self, *args, scene=HEATING, expect=""):
        done, _ = study("bad", scene, *args)
        self.assertEqual(done.returncode, 2, done.stderr)
        lines = [ln for ln in done.stderr.splitlines() if ln.startswith("kiln: error:")]
        self.assertEqual(len(lines), 1, done.stderr)
        self.assertIn(expect, lines[0])
        self.assertFalse((WORK / "bad" / "study" / "study.csv").exists())

    def test_unknown_key(self):
        self.refused("--vary", "integrator.step_ss=1,2", expect="step_ss")

    def test_unknown_key_of_a_table_the_mode_does_not_read(self):
        self.refused("--vary", "fluid.grid.cells=[4,4,1],[8,8,1]", expect="fluid")

    def test_empty_value(self):
        self.refused("--vary", "integrator.step_s=1,,2", expect="empty value")

    def test_no_values(self):
        self.refused("--vary", "integrator.step_s", expect="KEY=V1,V2")

    def test_repeated_value(self):
        self.refused("--vary", "integrator.step_s=1,1.0", expect="twice")

    def test_not_a_value(self):
        self.refused("--vary", "integrator.step_s=1,2 s", expect="2 s")

    def test_nothing_to_vary(self):
        self.refused(expect="nothing to vary")

    def test_unknown_metric(self):
        self.refused("--vary", "integrator.step_s=1,2", "--metric", "moisture", expect="unknown metric")

    def test_unknown_study_key(self):
        self.refused(scene=HEATING + "\n[study]\nvari = 1\n", expect="vari")


if __name__ == "__main__":
    unittest.main()
