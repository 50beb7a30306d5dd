#!/usr/bin/python3
"""Impossible values from the peer, and a fluid that runs away (issue 13, item 2), with the real solvers:

  gas:<FIELD>=<VALUE>     kiln-particles (cases/single_particle_coupled) against bridge/tests/faults/
                          fault_peer.py as a fluid that sends plausible gas, and in window 1 VALUE in cell
                          22 (2, 1, 1), the particle's
  source:<FIELD>=<VALUE>  kiln-fluid (the same scene) against fault_peer.py as a controller that sends no
                          sources, and in window 1 VALUE in cell 4
  heat-runaway            kiln-fluid against a controller that sends 1e12 W/m3 of heat everywhere

The solver must stop within seconds with one line naming field, cell (index and i, j, k) and value
(runaway: the gas temperature it reached), a non-zero exit (64 + 20, bad_value; 3 for the fluid's own
blow-up), the peer must get ABORT with the matching code, and every CSV written so far must hold
finite numbers only. On main the particle side took every value and ended with exit 0 (NaN gas: NaN
in summary.csv and ledger.csv).

Usage: test_bad_values.py BUILD_DIR WORK_DIR CASE
"""
import argparse
import csv
import math
import pathlib
import subprocess
import sys
import time

import harness

ROOT = harness.ROOT
FAULT_PEER = ROOT / "bridge" / "tests" / "faults" / "fault_peer.py"
BLOCK = "0,0,0,0.03,0.03,0.03,5,3,3"  # the scene's 5 x 3 x 3 cells of 30 mm
ENDS_WITHIN_S = 30.0                 # generous: it takes well under a second after the bad window
BAD_VALUE_STATUS = 64 + 20


def run(solver, peer, out):
    """Starts the peer (it binds when it is the controller), then the solver; returns both results."""
    started = time.monotonic()
    p = subprocess.Popen(peer, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=harness.environment())
    if "controller" in peer:
        time.sleep(0.3)
    s = subprocess.Popen(solver, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=harness.environment())
    try:
        _, s_err = s.communicate(timeout=ENDS_WITHIN_S)
        p_out, _ = p.communicate(timeout=ENDS_WITHIN_S)
    except subprocess.TimeoutExpired:
        s.kill()
        p.kill()
        sys.exit(f"hang: still running after {ENDS_WITHIN_S} s")
    return s.returncode, s_err, p.returncode, p_out, time.monotonic() - started


def csv_problems(out):
    """Non-finite numbers in any CSV of the run folder (what was written must be right)."""
    problems = []
    for path in sorted(out.glob("*.csv")):
        with open(path) as f:
            for n, row in enumerate(csv.reader(f), 1):
                for cell in row:
                    try:
                        v = float(cell)
                    except ValueError:
                        continue
                    if not math.isfinite(v):
                        problems.append(f"{path.name}:{n}: {cell}")
                        break
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", type=pathlib.Path)
    ap.add_argument("work", type=pathlib.Path)
    ap.add_argument("case")
    args = ap.parse_args()
    build = args.build.resolve()
    name = args.case.replace(":", "_").replace("=", "_")
    out = harness.fresh(args.work / name)
    endpoint = f"ipc://{out}/kiln-bridge.sock"
    scene = str(harness.COUPLED_SCENE)
    kind, _, bad = args.case.partition(":")
    field, _, value = bad.partition("=")
    if kind == "gas":
        solver = [str(build / "particles" / "kiln-particles"), scene, "--out", str(out), "--threads", "1"]
        peer = ["/usr/bin/python3", str(FAULT_PEER), "fluid", endpoint, "bad-value", "--block", BLOCK, "--bad", bad,
                "--bad-cell", "22"]
        want_status, want_words = BAD_VALUE_STATUS, [field, "at cell 22 (i = 2, j = 1, k = 1) in window 1", "must be finite"]
    elif kind == "source":
        solver = [str(build / "fluid" / "kiln-fluid"), scene, "--out", str(out), "--threads", "1"]
        peer = ["/usr/bin/python3", str(FAULT_PEER), "controller", endpoint, "bad-value", "--bad", bad]
        want_status, want_words = BAD_VALUE_STATUS, [field, "at cell 4 (i = 4, j = 0, k = 0) in window 1", "must be finite"]
    elif kind == "heat-runaway":
        solver = [str(build / "fluid" / "kiln-fluid"), scene, "--out", str(out), "--threads", "1"]
        peer = ["/usr/bin/python3", str(FAULT_PEER), "controller", endpoint, "heat-runaway"]
        want_status, want_words = 3, ["the gas temperature reached", "which must be finite and in [50, 10000] K",
                                      "heat_source there (1e+12 W/m3) adds more heat"]
    else:
        sys.exit(f"unknown case {args.case}")
    status, err, peer_status, peer_out, seconds = run(solver, peer, out)
    problems = []
    errors = [line for line in err.splitlines() if "[error]" in line]
    if status != want_status:
        problems.append(f"exit status {status}, expected {want_status}")
    if len(errors) != 1:
        problems.append(f"{len(errors)} error lines, expected one")
    for w in want_words:
        if not any(w in line for line in errors):
            problems.append(f"no '{w}' in the error line")
    if peer_status != 0:
        problems.append(f"the peer did not get the expected ABORT: {peer_out.strip()}")
    problems += csv_problems(out)
    print(f"{args.case}: exit {status} after {seconds:.1f} s: {errors[-1] if errors else '(no error line)'}")
    if problems:
        print("\n".join(problems) + "\n---- solver stderr (tail) ----\n" + err[-3000:], file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
