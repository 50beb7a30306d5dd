#!/usr/bin/python3
"""Runs every scene of the bad-input corpus (manifest.toml) through the runner twice, as a user would:
`kiln_run.py --check SCENE` and the run `kiln_run.py SCENE --out TMP`, and sorts each case into one class:

    clear           both refuse with the manifest's exit status and one error line holding its words
    unclear         a refusal, but with another status, without those words, or check and run disagree
    traceback       a Python traceback in the output
    crash           a process died of a signal (or the runner reports one killed)
    hang            no end within the time limit
    silently wrong  exit 0: the bad input was accepted

Prints the cases that are not clear and the tally per class; exits 1 when a case is not clear (a
case marked `depends` in the manifest waits for another area's change: it is counted and listed,
but does not fail the test).

    run_corpus.py BUILD_DIR [--jobs 2] [--timeout-s 30] [--only TEXT] [--work DIR] [--verbose]
"""
import argparse
import concurrent.futures
import os
import pathlib
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import tomllib

HERE = pathlib.Path(__file__).resolve().parent
RUNNER = HERE.parents[1] / "cases" / "runner" / "kiln_run.py"
CLASSES = ("clear", "unclear", "traceback", "crash", "hang", "silently wrong")
MEMORY_LIMIT = 4 << 30  # bytes of address space per process: a case that tries to allocate terabytes fails, not the machine
SIGNAL_WORDS = ("killed by SIG", "Segmentation fault", "Aborted (core dumped)", "terminate called", "core dumped")


def limit_memory():
    os.setsid()
    # A sanitizer build reserves terabytes of shadow memory: no address-space limit admits it, so
    # there a huge allocation is caught by ASAN_OPTIONS=allocator_may_return_null=1 (std::bad_alloc).
    if not os.environ.get("KILN_CORPUS_NO_MEMORY_LIMIT"):
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def launch(command, timeout_s):
    """(exit status or None on a timeout, output, seconds)."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive", PYTHONDONTWRITEBYTECODE="1")
    started = time.monotonic()
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            preexec_fn=limit_memory, env=env)
    try:
        out, _ = proc.communicate(timeout=timeout_s)
        code = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        code = None
    return code, out.decode("utf-8", errors="replace"), time.monotonic() - started


def error_lines(output, folder):
    """The error lines, with the case's folder left out (its name must not supply a word)."""
    return [line.replace(str(folder), "DIR") for line in output.splitlines() if "[error]" in line or "error:" in line]


def judge(code, output, case):
    """The class of one invocation and a short reason."""
    if code is None:
        return "hang", "no end within the time limit"
    if code < 0 or (code >= 128 and code != 130) or any(w in output for w in SIGNAL_WORDS):
        return "crash", f"exit {code}"
    if "Traceback (most recent call last)" in output:
        return "traceback", output.strip().splitlines()[-1] if output.strip() else ""
    if code == 0:
        return "silently wrong", "exit 0"
    words = [w.lower() for w in case["words"]]
    lines = error_lines(output, (HERE / case["file"]).parent)
    if code != case["exit"]:
        return "unclear", f"exit {code}, expected {case['exit']}: {lines[0] if lines else '(no error line)'}"
    if not any(all(w in line.lower() for w in words) for line in lines):
        return "unclear", f"no error line with {case['words']}: {lines[0] if lines else '(no error line)'}"
    return "clear", lines[0]


def run_case(case, build, work, timeout_s):
    scene = HERE / case["file"]
    out = work / case["file"].replace("/", "__").removesuffix(".toml")
    base = ["/usr/bin/python3", str(RUNNER), "--build", str(build)]
    checked = launch(base + ["--check", str(scene)], timeout_s)
    ran = launch(base + [str(scene), "--out", str(out), "--progress-s", "60"], timeout_s)
    shutil.rmtree(out, ignore_errors=True)
    verdicts = [judge(checked[0], checked[1], case), judge(ran[0], ran[1], case)]
    worst = max(verdicts, key=lambda v: CLASSES.index(v[0]))
    if worst[0] == "clear" and checked[0] != ran[0]:
        worst = ("unclear", f"check exits {checked[0]}, the run {ran[0]}")
    return case, worst, verdicts, checked, ran


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", type=pathlib.Path)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout-s", type=float, default=30.0, help="per invocation")
    parser.add_argument("--only", default="", help="run only the cases whose file contains this text")
    parser.add_argument("--work", type=pathlib.Path, help="folder for the runs' outputs (default: a temporary one)")
    parser.add_argument("--verbose", action="store_true", help="print every case, clear ones too")
    args = parser.parse_args()

    with open(HERE / "manifest.toml", "rb") as f:
        cases = [c for c in tomllib.load(f)["case"] if args.only in c["file"]]
    missing = [c["file"] for c in cases if not (HERE / c["file"]).is_file()]
    if missing:
        sys.exit(f"manifest names files that do not exist: {', '.join(missing)}")
    build = args.build.resolve()
    if args.work:
        args.work.mkdir(parents=True, exist_ok=True)
    work = pathlib.Path(tempfile.mkdtemp(prefix="kiln-corpus-", dir=args.work))
    started = time.monotonic()
    tally = {c: 0 for c in CLASSES}
    failures = []
    waiting = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        jobs = [pool.submit(run_case, c, build, work, args.timeout_s) for c in cases]
        for job in jobs:
            case, (cls, reason), verdicts, checked, ran = job.result()
            tally[cls] += 1
            timing = f"check {checked[2]:.1f} s, run {ran[2]:.1f} s"
            if cls != "clear":
                line = f"{cls:>14}  {case['file']}: {reason} ({timing}; check: {verdicts[0][0]}, run: {verdicts[1][0]})"
                (waiting if case.get("depends") else failures).append(line + (f" [waits for {case['depends']}]"
                                                                               if case.get("depends") else ""))
                print(line, flush=True)
            elif args.verbose:
                print(f"{cls:>14}  {case['file']}: {reason} ({timing})", flush=True)
    shutil.rmtree(work, ignore_errors=True)
    print(f"\n{len(cases)} bad inputs in {time.monotonic() - started:.0f} s: " +
          ", ".join(f"{tally[c]} {c}" for c in CLASSES))
    if waiting:
        print(f"{len(waiting)} of them wait for another area's change:\n  " + "\n  ".join(waiting))
    if failures:
        print(f"{len(failures)} not clear")
        sys.exit(1)


if __name__ == "__main__":
    main()
