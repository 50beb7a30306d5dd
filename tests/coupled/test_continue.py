#!/usr/bin/python3
"""A coupled run stopped half-way and continued in its folder (kiln run --continue) must give the
results of a run that went through uninterrupted.

  serial, parallel  cases/single_particle_coupled shortened to 40 windows, run three times:
                      reference  uninterrupted, with a restart point at window 17 ([run] restart_interval_s)
                      stopped    the same scene stopped after window 17 ([run] stop_after_windows, a
                                 window between output times), then continued with --continue
                      plain      uninterrupted, without restart points
                    The continued folder's summary.csv, ledger.csv, zones.csv, balance.csv, probes.csv
                    must equal the reference's byte for byte, particles.h5 and fields.h5 value for
                    value, and the ledgers must close. A restart point starts CVODE's step history
                    afresh (it is not saved), so against `plain` the results only agree to the
                    integrator's tolerance (further with the DEM, whose paths part chaotically):
                    the difference is printed, and bounded by 1e-2 relative.
  dem               the same with 30 wet particles moved by the DEM instead of the fixed one (packed
                    in the box, settling onto its floor in the flow, drag both ways): the DEM state,
                    its neighbour lists and the inserter continue as well.
  signals           the shipped scene (400 windows) stopped by Ctrl-C to the runner, and in a second
                    folder by SIGTERM to kiln-fluid alone (it aborts at the next WINDOW: both sides
                    write their restart at that window's start), each continued: it must end at
                    400 s with the rows of an uninterrupted run (same times, values to 1e-3) and
                    books that close.
  mismatch          restart files of different windows are refused with one line naming both.

Usage: test_continue.py BUILD_DIR WORK_DIR {serial,parallel,dem,signals,mismatch}
"""
import argparse
import csv
import pathlib
import shutil
import signal
import sys

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import harness  # noqa: E402

CSV_FILES = ("summary.csv", "ledger.csv", "zones.csv", "balance.csv", "probes.csv")
STOP = 17
# [particles] of the shipped scene replaced by DEM particles (case dem).
DEM_PARTICLES = """[dem]
time_step_s = 1.25e-4
gravity_m_per_s2 = [0.0, 0.0, -9.81]
neighbour_skin_m = 5e-4

[contact]
model = "linear_spring_dashpot"
normal_stiffness_N_per_m = 200.0
restitution = 0.5
friction = 0.3

[[walls]]
type = "box"
min_m = [0, 0, 0]
max_m = [0.15, 0.09, 0.09]

[[insertion]]
type = "pack"
count = 30
diameter_m = 3.0e-3
temperature_K = 293.15
moisture_dry_basis = 0.40
region = {shape = "box", min_m = [0.06, 0.03, 0.005], max_m = [0.09, 0.06, 0.04]}
seed = 3

[drag]
model = "schiller_naumann"

"""


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def scene(work, name, scheme, extra, dem=False):
    text = harness.long_scene(work / f"{name}.toml", 40.0).read_text()
    text = text.replace('scheme = "serial"', f'scheme = "{scheme}"')
    if dem:
        start, end = text.index("[particles]\n"), text.index("[material]\n")
        text = text[:start] + DEM_PARTICLES + text[end:]
    text = text.replace("[run]\n", "[run]\n" + "".join(f"{k} = {v}\n" for k, v in extra.items()), 1)
    path = work / f"{name}.toml"
    path.write_text(text)
    return path


def run(build, scene_path, out, *extra, expect=0):
    code, stderr, seconds = harness.run_runner(build, scene_path, out, *extra)
    print(f"{out.name}{' ' + ' '.join(extra) if extra else ''}: status {code} in {seconds:.1f} s")
    if code != expect:
        fail(f"{out.name}: status {code}, expected {expect}:\n{stderr}")
    return stderr


def h5_values(path):
    """Every dataset of an HDF5 file by path (the producer attributes aside)."""
    values = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: values.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return values


def compare_h5(name, a, b):
    va, vb = h5_values(a), h5_values(b)
    if sorted(va) != sorted(vb):
        fail(f"{name}: datasets differ: {sorted(set(va) ^ set(vb))[:6]}")
    for key in va:
        if va[key].shape != vb[key].shape or not np.array_equal(va[key], vb[key], equal_nan=True):
            fail(f"{name}: {key} differs")
    print(f"{name}: {len(va)} datasets identical")


def max_relative_difference(a, b):
    """Largest difference relative to its column's largest value (the books' residual columns, which
    are rounding noise, aside)."""
    x = np.genfromtxt(a, delimiter=",", names=True)
    y = np.genfromtxt(b, delimiter=",", names=True)
    if x.shape != y.shape:
        fail(f"{a.name}: {x.shape} rows against {y.shape}")
    worst = 0.0
    for name in x.dtype.names:
        if "residual" not in name:
            scale = max(np.abs(x[name]).max(), 1e-300)
            worst = max(worst, float(np.abs(x[name] - y[name]).max() / scale))
    return worst


def check_books(out):
    """Every link of the cross-process ledger over the whole continued run closes to 1e-8."""
    with open(out / "ledger_summary.csv") as f:
        rows = list(csv.DictReader(f))
    bad = [r for r in rows if r["status"] not in ("ok", "info")]
    if not rows or bad:
        fail(f"the books of the continued run do not close: {bad or 'no ledger_summary.csv rows'}")
    worst = max(float(r["relative"]) for r in rows if r["status"] == "ok")
    print(f"ledger_summary.csv: {len(rows)} links close, worst {worst:.1e} relative (tolerance 1e-8)")


def continued(build, work, scheme, dem=False):
    reference = scene(work, "reference", scheme, {"restart_interval_s": float(STOP)}, dem)
    stopped = scene(work, "stopped", scheme, {"restart_interval_s": float(STOP), "stop_after_windows": STOP}, dem)
    plain = scene(work, "plain", scheme, {}, dem)
    ref_out, out, plain_out = work / "reference", work / "continued", work / "plain"
    run(build, reference, ref_out)
    run(build, stopped, out, expect=130)
    rows = (out / "ledger.csv").read_text().splitlines()
    if float(rows[-1].split(",")[0]) != STOP:
        fail(f"the stopped run's ledger ends at {rows[-1].split(',')[0]} s, expected {STOP}")
    stopped_summary = (out / "summary.csv").read_text().splitlines()[-1].split(",")[0]
    print(f"stopped at t = {STOP} s (last summary row at {stopped_summary} s: the stop's own row)")
    err = run(build, stopped, out, "--continue")
    if "continuing" not in err:
        fail(f"the runner did not say it continues:\n{err}")
    for name in CSV_FILES:
        if (out / name).read_bytes() != (ref_out / name).read_bytes():
            fail(f"{name} of the continued run differs from the uninterrupted one")
        print(f"{name}: identical byte for byte ({len((out / name).read_text().splitlines())} lines)")
    compare_h5("particles.h5", out / "particles.h5", ref_out / "particles.h5")
    compare_h5("fields.h5", out / "fields.h5", ref_out / "fields.h5")
    for name in ("particles.log", "fluid.log"):
        if "---- kiln: continued" not in (out / name).read_text():
            fail(f"{name} does not hold both runs")
    check_books(out)
    run(build, plain, plain_out)
    for name in ("summary.csv", "ledger.csv"):
        d = max_relative_difference(out / name, plain_out / name)
        print(f"{name}: continued vs. an uninterrupted run without restart points: max relative difference {d:.2e}")
        if d > 1e-2:
            fail(f"{name}: the continued run is {d:.2e} away from an uninterrupted one")


def stop_and_continue(build, scene_path, out, plain_out, how):
    runner = harness.start_runner(build.resolve(), scene_path, out)
    if not harness.wait_for_rows(out / "ledger.csv", 30, 60, runner):
        runner.kill()
        fail(f"the run did not get going: {runner.communicate()[1][-2000:]}")
    if how == "ctrl-c":
        runner.send_signal(signal.SIGINT)
    else:
        harness.kill(harness.pid_of(out, "kiln-fluid"), signal.SIGTERM)
    _, stderr = runner.communicate(timeout=90)
    print(f"{how}: runner status {runner.returncode}")
    if how == "ctrl-c" and runner.returncode != 130:
        fail(f"Ctrl-C: status {runner.returncode}, expected 130:\n{stderr}")
    err = run(build, scene_path, out, "--continue")
    said = [line for line in err.splitlines() if "continuing" in line]
    print(said[0] if said else "no 'continuing' line")
    for name in ("summary.csv", "ledger.csv", "balance.csv"):
        a = np.genfromtxt(out / name, delimiter=",", names=True)
        b = np.genfromtxt(plain_out / name, delimiter=",", names=True)
        if a.shape != b.shape or not np.array_equal(a["time_s"], b["time_s"]):
            fail(f"{how}: {name} has rows at other times than an uninterrupted run's")
    d = max_relative_difference(out / "summary.csv", plain_out / "summary.csv")
    print(f"{how}: continued run's summary.csv vs. an uninterrupted run: max relative difference {d:.2e}")
    if d > 1e-3:
        fail(f"{how}: {d:.2e} away from an uninterrupted run")
    check_books(out)


def signals(build, work):
    scene_path = harness.long_scene(work / "scene.toml", 400.0)
    run(build, scene_path, work / "plain")
    stop_and_continue(build, scene_path, work / "ctrl-c", work / "plain", "ctrl-c")
    stop_and_continue(build, scene_path, work / "fluid-sigterm", work / "plain", "fluid-sigterm")


def mismatch(build, work):
    early = scene(work, "early", "serial", {"stop_after_windows": 8})
    late = scene(work, "late", "serial", {"stop_after_windows": STOP})
    run(build, early, work / "early", expect=130)
    run(build, late, work / "late", expect=130)
    shutil.copy(work / "early" / "fluid_restart.h5", work / "late" / "fluid_restart.h5")
    err = run(build, late, work / "late", "--continue", expect=2)
    line = [line for line in err.splitlines() if "error:" in line]
    if not line or "window 17" not in line[0] or "window 8" not in line[0]:
        fail(f"no one-line refusal naming both windows:\n{err}")
    print(f"refused: {line[0]}")
    (work / "late" / "fluid_restart.h5").unlink()
    err = run(build, late, work / "late", "--continue", expect=2)
    print(f"refused: {[line for line in err.splitlines() if 'error:' in line][0]}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("case", choices=("serial", "parallel", "dem", "signals", "mismatch"))
    args = parser.parse_args()
    work = harness.fresh(args.work / args.case)
    if args.case == "mismatch":
        mismatch(args.build, work)
    elif args.case == "signals":
        signals(args.build, work)
    else:
        continued(args.build, work, "serial" if args.case == "dem" else args.case, args.case == "dem")
    print("PASS")


if __name__ == "__main__":
    main()
