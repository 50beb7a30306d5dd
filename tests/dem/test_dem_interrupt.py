#!/usr/bin/python3
"""Ctrl-C (SIGINT) to a DEM-only kiln-particles run ends it within seconds with exit status 130 and
leaves complete outputs: every dem_summary.csv row, a snapshot file whose groups match its XDMF
frames, and restart.h5; a second run with [dem] restart_from continues from the stop time with the
same particles.

Usage: test_dem_interrupt.py BUILD_DIR WORK_DIR
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "..", "cases", "dem_settle_box", "scene.toml")


def scene(end_time_s, restart_from=None):
    """The shipped dem_settle_box scene, run longer (or continued), with outputs every 0.02 s."""
    text = open(CASE).read()
    for old, new in (("end_time_s = 0.6", f"end_time_s = {end_time_s}"),
                     ("output_interval_s = 0.05", "output_interval_s = 0.02"),
                     ("restart_interval_s = 0.3", f'restart_from = "{restart_from}"' if restart_from else "")):
        if old not in text:
            fail(f"{CASE} no longer has '{old}'; update this test")
        text = text.replace(old, new)
    return text


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def summary_rows(folder):
    path = os.path.join(folder, "dem_summary.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r.get("rebuilds")]  # a complete row ends with rebuilds


def run(particles, scene_text, folder, name):
    os.makedirs(folder, exist_ok=True)
    scene = os.path.join(folder, f"{name}.toml")
    with open(scene, "w") as f:
        f.write(scene_text)
    log = open(os.path.join(folder, f"{name}.log"), "w")
    return subprocess.Popen([particles, scene, "--out", os.path.join(folder, name), "--threads", "1"],
                            stdout=log, stderr=subprocess.STDOUT)


def check_snapshots(folder):
    """The snapshot file opens and its XDMF lists exactly its snapshots; returns their number."""
    with h5py.File(os.path.join(folder, "particles.h5"), "r") as f:
        groups = len(f["snapshots"])
    frames = open(os.path.join(folder, "particles.xmf")).read().count("<Grid Name=") - 1  # minus the collection
    if groups < 2 or frames != groups:
        fail(f"particles.h5 holds {groups} snapshots, particles.xmf lists {frames}")
    return groups


def main():
    build, work = sys.argv[1], sys.argv[2]
    particles = os.path.join(build, "particles", "kiln-particles")
    shutil.rmtree(work, ignore_errors=True)
    first = run(particles, scene(50.0), work, "first")
    out = os.path.join(work, "first")
    deadline = time.monotonic() + 120
    while len(summary_rows(out)) < 3:
        if first.poll() is not None:
            fail(f"the run ended (status {first.returncode}) before it was interrupted")
        if time.monotonic() > deadline:
            first.kill()
            fail("no three summary rows within 120 s")
        time.sleep(0.2)
    first.send_signal(signal.SIGINT)
    sent = time.monotonic()
    try:
        status = first.wait(timeout=20)
    except subprocess.TimeoutExpired:
        first.kill()
        fail("still running 20 s after SIGINT")
    print(f"exit status {status} {time.monotonic() - sent:.2f} s after SIGINT")
    if status != 130:
        fail(f"exit status {status}, expected 130 (stopped on request)")
    rows = summary_rows(out)
    t_stop = float(rows[-1]["time_s"])
    n = int(rows[-1]["particles"])
    if not 0 < t_stop < 50:
        fail(f"last summary row at t = {t_stop}")
    print(f"stopped at t = {t_stop} s with {n} particles; {check_snapshots(out)} snapshots")
    restart = os.path.join(out, "restart.h5")
    if not os.path.exists(restart):
        fail("no restart.h5 after the stop")

    second = run(particles, scene(round(t_stop + 0.04, 6), restart), work, "second")
    if second.wait(timeout=120) != 0:
        fail(f"the continued run failed (status {second.returncode}); see {work}/second.log")
    rows2 = summary_rows(os.path.join(work, "second"))
    if not rows2:
        fail("the continued run wrote no summary")
    if int(rows2[-1]["particles"]) != n or abs(float(rows2[-1]["time_s"]) - (t_stop + 0.04)) > 1e-9:
        fail(f"continued run ended at t = {rows2[-1]['time_s']} with {rows2[-1]['particles']} particles, "
             f"expected t = {t_stop + 0.04} with {n}")
    print(f"continued from t = {t_stop} to {rows2[-1]['time_s']} s with {n} particles")
    print("PASS")


if __name__ == "__main__":
    main()
