#!/usr/bin/python3
"""Inlet-speed and inlet-temperature sweep of the reduced coke_silo scene (seed sections 3.4, 3.5):

    /usr/bin/python3 cases/coke_silo/sweep.py --build BUILD [--out out/coke_silo_sweep] [--scene scene_small.toml]
        [--velocities 90 100 110 120] [--temperatures 393 413 433 453] [--end-time 60]

Runs each variant (variant.py) through the runner, then writes OUT/trends.csv (one row per run:
U, T_in, mean moisture at 1/4, 1/2 and the end of the run, peak drying rate, end temperature and
its spread, moisture spread, the time the mean moisture reaches the seed's 0.055 threshold) and
prints it. Finished runs are not repeated (delete their folder to redo one).
"""
import argparse
import csv
import pathlib
import subprocess
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from analyze import analyze  # noqa: E402
from variant import make_variant  # noqa: E402

RUNNER = HERE.parent / "runner" / "kiln_run.py"


def time_to(t, X, level):
    below = np.nonzero(X <= level)[0]
    if len(below) == 0:
        return None
    k = below[0]
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (t[k] - t[k - 1]) * (X[k - 1] - level) / (X[k - 1] - X[k]))


def run_one(build, scene, out, **kw):
    out = pathlib.Path(out)
    if (out / "summary.csv").exists() and (out / "done").exists():
        return
    s = make_variant(scene, out.with_suffix(".toml"), **kw)
    r = subprocess.run(["/usr/bin/python3", str(RUNNER), "--build", str(build), str(s), "--out", str(out)],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"run {out} failed ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}")
    (out / "done").write_text("ok\n")


def row(out, U, T_in):
    res, (t, X, T, rate) = analyze(out)
    n = len(t) - 1
    return {
        "U_m_per_s": U, "T_in_K": T_in,
        "X_quarter": float(np.interp(t[-1] / 4, t, X)), "X_half": float(np.interp(t[-1] / 2, t, X)),
        "X_end": res["moisture_wb_end"], "X_std_end": res["moisture_wb_std_end"],
        "T_end_K": res["T_mean_end_K"], "T_std_end_K": res["T_std_end_K"],
        "rate_peak_kg_per_s": res["rate_peak_kg_per_s"],
        "preheat_end_s": res["preheat_end_s"], "constant_end_s": res["constant_end_s"],
        "t_to_X0055_s": time_to(t, X, 0.055),
        "bottom_drop_pct": res["zones"].get("bottom", {}).get("moisture_drop_pct"),
        "middle_drop_pct": res["zones"].get("middle", {}).get("moisture_drop_pct"),
        "top_drop_pct": res["zones"].get("top", {}).get("moisture_drop_pct"),
    }


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--build", required=True)
    a.add_argument("--out", default="out/coke_silo_sweep")
    a.add_argument("--scene", default=str(HERE / "scene_small.toml"))
    a.add_argument("--velocities", type=float, nargs="*", default=[90, 100, 110, 120])
    a.add_argument("--temperatures", type=float, nargs="*", default=[393, 413, 433, 453])
    a.add_argument("--end-time", type=float)
    o = a.parse_args()
    out = pathlib.Path(o.out)
    runs = [(U, 413.0) for U in o.velocities] + [(110.0, T) for T in o.temperatures if T != 413.0 or 110.0 not in o.velocities]
    rows = []
    for U, T_in in runs:
        d = out / f"U{U:g}_T{T_in:g}"
        print(f"run U = {U:g} m/s, T_in = {T_in:g} K -> {d}", flush=True)
        run_one(o.build, o.scene, d, velocity=U, temperature=T_in, end_time=o.end_time)
        rows.append(row(d, U, T_in))
    with open(out / "trends.csv", "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else (f"{v:.6g}" if isinstance(v, float) else v)) for k, v in r.items()})
    print((out / "trends.csv").read_text())


if __name__ == "__main__":
    main()
