#!/usr/bin/python3
"""A coupled run through the runner (cases/runner/kiln_run.py) with the real processes, ended half-way:

  kill-fluid      SIGKILL to kiln-fluid
  kill-particles  SIGKILL to kiln-particles
  interrupt       SIGINT to the runner (Ctrl-C)
  stop-fluid      SIGSTOP to kiln-fluid: kiln-particles loses its peer ([coupling] peer_timeout_s = 2)
  stop-particles  SIGSTOP to kiln-particles: kiln-fluid loses its peer

Each must end the whole run within seconds (both processes gone), the runner must exit non-zero
(130 for Ctrl-C) with a one-line cause that names the process that died, both logs must be kept
and every HDF5 output must read (the XDMF index too). Ctrl-C must also leave books that close
across both processes. A stopped process is the cause of its peer's failure: the runner must say
that it is stopped while the run waits, and its one-line cause must name the stopped process, not the
peer that reported the lost connection (issue 13, item 9). The scene is cases/single_particle_coupled made 50x longer, so that the
kill lands in the middle of the run.

Usage: test_failures.py BUILD_DIR WORK_DIR {kill-fluid,kill-particles,interrupt}
"""
import argparse
import pathlib
import signal
import sys
import time

import harness
import check_xdmf

SOLVERS_END_WITHIN_S = 5.0   # the bridge notices a closed socket at once; the runner stops the rest after 3 s
STOPPED_END_WITHIN_S = 20.0  # a stopped peer: peer_timeout_s (2 s), the runner's 3 s grace, SIGTERM, 5 s, SIGKILL
CASES = ("kill-fluid", "kill-particles", "interrupt", "stop-fluid", "stop-particles")
RUNNER_ENDS_WITHIN_S = 45.0  # then it writes run.xmf, checks the books and draws the plots


def alive(pid):
    try:
        return "State:\tZ" not in pathlib.Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("case", choices=CASES)
    args = parser.parse_args()
    work = harness.fresh(args.work / args.case)
    out = work / "run"
    scene = harness.long_scene(work / "scene.toml", end_time_s=20000.0)
    if args.case.startswith("stop-"):
        text = scene.read_text()
        if '\n[coupling]\n' not in text:
            sys.exit(f"{scene}: no [coupling] table to add peer_timeout_s to")
        scene.write_text(text.replace('\n[coupling]\n', '\n[coupling]\npeer_timeout_s = 2.0\n', 1))
    runner = harness.start_runner(args.build.resolve(), scene, out)
    problems = []
    if not harness.wait_for_rows(out / "ledger.csv", 30, 60, runner):
        runner.kill()
        sys.exit(f"the run did not get going: {runner.communicate()[1][-2000:]}")
    fluid, particles = harness.pid_of(out, "kiln-fluid"), harness.pid_of(out, "kiln-particles")
    if not fluid or not particles:
        runner.kill()
        sys.exit(f"solver processes not found (fluid {fluid}, particles {particles})")
    hit = time.monotonic()
    if args.case == "kill-fluid":
        harness.kill(fluid)
    elif args.case == "kill-particles":
        harness.kill(particles)
    elif args.case == "stop-fluid":
        harness.kill(fluid, signal.SIGSTOP)
    elif args.case == "stop-particles":
        harness.kill(particles, signal.SIGSTOP)
    else:
        runner.send_signal(signal.SIGINT)
    gone = None
    while time.monotonic() - hit < 40 and gone is None:
        if not any(alive(pid) for pid in (fluid, particles)):
            gone = time.monotonic() - hit
        time.sleep(0.02)
    try:
        _, stderr = runner.communicate(timeout=60)
    except Exception:
        runner.kill()
        for pid in (fluid, particles):
            harness.kill(pid)
        sys.exit("the runner did not end within 60 s")
    took = time.monotonic() - hit
    print(f"{args.case}: both solvers gone {gone if gone is None else f'{gone:.2f}'} s later, the runner ended "
          f"{took:.2f} s later with status {runner.returncode}")
    allowed = STOPPED_END_WITHIN_S if args.case.startswith("stop-") else SOLVERS_END_WITHIN_S
    if gone is None or gone > allowed:
        problems.append(f"the solvers took {gone} s to end (allowed {allowed} s)")
    if took > RUNNER_ENDS_WITHIN_S:
        problems.append(f"the runner took {took:.1f} s to end (allowed {RUNNER_ENDS_WITHIN_S} s)")
    for pid, name in ((fluid, "kiln-fluid"), (particles, "kiln-particles")):
        if alive(pid):
            problems.append(f"{name} (pid {pid}) still runs")
            harness.kill(pid)
    errors = [line for line in stderr.splitlines() if line.startswith("kiln: error:")]
    print("cause:", errors[-1] if errors else "(none)")
    if args.case == "interrupt":
        if runner.returncode != 130:
            problems.append(f"exit status {runner.returncode}, expected 130")
        stopped = [line for line in stderr.splitlines() if line.startswith("kiln: stopped on request")]
        if errors or not stopped or "--continue" not in stopped[-1]:
            problems.append("no 'stopped on request ... --continue' line, or an error line: " + "; ".join(errors))
        logs = (out / "particles.log").read_text() + (out / "fluid.log").read_text()
        if "[error]" in logs:
            problems.append("a process logged an error on Ctrl-C: " +
                            next(line for line in logs.splitlines() if "[error]" in line))
    elif args.case.startswith("stop-"):
        stopped = "kiln-" + args.case[len("stop-"):]
        if runner.returncode == 0:
            problems.append("the runner exited with status 0")
        if len(errors) != 1 or not errors[0].startswith(f"kiln: error: {stopped} failed: it was stopped (SIGSTOP"):
            problems.append(f"the cause does not name {stopped}, stopped, first: {errors}")
        noted = [line for line in stderr.splitlines() if line.startswith(f"kiln: {stopped} (pid ")]
        if not noted or "is stopped" not in noted[0]:
            problems.append(f"the runner did not say that {stopped} is stopped while the run waited")
    else:
        dead = "kiln-fluid" if args.case == "kill-fluid" else "kiln-particles"
        if runner.returncode == 0:
            problems.append("the runner exited with status 0")
        if len(errors) != 1:
            problems.append(f"{len(errors)} error lines, expected exactly one: {errors}")
        elif not errors[0].startswith(f"kiln: error: {dead} failed: killed by SIGKILL"):
            problems.append(f"the cause does not name {dead} killed by SIGKILL first: {errors[0]}")
    for log in ("particles.log", "fluid.log"):
        if not (out / log).exists() or (out / log).stat().st_size == 0:
            problems.append(f"{log} missing or empty")
    for h5 in ("particles.h5", "fields.h5"):
        if not (out / h5).exists():
            problems.append(f"{h5} missing")
        elif found := harness.h5_problems(out / h5):
            problems.append(f"{h5} does not read: {found}")
    if (out / "run.xmf").exists():
        problems += check_xdmf.problems(out / "run.xmf", ["gas", "particles"])
    else:
        problems.append("no run.xmf")
    if args.case == "interrupt":
        summary = out / "ledger_summary.csv"
        text = summary.read_text() if summary.exists() else ""
        if not text or "LEAK" in text:
            problems.append(f"the books of the stopped run do not close: {text or 'no ledger_summary.csv'}")
    harness.verdict(problems)


if __name__ == "__main__":
    main()
