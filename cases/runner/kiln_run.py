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


def run_single(exe, args, out, name):
    out.mkdir(parents=True, exist_ok=True)
    p = Process(name, [str(exe)] + args, out / f"{name}.log")

    def on_sigint(signum, frame):
        print(f"kiln: interrupted, stopping {name}", file=sys.stderr)
        p.interrupt()

    signal.signal(signal.SIGINT, on_sigint)
    code = p.wait()
    if code != 0:
        cause = p.last_line or f"exited with status {code}"
        fail(f"{name} failed: {cause} (log: {out / (name + '.log')})", code if 0 < code < 128 else 1)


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
    mode, _ = read_mode(scene)
    particles = args.build / "particles" / "kiln-particles"
    out = (args.out or pathlib.Path("runs") / scene.parent.name).resolve()
    common = [str(scene), "--threads", str(args.threads)]
    if args.check:
        code = subprocess.run([str(particles)] + common + ["--check"]).returncode
        sys.exit(code)
    if mode in ("prescribed_gas", "dem"):
        started = time.monotonic()
        run_single(particles, common + ["--out", str(out)], out, "particles")
        plot(out)
        print(f"kiln: {scene.name} finished in {time.monotonic() - started:.1f} s; results in {out}", file=sys.stderr)
    elif mode == "coupled":
        fail("the coupled mode needs the coupled-runs work (issue 6), which has not landed yet", 2)
    else:
        fail(f"{scene}: [run] mode '{mode}' is not one of prescribed_gas, dem, coupled", 2)


if __name__ == "__main__":
    main()
