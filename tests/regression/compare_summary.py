#!/usr/bin/python3
"""Regression guard: a run's summary.csv against the scene's committed expected/summary.csv.

Usage: compare_summary.py KILN_PARTICLES SCENE.toml EXPECTED.csv WORKDIR [--rtol 1e-5]
Runs the scene and compares every column (relative to the column's largest magnitude). A coupled
scene ([run] mode = "coupled") runs through the runner (cases/runner/kiln_run.py) with both
processes of the build that holds KILN_PARTICLES. This guards refactoring; it is not a validation
(the physics tests compare with independent oracles).
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tomllib

import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("exe")
parser.add_argument("scene", type=pathlib.Path)
parser.add_argument("expected", type=pathlib.Path)
parser.add_argument("workdir", type=pathlib.Path)
parser.add_argument("--rtol", type=float, default=1e-5)
args = parser.parse_args()

out = args.workdir / args.scene.stem
with open(args.scene, "rb") as f:
    coupled = tomllib.load(f).get("run", {}).get("mode") == "coupled"
if coupled:
    runner = pathlib.Path(__file__).resolve().parents[2] / "cases" / "runner" / "kiln_run.py"
    build = pathlib.Path(args.exe).resolve().parents[1]  # BUILD/particles/kiln-particles
    result = subprocess.run(["/usr/bin/python3", str(runner), "--build", str(build), str(args.scene), "--out", str(out),
                             "--threads", "1"], env={**os.environ, "KILN_LOG_LEVEL": "warn"})
else:
    result = subprocess.run([args.exe, str(args.scene), "--out", str(out), "--log-level", "warn"])
if result.returncode != 0:
    sys.exit(f"the run failed with status {result.returncode}")
got = np.genfromtxt(out / "summary.csv", delimiter=",", names=True)
want = np.genfromtxt(args.expected, delimiter=",", names=True)
if got.dtype.names != want.dtype.names or got.shape != want.shape:
    sys.exit(f"columns or rows differ: {got.dtype.names} {got.shape} vs {want.dtype.names} {want.shape}")
worst = 0.0
for name in want.dtype.names:
    scale = max(np.max(np.abs(want[name])), 1e-300)
    error = np.max(np.abs(got[name] - want[name])) / scale
    worst = max(worst, error)
    if error > args.rtol:
        sys.exit(f"column {name} differs by {error:.2e} of its range (allowed {args.rtol:g})")
print(f"{args.scene}: summary matches {args.expected.name} to {worst:.1e}")
