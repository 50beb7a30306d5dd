#!/usr/bin/python3
"""Runs a kiln scene: launches the solver processes, supervises them, keeps their logs, draws plots.

Usage (normally through ./kiln run / ./kiln check):
    kiln_run.py --build BUILD_DIR SCENE.toml [--out DIR] [--threads N] [--check]

The scene's [run] mode decides which processes run:
    prescribed_gas, dem   kiln-particles alone
    coupled               kiln-particles and kiln-fluid joined by the bridge
Logs of each process go to the terminal and to DIR/<process>.log; the exit status is non-zero
with a one-line cause when a process fails. Ctrl-C stops every process cleanly.
"""
import argparse
import pathlib
import signal
import subprocess
import sys
import threading
import time
import tomllib

HERE = pathlib.Path(__file__).resolve().parent
PLOTS = HERE.parent / "plots"


def fail(message, code=1):
    print(f"kiln: error: {message}", file=sys.stderr)
    sys.exit(code)


def read_mode(scene):
    try:
        with open(scene, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        fail(f"{scene}: TOML syntax error: {e}", 2)
    except OSError as e:
        fail(f"{scene}: {e.strerror}", 2)
    mode = data.get("run", {}).get("mode")
    if mode is None:
        fail(f"{scene}: [run] mode is missing (prescribed_gas, dem or coupled)", 2)
    return mode, data


class Process:
    """A solver process whose stderr is copied to the terminal and to a log file."""

    def __init__(self, name, argv, log_path):
        self.name = name
        self.log = open(log_path, "w", encoding="utf-8")
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
        self.last_line = ""
        self.thread = threading.Thread(target=self._pump, daemon=True)
        self.thread.start()

    def _pump(self):
        for line in self.proc.stdout:
            self.log.write(line)
            self.log.flush()
            sys.stderr.write(line)
            if "[error]" in line or "error:" in line:
                self.last_line = line.strip()

    def wait(self):
        code = self.proc.wait()
        self.thread.join(timeout=5)
        self.log.close()
        return code

    def interrupt(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)


def stop_all(processes, grace_s):
    """Waits up to grace_s for every process to end on its own, then terminates, then kills."""
    deadline = time.monotonic() + grace_s
    for p in processes:
        while p.proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
    for p in processes:
        if p.proc.poll() is None:
            p.proc.terminate()
    deadline = time.monotonic() + 5
    for p in processes:
        while p.proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        if p.proc.poll() is None:
            p.proc.kill()


def supervise(processes, out):
    """Runs until every process has ended. When one fails, the others get a few seconds to notice
    through the bridge (they exit on their own with the peer named), then they are stopped. Ctrl-C
    is passed on: each process stops at its next window with complete output files."""
    interrupted = []

    def on_sigint(signum, frame):
        if not interrupted:
            print("kiln: interrupted, stopping " + " and ".join(p.name for p in processes), file=sys.stderr)
        interrupted.append(True)
        for p in processes:
            p.interrupt()

    signal.signal(signal.SIGINT, on_sigint)
    failed = None
    while any(p.proc.poll() is None for p in processes):
        for p in processes:
            code = p.proc.poll()
            if code not in (None, 0) and failed is None and not interrupted:
                failed = p
                others = [q for q in processes if q is not p]
                stop_all(others, grace_s=15)
        time.sleep(0.2)
    codes = {p.name: p.wait() for p in processes}
    if interrupted:
        fail(f"stopped on request; outputs up to the last window are in {out}", 130)
    bad = [p for p in processes if codes[p.name] != 0]
    if bad:
        first = failed or bad[0]
        code = codes[first.name]
        cause = first.last_line or f"exited with status {code}"
        logs = ", ".join(str(out / f"{p.name}.log") for p in processes)
        fail(f"{first.name} failed: {cause} (logs: {logs})", code if 0 < code < 128 else 1)


def run_single(exe, args, out, name):
    out.mkdir(parents=True, exist_ok=True)
    supervise([Process(name, [str(exe)] + args, out / f"{name}.log")], out)


def fluid_command(build, scene, data):
    """kiln-fluid by default; [coupling] fluid = "path/to/code" starts another fluid code (a .py file
    runs with Debian's python3) with the same arguments: SCENE --out DIR."""
    fluid = data.get("coupling", {}).get("fluid", "kiln-fluid")
    if fluid == "kiln-fluid":
        return [str(build / "fluid" / "kiln-fluid")]
    path = (scene.parent / fluid).resolve()
    if not path.exists():
        fail(f"{scene}: [coupling] fluid = '{fluid}' not found (looked for {path})", 2)
    return ["/usr/bin/python3", str(path)] if path.suffix == ".py" else [str(path)]


def run_coupled(build, scene, data, out, threads):
    out.mkdir(parents=True, exist_ok=True)
    common = [str(scene), "--out", str(out), "--threads", str(threads)]
    # The particle side binds the bridge endpoint; the fluid connects (and retries until it is there).
    particles = Process("particles", [str(build / "particles" / "kiln-particles")] + common, out / "particles.log")
    fluid = Process("fluid", fluid_command(build, scene, data) + common, out / "fluid.log")
    supervise([particles, fluid], out)


def plot(out):
    if (out / "summary.csv").exists():
        subprocess.run([sys.executable, str(PLOTS / "drying_curves.py"), str(out)], check=False)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("scene", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--check", action="store_true", help="validate the scene, run nothing")
    args = parser.parse_args()

    scene = args.scene.resolve()
    mode, data = read_mode(scene)
    particles = args.build / "particles" / "kiln-particles"
    out = (args.out or pathlib.Path("runs") / scene.parent.name).resolve()
    common = [str(scene), "--threads", str(args.threads)]
    if args.check:
        code = subprocess.run([str(particles)] + common + ["--check"]).returncode
        if code == 0 and mode == "coupled" and data.get("coupling", {}).get("fluid", "kiln-fluid") == "kiln-fluid":
            code = subprocess.run([str(args.build / "fluid" / "kiln-fluid")] + common + ["--check"]).returncode
        sys.exit(code)
    if mode in ("prescribed_gas", "dem"):
        started = time.monotonic()
        run_single(particles, common + ["--out", str(out)], out, "particles")
        plot(out)
        print(f"kiln: {scene.name} finished in {time.monotonic() - started:.1f} s; results in {out}", file=sys.stderr)
    elif mode == "coupled":
        started = time.monotonic()
        run_coupled(args.build, scene, data, out, args.threads)
        plot(out)
        print(f"kiln: {scene.name} finished in {time.monotonic() - started:.1f} s; results in {out}", file=sys.stderr)
    else:
        fail(f"{scene}: [run] mode '{mode}' is not one of prescribed_gas, dem, coupled", 2)


if __name__ == "__main__":
    main()
