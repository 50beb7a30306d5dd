#!/usr/bin/python3
"""A full disk and a read-only folder (issue 13, item 7): every write is checked.

  full-coupled     a coupled run through the runner (cases/single_particle_coupled, made long) on a
                   2 MB file system: both processes must stop within seconds of the first failed write,
                   the runner must exit non-zero well before any stall timeout with one line that says
                   "disk full at PATH", its log copying must not die, no traceback and no HDF5 error
                   dump, and every file written before must read: HDF5 files whole, CSV files of whole
                   rows, fields.xmf sound.
  full-prescribed  kiln-particles alone (cases/particle_batch/scene_small.toml, an output every window)
                   on a 2 MB file system: status 4, one "disk full at" line, readable files.
  readonly         a read-only run folder: the runner, kiln-particles and kiln-fluid each exit with
                   status 4 and one error line, no traceback.

The small file system is a 2 MB tmpfs (needs root: mount -t tmpfs); where mounting is not allowed, the
processes get KILN_TEST_FILE_SIZE_LIMIT instead (a checked write that would let a file pass 1 MB fails
as on a full disk; the runner's own log writes are then not exercised) and a read-only folder is a
chmod 555 one (KILN_TEST_NO_MOUNT=1 takes that way where mounting would work).

Usage: test_disk_full.py BUILD_DIR WORK_DIR {full-coupled,full-prescribed,readonly}
"""
import argparse
import contextlib
import csv
import os
import pathlib
import re
import subprocess
import sys
import time

import check_xdmf
import harness

ENDS_WITHIN_S = 120      # from the start; the stall timeout (600 s) must not be what ends it
BOTH_STOP_WITHIN_S = 5   # between the first "disk full" line and the other process's last line
INJECTED_LIMIT = "1000000"  # above the first outputs (particles.h5 starts with 0.5 MB of chunks)


@contextlib.contextmanager
def small_disk(path, read_only=False):
    """Yields (folder, extra environment): a 2 MB tmpfs at `path` (read-only if asked), or a plain folder
    with the injected size limit (chmod 555 for read-only) where mounting is not allowed."""
    path.mkdir(parents=True, exist_ok=True)
    mounted = not os.environ.get("KILN_TEST_NO_MOUNT") and subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(path)], capture_output=True).returncode == 0
    try:
        if mounted and read_only:
            subprocess.run(["mount", "-o", "remount,ro", str(path)], check=True)
        elif read_only:
            path.chmod(0o555)
        print("small disk:", "2 MB tmpfs" if mounted else f"KILN_TEST_FILE_SIZE_LIMIT={INJECTED_LIMIT}",
              "(read-only)" if read_only else "")
        yield path, ({} if mounted else {"KILN_TEST_FILE_SIZE_LIMIT": INJECTED_LIMIT}), mounted
    finally:
        if mounted:
            subprocess.run(["umount", "-l", str(path)])
        else:
            path.chmod(0o755)


def whole_rows(path):
    """'' when every line of a CSV file has the header's number of fields, else what is wrong."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return ""
    bad = [k for k, r in enumerate(rows) if len(r) != len(rows[0])]
    text = path.read_bytes()
    if text and not text.endswith(b"\n"):
        return f"{path.name}: the last line is cut short"
    return f"{path.name}: rows {bad[:5]} are not whole" if bad else ""


def readable(out):
    problems = []
    for h5 in sorted(out.glob("*.h5")):
        if found := harness.h5_problems(h5):
            problems.append(f"{h5.name} does not read: {found}")
    for table in sorted(out.glob("*.csv")):
        if found := whole_rows(table):
            problems.append(found)
    for xmf in sorted(out.glob("*.xmf")):
        problems += check_xdmf.problems(xmf)
    if list(out.glob("*.tmp")):
        problems.append(f"temporary files left: {[p.name for p in out.glob('*.tmp')]}")
    return problems


def common_output_problems(text, code):
    problems = []
    if code == 0:
        problems.append("exit status 0 on a full disk")
    if "Traceback" in text:
        problems.append("a traceback")
    if "HDF5-DIAG" in text:
        problems.append("HDF5's error stack was printed")
    return problems


STAMP = re.compile(r"^\[(\d\d):(\d\d):(\d\d)\.(\d\d\d)\] \[(particles|fluid)\] ")


def seconds(m):
    return int(m[1]) * 3600 + int(m[2]) * 60 + int(m[3]) + int(m[4]) / 1000


def full_coupled(build, work):
    with small_disk(work / "disk") as (out, extra, mounted):
        scene = harness.long_scene(work / "scene.toml", end_time_s=20000.0)
        env = dict(harness.environment(), **extra)
        started = time.monotonic()
        runner = subprocess.Popen(["/usr/bin/python3", str(harness.RUNNER), "--build", str(build), str(scene),
                                   "--out", str(out), "--threads", "1"], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True, env=env)
        try:
            _, stderr = runner.communicate(timeout=ENDS_WITHIN_S + 30)
        except subprocess.TimeoutExpired:
            runner.kill()
            stderr = runner.communicate()[1]
        took = time.monotonic() - started
        print(f"runner: status {runner.returncode} after {took:.1f} s")
        print("\n".join(line for line in stderr.splitlines() if line.startswith("kiln:") or "[error]" in line))
        problems = common_output_problems(stderr, runner.returncode)
        if took > ENDS_WITHIN_S:
            problems.append(f"the run took {took:.0f} s to end on a full disk (allowed {ENDS_WITHIN_S} s)")
        errors = [line for line in stderr.splitlines() if line.startswith("kiln: error:")]
        if len(errors) != 1 or not re.search(rf"disk full at {re.escape(str(out))}/\S+", errors[0]):
            problems.append(f"expected one 'kiln: error: ... disk full at {out}/...' line: {errors}")
        elif "stopped by the runner" in errors[0]:
            problems.append("a process had to be stopped by the runner: it did not stop on its own")
        first = None
        last = {}
        for line in stderr.splitlines():
            if m := STAMP.match(line):
                last[m[5]] = seconds(m)
                if first is None and "[error]" in line and "disk full" in line:
                    first = seconds(m)
        if first is None:
            problems.append("no process said 'disk full'")
        elif max(last.values()) - first > BOTH_STOP_WITHIN_S:
            problems.append(f"the processes went on for {max(last.values()) - first:.1f} s after the first write "
                            f"failed (allowed {BOTH_STOP_WITHIN_S} s)")
        if mounted and not any("output goes on to the terminal only" in line for line in stderr.splitlines()):
            print("note: the logs were not what ran out of space")
        problems += readable(out)
        print(f"outputs: ledger.csv {harness.rows(out / 'ledger.csv')} rows, balance.csv "
              f"{harness.rows(out / 'balance.csv')} rows")
        return problems


def full_prescribed(build, work):
    scene = work / "scene.toml"
    text = (harness.ROOT / "cases/particle_batch/scene_small.toml").read_text()
    scene.write_text(re.sub(r"(?m)^output_interval_s = .*$", "output_interval_s = 1.0", text))
    with small_disk(work / "disk") as (out, extra, _):
        env = dict(harness.environment(), **extra)
        p = subprocess.run([str(build / "particles" / "kiln-particles"), str(scene), "--out", str(out), "--threads", "1"],
                           capture_output=True, text=True, env=env, timeout=300)
        errors = [line for line in p.stderr.splitlines() if "[error]" in line]
        print(f"kiln-particles: status {p.returncode}: {errors}")
        problems = common_output_problems(p.stderr, p.returncode)
        if p.returncode != 4 or len(errors) != 1 or f"disk full at {out}/" not in errors[0]:
            problems.append(f"expected status 4 and one 'disk full at {out}/...' line")
        problems += readable(out)
        return problems


SKIPPED = 77  # ctest SKIP_RETURN_CODE


def read_only(build, work):
    problems = []
    with small_disk(work / "disk", read_only=True) as (out, extra, mounted):
        if not mounted and os.geteuid() == 0:
            print("root writes into a chmod 555 folder: no read-only folder without mounting one; skipped")
            sys.exit(SKIPPED)
        env = dict(harness.environment(), **extra)
        runs = {"runner": ["/usr/bin/python3", str(harness.RUNNER), "--build", str(build), str(harness.COUPLED_SCENE),
                           "--out", str(out / "run"), "--threads", "1"],
                "kiln-particles": [str(build / "particles" / "kiln-particles"),
                                   str(harness.ROOT / "cases/single_particle/scene.toml"), "--out", str(out)],
                "kiln-fluid": [str(build / "fluid" / "kiln-fluid"), str(harness.COUPLED_SCENE), "--out", str(out)]}
        for name, command in runs.items():
            p = subprocess.run(command, capture_output=True, text=True, env=env, timeout=60)
            errors = [line for line in p.stderr.splitlines() if "error" in line]
            print(f"{name}: status {p.returncode}: {errors}")
            if p.returncode != 4 or len(errors) != 1 or "Traceback" in p.stderr:
                problems.append(f"{name} on a read-only folder: status {p.returncode} (expected 4), "
                                f"{len(errors)} error lines (expected one), "
                                f"{'a' if 'Traceback' in p.stderr else 'no'} traceback")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("work", type=pathlib.Path)
    parser.add_argument("case", choices=("full-coupled", "full-prescribed", "readonly"))
    args = parser.parse_args()
    work = harness.fresh(args.work / args.case)
    build = args.build.resolve()
    problems = {"full-coupled": full_coupled, "full-prescribed": full_prescribed, "readonly": read_only}[args.case](
        build, work)
    harness.verdict(problems)


if __name__ == "__main__":
    main()
