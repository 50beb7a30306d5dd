#!/usr/bin/python3
"""A coupled run refused at its start leaves no files that look like a run (issue 13, item 14).

  scene-error    the particle side rejects the scene ([drying] model that does not exist) while the
                 fluid accepts it: the runner's check refuses it before either process starts, with
                 status 2 and one line at file:line, and creates no run folder at all
  first-window   the first window's sources cannot be sent (a 40 mm particle in a 30 mm cell: solid volume
                 fraction 1.24): kiln-particles checks them before they leave and aborts, after both sides
                 wrote their t = 0 rows and snapshots; kiln-fluid, which receives the ABORT, may exit first

After the first window's refusal the runner must exit non-zero with one error line naming the process that refused, keep
both logs, and leave none of the output files (summary.csv, ledger.csv, particles.h5, fields.h5,
balance.csv, probes.csv, zones.csv, run.xmf, plots, restart files) in the folder.

Usage: test_refused.py BUILD_DIR WORK_DIR {scene-error,first-window}
"""
import argparse
import pathlib
import re
import subprocess

import harness

OUTPUT_FILES = ("summary.csv", "ledger.csv", "particles.h5", "fields.h5", "fields.xmf", "balance.csv", "probes.csv",
                "zones.csv", "run.xmf", "run_particles.h5", "ledger_summary.csv", "drying.png", "zones.png",
                "probes.png", "krischer.png", "particles_restart.h5", "fluid_restart.h5")


def refused_scene(case, path):
    text = harness.COUPLED_SCENE.read_text()
    if case == "scene-error":
        text, n = re.subn(r'(?m)^(\[drying\]\nmodel = )"[a-z_]+"', r'\1"no_such_drying_model"', text)
        who = "kiln-particles"
    else:
        text, n = re.subn(r"(?m)^diameter_m = 3\.0e-3", "diameter_m = 0.04", text)
        who = "kiln-particles"
    if n != 1:
        raise SystemExit(f"{harness.COUPLED_SCENE}: no line to change for {case}")
    path.write_text(text)
    return who


def scene_error(code, stderr, took, out):
    errors = [line for line in stderr.splitlines() if "error" in line]
    print(f"status {code} after {took:.1f} s: {errors}")
    problems = []
    if code != 2:
        problems.append(f"expected the scene error's status 2, got {code}")
    if len(errors) != 1 or not re.search(r"scene\.toml:\d+: \[drying\] model", errors[0]):
        problems.append(f"expected one error line at scene.toml:LINE naming [drying] model: {errors}")
    if out.exists():
        problems.append(f"a scene refused by the check created {out} ({sorted(p.name for p in out.iterdir())})")
    harness.verdict(problems)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("case", choices=("scene-error", "first-window"))
    args = parser.parse_args()
    work = harness.fresh(args.work / args.case)
    who = refused_scene(args.case, work / "scene.toml")
    out = work / "run"
    try:
        code, stderr, took = harness.run_runner(args.build.resolve(), work / "scene.toml", out, timeout=90)
    except subprocess.TimeoutExpired:
        raise SystemExit("the runner did not end within 90 s")
    if args.case == "scene-error":
        scene_error(code, stderr, took, out)
        return
    errors = [line for line in stderr.splitlines() if line.startswith("kiln: error:")]
    print(f"status {code} after {took:.1f} s: {errors}")
    print("left in the folder:", sorted(p.name for p in out.iterdir()))
    problems = []
    if code == 0:
        problems.append("the refused run exited with status 0")
    if len(errors) != 1 or not errors[0].startswith(f"kiln: error: {who} failed:"):
        problems.append(f"expected one error line naming {who} first: {errors}")
    left = [name for name in OUTPUT_FILES if (out / name).exists()]
    if left:
        problems.append(f"the refused run left {left}, which look like a run")
    for log in ("particles.log", "fluid.log"):
        if not (out / log).exists() or (out / log).stat().st_size == 0:
            problems.append(f"{log} missing or empty")
    harness.verdict(problems)


if __name__ == "__main__":
    main()
