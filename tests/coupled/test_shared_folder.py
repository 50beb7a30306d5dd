#!/usr/bin/python3
"""Two runs into one folder (issue 13, item 6): the second must be refused at once, and the first must
finish untouched.

A coupled run (cases/single_particle_coupled made longer) runs through the runner into DIR. While it
runs, three others try the same folder: a second runner, and kiln-fluid and kiln-particles started by
hand with --out DIR (as docs/coupling.md shows for a by-hand run). Each must exit non-zero within a few
seconds with one error line that names the first run's holder (the runner's pid). The first run must
then end with status 0 and intact outputs: every window's ledger row, every output row, both logs
holding that run alone, HDF5 files that read and a sound run.xmf.

Usage: test_shared_folder.py BUILD_DIR WORK_DIR
"""
import argparse
import pathlib
import subprocess
import sys
import time

import check_xdmf
import harness

END_TIME_S = 3000.0    # 3000 windows of 1 s: about 20 s, long enough for three attempts on the folder
REFUSED_WITHIN_S = 10  # a refusal is at once; this bounds a hang, with margin for a loaded machine


def refusal(command, env, holder_pid):
    """Runs a second process on the folder; returns the problems with how it was refused."""
    started = time.monotonic()
    try:
        p = subprocess.run(command, capture_output=True, text=True, env=env, timeout=60)
    except subprocess.TimeoutExpired:
        return [f"{command[0]} on the busy folder did not end within 60 s"]
    took = time.monotonic() - started
    name = pathlib.Path(command[1] if command[0].endswith("python3") else command[0]).name
    errors = [line for line in (p.stdout + p.stderr).splitlines() if "error" in line]
    print(f"{name}: status {p.returncode} after {took:.2f} s: {errors[-1] if errors else '(no error line)'}")
    problems = []
    if p.returncode == 0:
        problems.append(f"{name} on the busy folder exited with status 0")
    if took > REFUSED_WITHIN_S:
        problems.append(f"{name} took {took:.1f} s to be refused")
    if len(errors) != 1 or f"pid {holder_pid}" not in errors[0] or "in use" not in errors[0]:
        problems.append(f"{name}: expected one error line saying the folder is in use by pid {holder_pid}: {errors}")
    if "Traceback" in p.stderr:
        problems.append(f"{name} printed a traceback")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    args = parser.parse_args()
    build = args.build.resolve()
    work = harness.fresh(args.work)
    out = work / "run"
    scene = harness.long_scene(work / "scene.toml", end_time_s=END_TIME_S)
    first = harness.start_runner(build, scene, out)
    if not harness.wait_for_rows(out / "ledger.csv", 20, 60, first):
        first.kill()
        sys.exit(f"the first run did not get going: {first.communicate()[1][-2000:]}")
    env = harness.environment()
    problems = []
    problems += refusal(["/usr/bin/python3", str(harness.RUNNER), "--build", str(build), str(scene), "--out", str(out),
                         "--threads", "1"], env, first.pid)
    for exe in ("fluid/kiln-fluid", "particles/kiln-particles"):
        problems += refusal([str(build / exe), str(scene), "--out", str(out), "--threads", "1"], env, first.pid)
    still_running = first.poll() is None
    try:
        _, stderr = first.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        first.kill()
        sys.exit("the first run did not end within 120 s")
    print(f"first run: status {first.returncode}")
    if not still_running:
        problems.append("the first run had ended before the others were refused: the test proves nothing")
    if first.returncode != 0:
        problems.append(f"the first run ended with status {first.returncode}: {stderr[-1500:]}")
    windows = int(END_TIME_S)  # window_s = 1
    if harness.rows(out / "ledger.csv") != windows:
        problems.append(f"ledger.csv has {harness.rows(out / 'ledger.csv')} rows, the run had {windows} windows")
    outputs = int(END_TIME_S / 5.0) + 1  # output_interval_s = 5, and t = 0
    if harness.rows(out / "summary.csv") != outputs:
        problems.append(f"summary.csv has {harness.rows(out / 'summary.csv')} rows, expected {outputs}")
    for log in ("particles.log", "fluid.log"):
        text = (out / log).read_text() if (out / log).exists() else ""
        starts = text.count("mode coupled") if log == "particles.log" else text.count("] coupled: ")
        if starts != 1 or "[error]" in text:
            problems.append(f"{log} does not hold the first run alone ({starts} starts, "
                            f"{'an' if '[error]' in text else 'no'} error line)")
    for h5 in ("particles.h5", "fields.h5"):
        if found := harness.h5_problems(out / h5):
            problems.append(f"{h5}: {found}")
    problems += check_xdmf.problems(out / "run.xmf", ["gas", "particles"], min_times=outputs)
    harness.verdict(problems)


if __name__ == "__main__":
    main()
