#!/usr/bin/python3
"""The command line of ./kiln and the runner (issue 13, item 12), each as a user meets it:

  ./kiln --version                     prints kiln's version (the one CMakeLists.txt declares)
  ./kiln run --help                    shows the runner's options, --build not among the required ones
  kiln_run.py SCENE -- --threads 1 --log-level warn
                                       what follows '--' goes to the processes (./kiln help shows it)
  kiln_run.py SCENE -- --out DIR       refused: the runner sets --out
  kiln_run.py SCENE --continue         without --out and no run folder: refused, nothing created
  kiln_run.py SCENE --out DIR --continue   on a run that finished: refused ("nothing to continue"),
                                       its outputs untouched
  kiln-particles --bogus, kiln-fluid MISSING.toml   status 2 (a command-line error), not CLI11's 105/109

Usage: test_cli.py BUILD_DIR WORK_DIR
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys

import harness

KILN = harness.ROOT / "kiln"
PRESCRIBED = harness.ROOT / "cases" / "single_particle" / "scene.toml"


def runner(build, *args, cwd=None):
    p = subprocess.run(["/usr/bin/python3", str(harness.RUNNER), "--build", str(build), *map(str, args)],
                       capture_output=True, text=True, env=harness.environment(), cwd=cwd, timeout=300)
    return p.returncode, p.stderr


def one_error(stderr, words):
    errors = [line for line in stderr.splitlines() if line.startswith("kiln: error:")]
    return len(errors) == 1 and all(w in errors[0] for w in words) and "Traceback" not in stderr


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    args = parser.parse_args()
    build, work = args.build.resolve(), harness.fresh(args.work)
    problems = []

    declared = re.search(r"project\(kiln VERSION ([0-9.]+)", (harness.ROOT / "CMakeLists.txt").read_text())[1]
    p = subprocess.run([str(KILN), "--version"], capture_output=True, text=True, timeout=60)
    print(f"./kiln --version: {p.returncode}: {p.stdout.strip()}")
    if p.returncode != 0 or not p.stdout.startswith(f"kiln {declared}"):
        problems.append(f"./kiln --version said {p.stdout.strip()!r} {p.stderr.strip()!r}, not 'kiln {declared}'")

    p = subprocess.run([str(KILN), "run", "--help"], capture_output=True, text=True, timeout=60)
    usage = p.stdout.splitlines()[0] if p.stdout else ""
    print(f"./kiln run --help: {p.returncode}: {usage}")
    if p.returncode != 0 or not usage.startswith("usage: ./kiln run") or "--build" in usage or "-- SOLVER ARGS" not in usage:
        problems.append(f"./kiln run --help: status {p.returncode}, usage line {usage!r}")

    code, err = runner(build, PRESCRIBED, "--out", work / "passed", "--", "--threads", "1", "--log-level", "warn")
    log = (work / "passed" / "particles.log").read_text() if (work / "passed" / "particles.log").exists() else ""
    print(f"-- --threads 1 --log-level warn: status {code}; {len(log.splitlines())} log lines")
    if code != 0 or "[info]" in log:
        problems.append(f"solver args after '--' were not passed on: status {code}, {err[-500:]}")

    code, err = runner(build, PRESCRIBED, "--out", work / "owned", "--", "--out", work / "elsewhere")
    print(f"-- --out: status {code}")
    if code != 2 or not one_error(err, ["--out"]) or (work / "elsewhere").exists():
        problems.append(f"'-- --out DIR' was not refused with one line and status 2: {code} {err[-500:]}")

    for command in ([build / "particles" / "kiln-particles", "--bogus"], [build / "fluid" / "kiln-fluid", work / "none.toml"]):
        p = subprocess.run([str(c) for c in command], capture_output=True, text=True, timeout=60)
        print(f"{command[0].name} {command[1]}: status {p.returncode}")
        if p.returncode != 2:
            problems.append(f"{command[0].name} with a wrong command line exited {p.returncode}, not 2")

    cwd = work / "cwd"
    cwd.mkdir()
    code, err = runner(build, harness.COUPLED_SCENE, "--continue", cwd=cwd)
    print(f"--continue without a run: status {code}: {err.strip().splitlines()[-1:]}")
    if code != 2 or not one_error(err, ["no run in", "--out"]) or any(cwd.iterdir()):
        problems.append(f"--continue without a run folder: status {code}, created {list(cwd.iterdir())}: {err[-500:]}")

    scene = work / "restarts.toml"
    text = harness.COUPLED_SCENE.read_text()
    scene.write_text(text.replace("\nwindow_s = 1.0\n", "\nwindow_s = 1.0\nrestart_interval_s = 100.0\n", 1))
    out = work / "finished"
    code, err = runner(build, scene, "--out", out, "--threads", "1")
    if code != 0 or not (out / "particles_restart.h5").exists():
        problems.append(f"the run with restart points did not finish with them: {code} {err[-800:]}")
    else:
        before = {f.name: f.read_bytes() for f in out.iterdir() if f.suffix in (".csv", ".h5", ".log")}
        code, err = runner(build, scene, "--out", out, "--continue", "--threads", "1")
        print(f"--continue on a finished run: status {code}: {err.strip().splitlines()[-1:]}")
        after = {f.name: f.read_bytes() for f in out.iterdir() if f.suffix in (".csv", ".h5", ".log")}
        if code != 2 or not one_error(err, [f"the run in {out} finished at t = 400 s", "nothing to continue"]):
            problems.append(f"--continue on a finished run was not refused: status {code}: {err[-800:]}")
        changed = sorted(k for k in before.keys() | after.keys() if before.get(k) != after.get(k))
        if changed:
            problems.append(f"--continue on a finished run changed {changed}")
    harness.verdict(problems)


if __name__ == "__main__":
    main()
