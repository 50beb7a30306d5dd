#!/usr/bin/python3
"""Work-precision table of the particle integrators (issue 2).

For each scene it runs kiln-particles with CVODE at several tolerances and with the fixed-step
Euler methods at several sub-steps, compares each run with a tight reference (CVODE, rtol 1e-10)
and prints, per run: the error of the mean moisture at the time the reference has lost half its
water, the error of the time to dry (mean moisture below 1 % of its start), and the wall time
(median of --repeats runs). Usage:

    work_precision.py --build build [--repeats 3] [--batch-count 1000]
"""
import argparse
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]

VARIANTS = [("cvode", f"rtol = {r:g}", f"cvode rtol {r:g}") for r in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)] + [
    ("implicit_euler", f"step_s = {h:g}", f"implicit Euler {h:g} s") for h in (1.0, 0.25, 0.05)] + [
    ("explicit_euler", f"step_s = {h:g}", f"explicit Euler {h:g} s") for h in (1.0, 0.25, 0.05)]


def replace_table(text, name, body):
    """Drops [name] (up to the next table header) and appends a new [name] with `body`."""
    text = re.sub(rf"(?ms)^\[{re.escape(name)}\]\n.*?(?=^\[|\Z)", "", text)
    return text.rstrip() + f"\n\n[{name}]\n{body}\n"


def scene_variant(base, model, settings, count=None):
    text = replace_table(base, "integrator", f'model = "{model}"\n{settings}\nbatch_size = 16')
    text = re.sub(r"(?m)^output_interval_s = .*$", "output_interval_s = 1.0", text)
    text = replace_table(text, "particle_output", "particle_series = false")
    if count:
        text = re.sub(r"(?m)^count = \d+", f"count = {count}", text)
    return text


def run(build, text, workdir, name):
    scene = workdir / f"{name}.toml"
    scene.write_text(text)
    out = workdir / name
    started = time.monotonic()
    result = subprocess.run([str(build / "particles" / "kiln-particles"), str(scene), "--out", str(out), "--threads", "1",
                             "--log-level", "warn"], capture_output=True, text=True)
    wall = time.monotonic() - started
    if result.returncode != 0:
        return None, wall, result.stderr.strip().splitlines()[-1] if result.stderr else "failed"
    return np.genfromtxt(out / "summary.csv", delimiter=",", names=True), wall, ""


def metrics(summary, t_half):
    t, x = summary["time_s"], summary["moisture_wb_mean"]
    moisture_at_half = float(np.interp(t_half, t, x))
    below = np.nonzero(x < 0.01 * x[0])[0]
    if len(below) == 0:
        return moisture_at_half, float("nan")
    i = below[0]
    dry_time = float(np.interp(0.01 * x[0], [x[i], x[i - 1]], [t[i], t[i - 1]]))
    return moisture_at_half, dry_time


def table(build, scene_path, repeats, count, workdir):
    base = scene_path.read_text()
    ref, _, error = run(build, scene_variant(base, "cvode", "rtol = 1e-10", count), workdir, "reference")
    if ref is None:
        sys.exit(f"reference run failed: {error}")
    x = ref["moisture_wb_mean"]
    t_half = float(np.interp(0.5 * x[0], x[::-1], ref["time_s"][::-1]))
    ref_half, ref_dry = metrics(ref, t_half)
    label = scene_path.parent.name + (f" ({count} particles)" if count else "")
    print(f"\n### {label}: reference cvode rtol 1e-10, moisture {ref_half:.6f} at t = {t_half:.1f} s, dry at {ref_dry:.2f} s\n")
    print("| integrator | moisture error at t_half (rel.) | time-to-dry error [s] | wall time [s] |")
    print("|---|---|---|---|")
    for model, settings, name in VARIANTS:
        walls, summary = [], None
        for r in range(repeats):
            summary, wall, error = run(build, scene_variant(base, model, settings, count), workdir, f"v{r}")
            walls.append(wall)
            if summary is None:
                break
        if summary is None:
            print(f"| {name} | refused: {error[:90]} | | |")
            continue
        half, dry = metrics(summary, t_half)
        print(f"| {name} | {abs(half - ref_half) / ref_half:.2e} | {abs(dry - ref_dry):.3g} | {statistics.median(walls):.3f} |")
        sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--batch-count", type=int, default=1000, help="particles of the particle_batch scene")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        workdir = pathlib.Path(tmp)
        table(args.build.resolve(), ROOT / "cases/single_particle/scene.toml", args.repeats, None, workdir)
        table(args.build.resolve(), ROOT / "cases/particle_batch/scene.toml", max(1, args.repeats // 3), args.batch_count,
              workdir)


if __name__ == "__main__":
    main()
