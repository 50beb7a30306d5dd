"""Helpers of the coupled-run integration tests: run the runner, make a longer scene, read outputs."""
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py

ROOT = pathlib.Path(__file__).resolve().parents[2]
RUNNER = ROOT / "cases" / "runner" / "kiln_run.py"
COUPLED_SCENE = ROOT / "cases" / "single_particle_coupled" / "scene.toml"


def fresh(path):
    path = pathlib.Path(path)
    shutil.rmtree(path, ignore_errors=True)
    path.mkdir(parents=True)
    return path


def environment():
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE", OMP_NUM_THREADS="1")
    env.pop("KILN_LOG_LEVEL", None)
    return env


def start_runner(build, scene, out, *extra):
    return subprocess.Popen(["/usr/bin/python3", str(RUNNER), "--build", str(build), str(scene), "--out", str(out),
                             "--threads", "1", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=environment())


def run_runner(build, scene, out, *extra, timeout=120):
    started = time.monotonic()
    p = start_runner(build, scene, out, *extra)
    stdout, stderr = p.communicate(timeout=timeout)
    return p.returncode, stderr, time.monotonic() - started


def long_scene(dst, end_time_s, window_s=None, source=COUPLED_SCENE):
    """The coupled single-particle scene with a later end (and optionally another window): long
    enough to be killed half-way."""
    text = source.read_text()
    text, n = re.subn(r"(?m)^end_time_s = .*$", f"end_time_s = {end_time_s!r}", text)
    if n != 1:
        sys.exit(f"{source}: no single end_time_s line to change")
    if window_s is not None:
        text, n = re.subn(r"(?m)^window_s = .*$", f"window_s = {window_s!r}", text)
        if n != 1:
            sys.exit(f"{source}: no single window_s line to change")
    dst = pathlib.Path(dst)
    dst.write_text(text)
    return dst


def rows(path):
    try:
        with open(path) as f:
            return max(0, sum(1 for _ in f) - 1)
    except OSError:
        return 0


def wait_for_rows(path, n, timeout_s, process=None):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if rows(path) >= n:
            return True
        if process is not None and process.poll() is not None:
            return False
        time.sleep(0.05)
    return False


def pid_of(log_dir, name, timeout_s=10):
    """The pid of a solver started by the runner, from /proc (its command line names the run folder)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for proc in pathlib.Path("/proc").iterdir():
            if not proc.name.isdigit():
                continue
            try:
                argv = (proc / "cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            if argv and argv[0].endswith(name.encode()) and str(log_dir).encode() in argv:
                return int(proc.name)
        time.sleep(0.05)
    return None


def h5_problems(path):
    """'' when an HDF5 file opens and every dataset in it reads, else what failed."""
    try:
        with h5py.File(path, "r") as f:
            bad = []

            def visit(name, obj):
                if isinstance(obj, h5py.Dataset):
                    try:
                        obj[()]
                    except OSError as e:
                        bad.append(f"{name}: {e}")
            f.visititems(visit)
            return "; ".join(bad)
    except OSError as e:
        return f"{path}: {e}"


def kill(pid, sig=signal.SIGKILL):
    try:
        os.kill(pid, sig)
    except ProcessLookupError:
        pass


def verdict(problems):
    """Prints each problem as a FAIL line and exits 1 when there is any, else 0."""
    for p in problems:
        print("FAIL:", p)
    sys.exit(1 if problems else 0)
