#!/usr/bin/python3
"""The extremes matrix (issue 19, docs/study.md "Extremes matrix"): generated prescribed-gas scenes
across the range of every setting, each run by kiln-particles and checked.

    extremes.py --build BUILD --work DIR [--level subset|full] [--jobs N] [--table FILE.md]

Axes: particle diameter 1 um to 0.5 m, gas 250 to 1500 K, pressure 5e3 to 5e6 Pa, relative humidity
0 to saturation, slip 0 to 1000 m/s, windows 1e-9 to 1000 s (20 windows each), each integrator, each
drying model, porous beads and pure droplets, 1 and many particles. The matrix is the base case with
each axis moved alone to each of its values, every integrator with every drying model and both
particle kinds, and a seeded random sample of combinations of all axes (more of them in `full`).

Each case passes when kiln-particles either
- exits 0 and its outputs hold: every number in summary.csv, ledger.csv and particles.h5 finite;
  moisture never negative; every particle temperature within [T_low, max(T_0, T_gas)] (T_low: the
  lower of T_0 and the psychrometric wet-bulb estimate below, less 10 % of its depression and 2 K;
  condensation heats a particle at most to the dew point, below T_gas); both books closed to 1e-9 of
  what they hold and move (the particles' water and enthalpy at the start and the end plus the sum of
  the magnitudes of the book's terms), or
- refuses with exit status 2 (scene check) or 1 (run time) and one error line that names a scene key
  (the solver's guard against a state that is not finite, "balance broke down", is no refusal: a
  model let a NaN out, and the case fails).
Anything else (another status, a NaN, a negative moisture, a temperature out of bounds, a book that
does not close, more than one error line, a refusal naming no key, a run over 300 s) fails the case.

Wet-bulb estimate (independent of kiln): h (T_g - T_w) = L(T_w) k_m rho (Y_s(T_w) - Y_g) with the
Chilton-Colburn analogy h / (k_m rho c_p) = Le^(2/3), Le = 0.85, c_p = 1006 J/(kg K), L(T) =
2.501e6 - 2370 (T - 273.15) J/kg, p_sat of liquid water (p_sat_Pa); Stefan flow slows evaporation and
only raises the true wet bulb above this estimate.
"""
import argparse
import concurrent.futures
import math
import os
import pathlib
import random
import re
import shutil
import subprocess
import sys

import numpy as np

SCENE_KEYS = ("diameter_m", "temperature_K", "pressure_Pa", "relative_humidity", "slip_speed_m_per_s", "window_s",
              "end_time_s", "step_s", "rtol", "model", "count", "dry_density_kg_per_m3", "moisture_dry_basis",
              "porosity", "crust_porosity", "output_interval_s", "max_steps_per_window", "batch_size")

AXES = {
    "diameter_m": [1e-6, 1e-4, 3e-3, 0.05, 0.5],
    "gas_K": [250.0, 373.15, 800.0, 1500.0],
    "pressure_Pa": [5e3, 101325.0, 5e6],
    "humidity": ["dry", "half", "saturated"],
    "slip_m_per_s": [0.0, 1.0, 100.0, 1000.0],
    "window_s": [1e-9, 1e-3, 1.0, 1000.0],
    "integrator": ["cvode", "implicit_euler", "explicit_euler"],
    "drying": ["none", "constant_rate", "receding_core"],
    "kind": ["bead", "droplet"],
    "count": ["one", "many"],
}
BASE = {"diameter_m": 3e-3, "gas_K": 373.15, "pressure_Pa": 101325.0, "humidity": "half", "slip_m_per_s": 1.0,
        "window_s": 1.0, "integrator": "cvode", "drying": "receding_core", "kind": "bead", "count": "one"}
MANY = {"subset": 200, "full": 2000}
RANDOM_CASES = {"subset": 120, "full": 400}
WINDOWS_PER_RUN = 20
T0_K = 290.0


def p_sat_Pa(T):
    """Saturation pressure of liquid water: IAPWS-IF97 (python3-iapws) from 273.15 K to the critical
    point, the critical pressure above it (as the scene check reads a relative humidity there), Buck
    (1981) for supercooled water below 273.15 K."""
    from iapws.iapws97 import _PSat_T
    if T >= 647.096:
        return 22.064e6
    if T >= 273.15:
        return _PSat_T(T) * 1e6
    c = T - 273.15
    return 611.21 * math.exp((18.678 - c / 234.5) * (c / (257.14 + c)))


def humidity(case):
    """The relative humidity of the case: 0, half, or saturation where the vapour pressure fits below
    the gas pressure (else as close as the scene allows: 0.99 p / p_sat)."""
    if case["humidity"] == "dry":
        return 0.0
    limit = min(1.0, 0.99 * case["pressure_Pa"] / p_sat_Pa(case["gas_K"]))
    return limit if case["humidity"] == "saturated" else 0.5 * limit


def vapour_fraction(p_v, p):
    return 0.622 * p_v / (p - 0.378 * p_v)


def wet_bulb_K(case):
    Tg, p = case["gas_K"], case["pressure_Pa"]
    Yg = vapour_fraction(humidity(case) * p_sat_Pa(Tg), p)
    le = 0.85 ** (2.0 / 3.0)

    def f(Tw):
        ps = min(p_sat_Pa(Tw), 0.99 * p)
        L = 2.501e6 - 2370.0 * (Tw - 273.15)
        return (Tg - Tw) * 1006.0 * le - L * (vapour_fraction(ps, p) - Yg)

    lo, hi = 150.0, Tg
    if f(hi) >= 0:
        return Tg
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def case_name(case):
    h = case["humidity"]
    return (f"d{case['diameter_m']:g}_T{case['gas_K']:g}_p{case['pressure_Pa']:g}_{h}_u{case['slip_m_per_s']:g}"
            f"_w{case['window_s']:g}_{case['integrator']}_{case['drying']}_{case['kind']}_{case['count']}")


def valid(case):
    # a pure droplet evaporates at its surface: constant_rate only (docs/scenes.md, "Droplets")
    return case["kind"] != "droplet" or case["drying"] == "constant_rate"


def generate(level):
    cases, seen = [], set()

    def add(case):
        if not valid(case):
            return
        name = case_name(case)
        if name not in seen:
            seen.add(name)
            cases.append(dict(case, name=name))

    add(BASE)
    for axis, values in AXES.items():
        for v in values:
            add(dict(BASE, **{axis: v}))
    for integrator in AXES["integrator"]:
        for drying in AXES["drying"]:
            for kind in AXES["kind"]:
                for count in AXES["count"]:
                    add(dict(BASE, integrator=integrator, drying=drying, kind=kind, count=count))
    rng = random.Random(19)
    for _ in range(RANDOM_CASES[level]):
        case = {axis: rng.choice(values) for axis, values in AXES.items()}
        if case["kind"] == "droplet":
            case["drying"] = "constant_rate"
        add(case)
    return cases


def integrator_table(case):
    window = case["window_s"]
    if case["integrator"] == "cvode":
        return 'model = "cvode"\nrtol = 1e-6'
    return f'model = "{case["integrator"]}"\nstep_s = {window / 4!r}'


def scene_text(case, level):
    window = case["window_s"]
    count = 1 if case["count"] == "one" else MANY[level]
    lines = [f"# extremes matrix: {case['name']}", "[run]", 'mode = "prescribed_gas"',
             f"end_time_s = {WINDOWS_PER_RUN * window!r}", f"window_s = {window!r}", "",
             "[prescribed_gas]", f"temperature_K = {case['gas_K']!r}", f"pressure_Pa = {case['pressure_Pa']!r}",
             f"relative_humidity = {humidity(case)!r}", f"slip_speed_m_per_s = {case['slip_m_per_s']!r}", "",
             "[particles]", f"count = {count}", f"temperature_K = {T0_K}"]
    if count > 1:
        d = case["diameter_m"]
        lines += ["seed = 7", "[particles.diameter_m]", 'distribution = "uniform"', f"min = {0.8 * d!r}",
                  f"max = {min(1.2 * d, 1.0)!r}"]
    else:
        lines.append(f"diameter_m = {case['diameter_m']!r}")
    if case["kind"] == "droplet":
        lines += ["", "[material]", "dry_density_kg_per_m3 = 0.0"]
    else:
        if case["drying"] != "none":
            lines.insert(lines.index("[particles]") + 1, "moisture_dry_basis = 0.3")
        lines += ["", "[material]", "dry_density_kg_per_m3 = 1200.0", "solid_heat_capacity_J_per_kgK = 900.0",
                  "porosity = 0.5", "critical_moisture_dry_basis = 0.15"]
    lines += ["", "[heat_transfer]", 'model = "ranz_marshall"']
    if case["drying"] != "none":
        lines += ["", "[drying]", f'model = "{case["drying"]}"']
        if case["drying"] == "receding_core":
            lines.append("crust_porosity = 0.3")
    lines += ["", "[integrator]", integrator_table(case)]
    return "\n".join(lines) + "\n"


SOLID_CP, WATER_CP = 900.0, 4181.0


def check_outputs(case, out):
    """'' when the outputs hold, else what is wrong."""
    import h5py
    problems = []
    for name in ("summary.csv", "ledger.csv"):
        data = np.genfromtxt(out / name, delimiter=",", names=True)
        for col in data.dtype.names:
            if not np.all(np.isfinite(data[col])):
                problems.append(f"{name} {col} is not finite")
    with h5py.File(out / "particles.h5", "r") as f:
        series = {k: f["series"][k][()] for k in f["series"]}
        dry_mass = f["particles/dry_mass_kg"][()]
    for k, v in series.items():
        if not np.all(np.isfinite(v)):
            problems.append(f"particles.h5 series/{k} is not finite")
    if problems:
        return "; ".join(problems)
    temperature = series["temperature_K"]
    water = series.get("moisture_kg", np.zeros_like(temperature))  # no drying model: no water
    if np.min(water) < 0:
        return f"negative moisture {np.min(water):.3g} kg"
    Tg = case["gas_K"]
    span = abs(Tg - T0_K)
    slack = 1e-5 * span + 1e-6 * max(Tg, T0_K)
    wet = case["drying"] != "none"
    tw = wet_bulb_K(case) if wet else T0_K
    low = min(T0_K, tw - 0.1 * (Tg - tw) - 2.0) if wet else min(T0_K, Tg)
    high = max(T0_K, Tg)
    if np.min(temperature) < low - slack or np.max(temperature) > high + slack:
        return (f"temperature {np.min(temperature):.6g}..{np.max(temperature):.6g} K outside "
                f"[{low:.6g}, {high:.6g}] K")
    ledger = np.genfromtxt(out / "ledger.csv", delimiter=",", names=True)
    last = ledger[-1] if ledger.shape else ledger

    def enthalpy(row):
        return np.sum(np.abs((dry_mass * SOLID_CP + water[row] * WATER_CP) * (temperature[row] - 298.15)))

    books = (("energy_residual_J", ("particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J",
                                    "vapour_enthalpy_J"), enthalpy(0) + enthalpy(-1)),
             ("water_residual_kg", ("water_lost_kg", "vapour_released_kg"), np.sum(water[0]) + np.sum(water[-1])))
    for residual, terms, held in books:
        scale = held + sum(abs(float(last[t])) for t in terms)
        if abs(float(last[residual])) > 1e-9 * scale + 1e-300:
            return f"{residual} {float(last[residual]):.3g} against {scale:.3g} held and moved"
    return ""


def error_lines(text):
    return [re.sub(r"^(\[[^\]]*\] )+", "", ln.strip()) for ln in text.splitlines()
            if "[error]" in ln or "error:" in ln]


def run_case(case, build, work, level):
    folder = work / case["name"]
    folder.mkdir(parents=True, exist_ok=True)
    scene = folder / "scene.toml"
    scene.write_text(scene_text(case, level))
    out = folder / "out"
    try:
        done = subprocess.run([str(build / "particles" / "kiln-particles"), str(scene), "--out", str(out),
                               "--threads", "1", "--log-level", "warn"], capture_output=True, text=True,
                              errors="replace", timeout=300, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    except subprocess.TimeoutExpired:
        return "FAIL", "no result within 300 s"
    errors = error_lines(done.stdout + done.stderr)
    if done.returncode == 0:
        try:
            problem = check_outputs(case, out)
        except (OSError, KeyError, ValueError) as e:
            problem = f"outputs unreadable: {e}"
        if problem:
            return "FAIL", problem
        shutil.rmtree(folder)  # a passed case leaves nothing (the full matrix would fill the disk)
        return "ok", ""
    if done.returncode in (1, 2):
        line = errors[-1] if errors else ""
        if len(errors) != 1:
            return "FAIL", f"status {done.returncode} with {len(errors)} error lines: {' / '.join(errors)[:300]}"
        if not any(k in line for k in SCENE_KEYS):
            return "FAIL", f"status {done.returncode}, the refusal names no setting: {line}"
        if "balance broke down" in line:  # the solver's NaN guard: a model let a NaN out (a bug, caught)
            return "FAIL", f"status {done.returncode}, a state became NaN: {line}"
        return f"refused ({done.returncode})", line
    return "FAIL", f"status {done.returncode}: {' / '.join(errors)[:300]}"


KINDS = (("exceeds the stability limit", "explicit Euler: sub-step beyond the stability limit at the window's start"),
         ("is no longer finite", "explicit Euler: diverged inside a window"),
         ("Newton does not converge", "implicit Euler: Newton does not converge at 1/4096 of step_s"),
         ("no gas holds it", "relative_humidity: vapour pressure not below the gas pressure"),
         ("CV_TOO_MUCH_WORK", "CVODE: step limit per window"))


def kind(status, message):
    if not status.startswith("refused"):
        return status
    return next((name for pattern, name in KINDS if pattern in message), "other refusal")


def markdown(results, level):
    counts = {}
    for _, status, message in results:
        k = kind(status, message)
        counts[k] = counts.get(k, 0) + 1
    lines = [f"{len(results)} cases ({level}):", "", "| outcome | cases |", "|---|---|"]
    lines += [f"| {k} | {n} |" for k, n in sorted(counts.items(), key=lambda kv: -kv[1])]
    lines += ["", "| case | outcome | message |", "|---|---|---|"]
    for case, status, message in results:
        lines.append(f"| `{case['name']}` | {status} | {message.replace('|', '/')[:200]} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("--work", type=pathlib.Path, required=True)
    parser.add_argument("--level", choices=("subset", "full"), default="subset")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--table", type=pathlib.Path, help="write the outcome as a Markdown table here")
    args = parser.parse_args()
    cases = generate(args.level)
    args.work.mkdir(parents=True, exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        outcomes = list(pool.map(lambda c: run_case(c, args.build.resolve(), args.work.resolve(), args.level), cases))
    results = [(c, s, m) for c, (s, m) in zip(cases, outcomes)]
    text = markdown(results, args.level)
    if args.table:
        args.table.write_text(text)
    failed = [r for r in results if r[1] == "FAIL"]
    for case, _, message in failed:
        print(f"FAIL {case['name']}: {message}")
    print("\n".join(text.split("\n\n")[:2]))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
