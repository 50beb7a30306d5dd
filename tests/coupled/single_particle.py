#!/usr/bin/python3
"""cases/single_particle_coupled through the runner against the prescribed-gas oracle.

  run          run the coupled scene with the runner into WORK/coupled (fixture)
  prescribed   run cases/single_particle/scene.toml with kiln-particles alone into WORK/prescribed
  compare      the coupled particle's moisture and temperature curves against the prescribed-gas run
  outputs      run.xmf against its HDF5 files, the cross-process ledger, the plots, the probes
  parallel     the parallel scheme stopped at 100 s, while the particle still dries: the last
               window's sources are still in transit (sent with the next WINDOW, which never
               comes), and the books across both processes must close with them counted

The oracle: the same particle, same models and integrator, in a gas held at the inlet state
(373.15 K, 1 % relative humidity, 0.5 m/s). In the coupled run the particle sits in a 30 mm cell of
a gas stream of 0.5 m/s; the cell's gas is what it sees, and the cell's gas is cooled and
humidified by the particle itself. That is the coupling error, and it is bounded by hand (ideal
mixing in the particle's cell, upwind outflow):
  gas through the cell   m = rho u A = 0.946 kg/m3 * 0.5 m/s * (0.03 m)^2 = 4.3e-4 kg/s, m c_p = 0.43 W/K
  heat to the particle   Q = h A dT <= (Nu = 2 + 0.6 Re^0.5 Pr^1/3 = 6.3 at Re = 65) * 0.031 W/mK / 3 mm
                           * pi (3 mm)^2 * (373 - 293 K) = 0.15 W  (largest at the start)
  gas cooled by          dT_gas = Q / (m c_p) <= 0.35 K, 0.5 % of the 67 K wet-bulb depression
  gas humidified by      dY = (Q / 2.4e6 J/kg) / m <= 1.5e-4, 0.6 % of the 0.026 surface-gas difference
So the coupled particle dries up to ~0.6 % slower, and its temperature differs by less than
dT_gas, plus what being up to 0.6 % late does where its temperature changes fast (the final heating
after dry-out, ~0.8 K/s): |dT/dt| x 0.6 % of t. Tolerances (twice the bounds): particle temperature
within 0.7 K + |dT/dt| x 1.2 % of t at every output, moisture within 1.2 % of the initial wet-basis
moisture, and the coupled particle never ahead of the oracle on average (it must dry slower, not
faster). The bounds hold only because the box gas barely
changes: this is not a tolerance for arbitrary coupled scenes.

Usage: single_particle.py BUILD_DIR WORK_DIR {run,prescribed,compare,outputs,parallel}
"""
import argparse
import csv
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np

import check_xdmf
import harness

ROOT = harness.ROOT
T_TOL_K = 0.7
LATE_TOL = 0.012  # of the elapsed time: how late the coupled particle may be
MOISTURE_TOL = 0.012  # of the initial wet-basis moisture


def summary(path):
    return np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))


def run(build, work):
    """The runner must finish, and show its progress (simulated time, windows/s, time left)."""
    out = harness.fresh(work / "coupled")
    code, stderr, wall = harness.run_runner(build, harness.COUPLED_SCENE, out, "--progress-s", "0.5")
    print(stderr[-3000:])
    print(f"coupled run: status {code}, {wall:.1f} s")
    progress = [line for line in stderr.splitlines()
                if re.match(r"kiln: t = [0-9.e+]+ s of 400 s \(.*%\), [0-9.e+]+ windows/s, .* s left; fluid at t = ", line)]
    if not progress:
        print("FAIL: no progress line from the runner")
    return 0 if code == 0 and progress else 1


def prescribed(build, work):
    out = harness.fresh(work / "prescribed")
    code = subprocess.run([str(build / "particles" / "kiln-particles"), str(ROOT / "cases/single_particle/scene.toml"),
                           "--out", str(out), "--threads", "1", "--log-level", "warn"], env=harness.environment()).returncode
    return 0 if code == 0 else 1


def compare(work):
    c, p = summary(work / "coupled" / "summary.csv"), summary(work / "prescribed" / "summary.csv")
    if c.shape != p.shape or not np.allclose(c["time_s"], p["time_s"]):
        sys.exit(f"output times differ: {c.shape} vs {p.shape}")
    dT = c["T_mean_K"] - p["T_mean_K"]
    # the gas cooling, plus being late by up to 1.2 % of t where the temperature changes fast
    allowed_dT = T_TOL_K + np.abs(np.gradient(p["T_mean_K"], p["time_s"])) * LATE_TOL * p["time_s"]
    dX = c["moisture_wb_mean"] - p["moisture_wb_mean"]
    x0 = p["moisture_wb_mean"][0]
    wet = p["moisture_wb_mean"] > 0
    print(f"{len(c)} outputs to t = {c['time_s'][-1]:g} s")
    worst = int(np.argmax(np.abs(dT) / allowed_dT))
    print(f"particle temperature: max |coupled - prescribed| = {np.max(np.abs(dT)):.3f} K "
          f"(at t = {c['time_s'][np.argmax(np.abs(dT))]:g} s); closest to its bound at t = {c['time_s'][worst]:g} s: "
          f"{abs(dT[worst]):.3f} K of {allowed_dT[worst]:.3f} K allowed")
    print(f"moisture (wet basis): max |coupled - prescribed| = {np.max(np.abs(dX)):.2e} "
          f"= {np.max(np.abs(dX)) / x0:.2%} of the initial {x0:.4f} (allowed {MOISTURE_TOL:.1%}); "
          f"mean difference while wet {np.mean(dX[wet]):+.2e}")
    print(f"final moisture: coupled {c['moisture_wb_mean'][-1]:.3e}, prescribed {p['moisture_wb_mean'][-1]:.3e}; "
          f"final temperature: coupled {c['T_mean_K'][-1]:.3f} K, prescribed {p['T_mean_K'][-1]:.3f} K")
    problems = []
    if np.any(np.abs(dT) > allowed_dT):
        problems.append("temperature outside the coupling error")
    if np.max(np.abs(dX)) > MOISTURE_TOL * x0:
        problems.append("moisture outside the coupling error")
    if np.mean(dX[wet]) < 0:
        problems.append("the coupled particle dries faster than in the uncooled, drier prescribed gas")
    for p_ in problems:
        print("FAIL:", p_)
    return 1 if problems else 0


PARAVIEW_SCRIPT = """
import sys
from paraview.simple import XDMFReader, Xdmf3ReaderS, UpdatePipeline
from paraview import servermanager as sm
for name, make in (("xdmf2", lambda f: XDMFReader(FileNames=[f])), ("xdmf3", lambda f: Xdmf3ReaderS(FileName=[f]))):
    r = make(sys.argv[1])
    UpdatePipeline(time=float(sys.argv[2]), proxy=r)
    it = sm.Fetch(r).NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        b = it.GetCurrentDataObject()
        t, g = b.GetPointData().GetArray("temperature_K"), b.GetCellData().GetArray("gas_temperature")
        if t is not None:
            print(name, "particle", b.GetNumberOfCells(), repr(t.GetValue(0)))
        if g is not None:
            print(name, "gas", b.GetNumberOfCells())
        it.GoToNextItem()
"""


def paraview_check(out, t_s=100.0):
    """ParaView (when installed) reads run.xmf with both its XDMF readers: at t = 100 s the particle's
    temperature must be the one summary.csv holds (written by another path of the particle side)."""
    if not shutil.which("pvpython"):
        print("pvpython not installed: ParaView check skipped")
        return []
    s = summary(out / "summary.csv")
    want = float(s["T_mean_K"][np.argmin(np.abs(s["time_s"] - t_s))])
    script = out.parent / "read_run_xmf.py"
    script.write_text(PARAVIEW_SCRIPT)
    run = subprocess.run(["pvpython", "--force-offscreen-rendering", str(script), str(out / "run.xmf"), str(t_s)],
                         capture_output=True, text=True, timeout=120)
    print(run.stdout.strip())
    problems = []
    for reader in ("xdmf2", "xdmf3"):
        got = [line.split() for line in run.stdout.splitlines() if line.startswith(f"{reader} particle 1 ")]
        if not got or abs(float(got[0][3]) - want) > 1e-6 * want:
            problems.append(f"ParaView's {reader} reader does not show the particle at {want} K at t = {t_s} s")
        if f"{reader} gas 45" not in run.stdout:
            problems.append(f"ParaView's {reader} reader does not show the 45 gas cells")
    return problems


def diameter_check(out):
    """particles.h5 holds the particle's diameter at every output time, in metres, and run.xmf shows it:
    3 mm throughout (the scene's diameter_m; the receding-core bead does not shrink)."""
    import h5py
    import xml.etree.ElementTree as ET
    scene_d = 3.0e-3  # cases/single_particle_coupled/scene.toml [particles] diameter_m
    problems = []
    with h5py.File(out / "particles.h5", "r") as f:
        d = f.get("series/diameter_m")
        if d is None:
            return ["particles.h5 has no series/diameter_m"]
        unit = d.attrs.get("unit")
        unit = unit.decode() if isinstance(unit, bytes) else unit
        if unit != "m":
            problems.append(f"series/diameter_m has unit {unit!r}, not 'm'")
        if d.shape != f["time_s"].shape or not np.allclose(d[()], scene_d, rtol=1e-12):
            problems.append(f"series/diameter_m {d.shape} is not {scene_d} m at every output time")
    names = {a.get("Name") for g in ET.parse(out / "run.xmf").getroot().iter("Grid") if g.get("Name") == "particles"
             for a in g.findall("Attribute")}
    if "diameter_m" not in names:
        problems.append("run.xmf shows no diameter_m of the particles")
    return problems


def outputs(work):
    out = work / "coupled"
    problems = []
    n = len(summary(out / "summary.csv"))
    problems += check_xdmf.problems(out / "run.xmf", ["gas", "particles"], min_times=n)
    problems += check_xdmf.problems(out / "fields.xmf", ["gas"], min_times=n)  # kiln-fluid's own index
    for h5 in ("particles.h5", "fields.h5", "run_particles.h5"):
        if found := harness.h5_problems(out / h5):
            problems.append(found)
    with open(out / "ledger_summary.csv", newline="") as f:
        ledger = list(csv.DictReader(f))
    for r in ledger:
        print(f"ledger {r['quantity']:6s} {r['link']:40s} relative {float(r['relative']):.1e} {r['status']}")
    if len([r for r in ledger if r["status"] == "ok"]) != 11:
        problems.append("the cross-process ledger does not close on all 11 links")
    problems += diameter_check(out)
    problems += paraview_check(out)
    for png in ("drying.png", "probes.png", "zones.png"):
        if not (out / png).exists() or (out / png).stat().st_size < 10000:
            problems.append(f"{png} missing")
    for p_ in problems:
        print("FAIL:", p_)
    return 1 if problems else 0


def parallel(build, work):
    out = harness.fresh(work / "parallel")
    scene = harness.long_scene(out / "scene_parallel.toml", end_time_s=100.0)
    text = scene.read_text()
    if '\nscheme = "serial"\n' not in text:
        sys.exit("the scene has no serial scheme line to change")
    scene.write_text(text.replace('\nscheme = "serial"\n', '\nscheme = "parallel"\n'))
    code, stderr, _ = harness.run_runner(build, scene, out / "run")
    print("\n".join(line for line in stderr.splitlines() if line.startswith("kiln:")))
    if code != 0:
        print(stderr[-3000:])
        return 1
    with open(out / "run" / "ledger.csv", newline="") as f:
        last = list(csv.DictReader(f))[-1]
    transit = float(last["vapour_released_kg"]) - float(last["vapour_sent_kg"])
    print(f"vapour in transit at the end: {transit:.3e} kg of {float(last['vapour_released_kg']):.3e} kg released")
    if not transit > 0:
        print("FAIL: nothing in transit: the parallel scheme's lag is not exercised")
        return 1
    with open(out / "run" / "ledger_summary.csv", newline="") as f:
        statuses = {r["link"]: r["status"] for r in csv.DictReader(f) if r["quantity"] != "mass"}
    if set(statuses.values()) != {"ok"}:
        print(f"FAIL: {statuses}")
        return 1
    return 0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("step", choices=("run", "prescribed", "compare", "outputs", "parallel"))
    args = parser.parse_args()
    build, work = args.build.resolve(), args.work.resolve()
    sys.exit({"run": lambda: run(build, work), "prescribed": lambda: prescribed(build, work),
              "compare": lambda: compare(work), "outputs": lambda: outputs(work),
              "parallel": lambda: parallel(build, work)}[args.step]())


if __name__ == "__main__":
    main()
