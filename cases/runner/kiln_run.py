#!/usr/bin/python3
"""Runs a kiln scene: launches the solver processes, supervises them, keeps their logs, draws plots.

Usage (normally through ./kiln run / ./kiln check):
    kiln_run.py --build BUILD_DIR SCENE.toml [--out DIR] [--threads N] [--check] [--progress-s S] [--continue]

The scene's [run] mode decides which processes run:
    prescribed_gas, dem   kiln-particles alone
    coupled               kiln-particles and kiln-fluid joined by the bridge
Logs of each process go to the terminal and to DIR/<process>.log. Every few seconds the runner
prints the simulated time, windows per second and the time left (read from the books the
processes flush each window, so it works at any --log-level). When a process fails the others are
stopped and the runner exits non-zero with one line naming the process that failed first and why.
Ctrl-C stops every process at its next window with complete output files (exit status 130); a
coupled run then leaves restart files in DIR, and --continue carries it on from there in the same
folder, appending to its outputs (continue_run.py).

After a coupled run the runner also writes DIR/run.xmf (gas and particles together for ParaView,
run_xdmf.py), checks the conservation ledger across both processes (DIR/ledger_summary.csv,
coupled_ledger.py; a leak is an error: exit status 3) and draws the plots (cases/plots/).
Exit statuses: 0 done, 2 scene error, 3 a conservation book leaks, 130 stopped on request, the
failing process's status when it is below 128, 1 otherwise (e.g. a process killed by a signal).
"""
import argparse
import ctypes
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time
import tomllib

# OpenMP threads that spin while waiting make a run several times slower when the cores are shared
# (bench/dem/RESULTS.md: 3x at 2 threads); libgomp reads this when the solvers start, so it must be
# in their environment. ./kiln sets it too; this covers the runner started on its own.
if not os.environ.get("OMP_WAIT_POLICY"):
    os.environ["OMP_WAIT_POLICY"] = "passive"

# Spins before a waiting OpenMP thread sleeps (libgomp: about 10 ns each) in a serial-scheme coupled
# run, where the two processes take turns and each may use every core. Threads that sleep at once
# pay a futex wake-up at every parallel loop, and a DEM-coupled sub-step has about ten short ones:
# the full pneumatic line ran 20 windows in 12.2-15.0 s passive and 7.9-8.6 s with 10,000 spins
# (bench/coupled/README.md, "OpenMP waiting"). In the parallel scheme the processes run at the same
# time on shared cores and spinning only takes the fluid's core: none there.
SERIAL_SCHEME_SPINS = "10000"


def set_openmp_spins(mode, data):
    """GOMP_SPINCOUNT for the solvers of this run, unless the user has set it or chose another
    OMP_WAIT_POLICY (an explicit spin count would override what `active` asks for)."""
    coupling = data.get("coupling")
    scheme = coupling.get("scheme", "serial") if isinstance(coupling, dict) else "serial"
    passive = os.environ.get("OMP_WAIT_POLICY", "").lower() == "passive"
    if mode == "coupled" and scheme == "serial" and passive and not os.environ.get("GOMP_SPINCOUNT"):
        os.environ["GOMP_SPINCOUNT"] = SERIAL_SCHEME_SPINS

HERE = pathlib.Path(__file__).resolve().parent
PLOTS = HERE.parent / "plots"
sys.path.insert(0, str(HERE))
import continue_run  # noqa: E402
import coupled_ledger  # noqa: E402
import run_xdmf  # noqa: E402

# One script per figure family, drawn when its input exists: (script, input file, output).
PLOT_SCRIPTS = (("drying_curves.py", "summary.csv", "drying.png"), ("gas_probes.py", "probes.csv", "probes.png"),
                ("zone_curves.py", "zones.csv", "zones.png"))
REBUILT = ("ledger_summary.csv", "run.xmf", "run_particles.h5") + tuple(out for _, _, out in PLOT_SCRIPTS)
STALE = ("ledger.csv", "summary.csv", "balance.csv", "probes.csv", "zones.csv", continue_run.PARTICLES_RESTART,
         continue_run.FLUID_RESTART) + REBUILT
BRIDGE_STATUS = range(65, 64 + 21)  # 64 + bridge error code (bridge/PROTOCOL.md section 8)


def say(message):
    print(f"kiln: {message}", file=sys.stderr, flush=True)


def fail(message, code=1):
    print(f"kiln: error: {message}", file=sys.stderr, flush=True)
    sys.exit(code)


def read_scene(scene):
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


try:
    _PRCTL = ctypes.CDLL(None).prctl  # loaded here: the forked child must not dlopen (other threads run)
except (OSError, AttributeError):
    _PRCTL = None


def _stop_when_parent_dies():
    if _PRCTL is not None:
        _PRCTL(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG


def is_progress_line(line):
    """The processes' own progress lines (kiln/log/progress.hpp); the runner shows its own instead."""
    return " s left" in line and "windows/s" in line


class Process:
    """A solver process whose output is copied to its log file and (less its progress lines) to the
    terminal; records when it ended and the last error line it printed."""

    def __init__(self, name, command, args, log_path, append=False):
        self.name = name
        self.label = pathlib.Path(command[-1]).name  # kiln-fluid, plug_flow.py, ...
        self.log = open(log_path, "a" if append else "w", encoding="utf-8")  # a continued run keeps the first's log
        if append:
            self.log.write(f"---- kiln: continued with {' '.join(args)}\n")
        # Own session: a Ctrl-C in the terminal reaches the runner only, which passes it to the
        # controller (see supervise). The parent-death signal stops a process at its next window
        # if the runner itself is killed.
        self.proc = subprocess.Popen(command + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     bufsize=1, start_new_session=True, preexec_fn=_stop_when_parent_dies)
        self.last_error = ""
        self.signalled = False  # the runner sent it a signal (stop after another's failure, Ctrl-C)
        self.ended_at = None
        self.code = None
        self.pump = threading.Thread(target=self._pump, daemon=True)
        self.pump.start()
        self.waiter = threading.Thread(target=self._wait, daemon=True)
        self.waiter.start()

    def _pump(self):
        for line in self.proc.stdout:
            self.log.write(line)
            self.log.flush()
            if not is_progress_line(line):
                sys.stderr.write(line)
            if "[error]" in line or "error:" in line:
                self.last_error = line.strip()

    def _wait(self):
        self.code = self.proc.wait()
        self.ended_at = time.monotonic()

    def running(self):
        return self.ended_at is None

    def finish(self):
        self.waiter.join()
        self.pump.join(timeout=5)
        self.log.close()
        return self.code

    def signal(self, sig):
        if self.running():
            self.signalled = True
            try:
                self.proc.send_signal(sig)
            except ProcessLookupError:
                pass

    def cause(self):
        """One line: why this process ended."""
        if self.code is not None and self.code < 0:
            try:
                name = signal.Signals(-self.code).name
            except ValueError:
                name = f"signal {-self.code}"
            return f"killed by {name} (signal {-self.code})"
        if self.last_error:
            # "[12:00:00.000] [fluid] [error] message" -> "message"
            return self.last_error.split("[error]", 1)[-1].strip()
        return f"exited with status {self.code}"


class ProgressMonitor:
    """Shows progress from the books each process flushes after every window: the last row's time_s
    of the controller's ledger.csv (summary.csv for DEM runs) and of the fluid's balance.csv."""

    def __init__(self, out, end_time_s, window_s, interval_s, with_fluid, start_s=0.0):
        self.out, self.end, self.window = out, end_time_s, window_s
        self.start_s = start_s  # a continued run: its rates count from here
        self.interval = interval_s
        self.with_fluid = with_fluid
        self.started = time.monotonic()
        self.next_report = self.started + min(2.0, interval_s)
        self.history = []  # (wall, t) for the recent rate

    @staticmethod
    def last_time(path):
        """time_s of the last complete row of a CSV file (None when there is none yet)."""
        try:
            with open(path, "rb") as f:
                header = f.readline().decode().strip().split(",")
                if "time_s" not in header:
                    return None
                col = header.index("time_s")
                f.seek(0, 2)
                size = f.tell()
                f.seek(max(0, size - 8192))
                lines = f.read().decode(errors="replace").split("\n")
        except OSError:
            return None
        for line in reversed(lines[:-1] if lines and lines[-1] != "" else lines):
            fields = line.split(",")
            if len(fields) == len(header):
                try:
                    return float(fields[col])
                except ValueError:
                    return None
        return None

    def particle_time(self):
        for name in ("ledger.csv", "summary.csv"):
            t = self.last_time(self.out / name)
            if t is not None:
                return t
        return None

    def line(self, now):
        t = self.particle_time()
        if t is None:
            return None
        elapsed = now - self.started
        self.history = [(w, s) for (w, s) in self.history if now - w < 30.0] + [(now, t)]
        w0, t0 = self.history[0]
        done = t - self.start_s
        rate = (t - t0) / (now - w0) if now - w0 > 0.5 and t > t0 else (done / elapsed if elapsed > 0 else 0.0)
        windows = done / self.window if self.window else 0.0
        left = f"about {(self.end - t) / rate:.0f} s left" if rate > 0 else "time left unknown"
        text = (f"t = {t:.6g} s of {self.end:.6g} s ({100.0 * t / self.end:.1f} %), "
                f"{windows / elapsed if elapsed > 0 else 0.0:.3g} windows/s, {elapsed:.0f} s elapsed, {left}")
        if self.with_fluid:
            tf = self.last_time(self.out / "balance.csv")
            text += f"; fluid at t = {tf:.6g} s" if tf is not None else "; fluid not started yet"
        return text

    def tick(self):
        now = time.monotonic()
        if now >= self.next_report:
            self.next_report = now + self.interval
            text = self.line(now)
            if text:
                say(text)


def stop(processes, grace_s, sig=signal.SIGTERM):
    """Gives every process grace_s to end on its own, then sends `sig` (a graceful stop at the next
    window), then after 5 s SIGKILL."""
    deadline = time.monotonic() + grace_s
    while any(p.running() for p in processes) and time.monotonic() < deadline:
        time.sleep(0.05)
    for p in processes:
        p.signal(sig)
    deadline = time.monotonic() + 5
    while any(p.running() for p in processes) and time.monotonic() < deadline:
        time.sleep(0.05)
    for p in processes:
        p.signal(signal.SIGKILL)


class Outcome:
    def __init__(self, interrupted, codes, root, processes):
        self.interrupted, self.codes, self.root, self.processes = interrupted, codes, root, processes

    @property
    def ok(self):
        return not self.interrupted and self.root is None


def supervise(processes, monitor=None, grace_s=3.0):
    """Runs until every process has ended. When one fails, the others get grace_s to notice through
    the bridge (they exit on their own naming the peer), then they are stopped. Ctrl-C goes to the
    controller (the first process): it ends its window, writes its outputs and says GOODBYE, which
    ends the fluid cleanly. (A fluid that got SIGINT too would abort at the WINDOW the controller is
    waiting on.) Whatever still runs 10 s later gets SIGINT, then SIGKILL."""
    interrupted = []

    def on_sigint(signum, frame):
        if not interrupted:
            say("interrupted, stopping " + " and ".join(p.label for p in processes))
            processes[0].signal(signal.SIGINT)
        interrupted.append(True)

    previous = {s: signal.signal(s, on_sigint) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        while any(p.running() for p in processes):
            # (a controller that stopped on request, status 130, ends the fluid with GOODBYE: not a failure)
            failed = [p for p in processes if not p.running() and p.code != 0 and (p is not processes[0] or p.code != 130)]
            if failed and not interrupted:
                stop([p for p in processes if p.running()], grace_s)
                break
            if monitor:
                monitor.tick()
            time.sleep(0.1)
        if interrupted:
            stop([p for p in processes if p.running()], 10.0, signal.SIGINT)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
    codes = {p.name: p.finish() for p in processes}
    # The controller stopped on request of its own ([run] stop_after_windows): as Ctrl-C would.
    if codes[processes[0].name] == 130 and all(c in (0, 130) for c in codes.values()):
        interrupted.append(True)
    failed = [p for p in processes if codes[p.name] != 0]
    # The root cause ended first; a process that only reports its peer's failure (bridge status) or
    # was stopped by the runner comes after one that failed on its own.
    root = min(failed, key=lambda p: (p.signalled, p.code in BRIDGE_STATUS, p.ended_at)) if failed else None
    return Outcome(bool(interrupted), codes, root, processes)


def carry_on_hint(scene, out, threads):
    """'; carry it on with: ...' when both restart files are there and of the same window, else ''."""
    try:
        continue_run.continue_point(out)
    except continue_run.CannotContinue:
        return ""
    return f"; carry it on with: ./kiln run {scene} --out {out} --continue" + (f" --threads {threads}" if threads else "")


def report_failure(outcome, scene, out, threads):
    """Exits with the one-line cause: which process failed first and why (plus what the others said).
    A stop on request is not a failure: status 130 and how to carry the run on."""
    logs = ", ".join(str(out / f"{p.name}.log") for p in outcome.processes)
    if outcome.interrupted:
        say(f"stopped on request; outputs up to the last window are in {out} (logs: {logs})"
            + carry_on_hint(scene, out, threads))
        sys.exit(130)
    root = outcome.root
    others = [p for p in outcome.processes if p is not root]
    then = "".join(f"; {p.label} " + ("was then stopped by the runner" if p.signalled and p.code < 0 else
                                      f"then exited ({p.cause()})") for p in others if p.code != 0)
    code = root.code if 0 < root.code < 128 else 1
    fail(f"{root.label} failed: {root.cause()}{then} (logs: {logs})", code)


def fluid_command(build, scene, data):
    """kiln-fluid by default; [coupling] fluid = "path/to/code" starts another fluid code (a .py file
    runs with Debian's python3) with the same arguments: SCENE --out DIR --threads N."""
    fluid = data.get("coupling", {}).get("fluid", "kiln-fluid")
    if fluid == "kiln-fluid":
        return [str(build / "fluid" / "kiln-fluid")]
    path = (scene.parent / fluid).resolve()
    if not path.exists():
        fail(f"{scene}: [coupling] fluid = '{fluid}' not found (looked for {path})", 2)
    return ["/usr/bin/python3", str(path)] if path.suffix == ".py" else [str(path)]


def plot(out):
    """Every figure family whose input exists, drawn side by side (matplotlib's start-up dominates)."""
    jobs = [subprocess.Popen(["/usr/bin/python3", str(PLOTS / script), str(out)], stdout=subprocess.DEVNULL)
            for script, needs, _ in PLOT_SCRIPTS if (out / needs).exists()]
    for job in jobs:
        job.wait()


def after_coupled(out, outcome):
    """run.xmf and the cross-process ledger; returns the ledger's exit status (0 when it closes or a
    failed run was not checked)."""
    try:
        path, frames, notes = run_xdmf.write(out)
        say(f"{path.name}: {frames} output times" + (f" ({'; '.join(notes)})" if notes else ""))
    except (FileNotFoundError, OSError, KeyError) as e:
        say(f"no run.xmf: {e}")
    code, message = coupled_ledger.run(out)
    if code == coupled_ledger.EXIT_MISSING:
        if outcome.ok:
            say(message)  # e.g. a foreign fluid code that writes no balance.csv
        return 0
    if code == 0:
        say(message)
        return 0
    if not outcome.ok:
        say(f"ledger of the partial run: {message}")
        return 0
    print(f"kiln: error: {message}", file=sys.stderr, flush=True)
    return coupled_ledger.EXIT_LEAK


def continue_point(out, scene, data):
    """Where both processes continue (refusing with one line when they cannot); trims the outputs."""
    if data.get("run", {}).get("mode") != "coupled" or data.get("coupling", {}).get("fluid", "kiln-fluid") != "kiln-fluid":
        fail(f"{scene}: --continue continues coupled runs of kiln-particles and kiln-fluid only", 2)
    try:
        point = continue_run.continue_point(out)
    except continue_run.CannotContinue as e:
        fail(f"cannot continue: {e}", 2)
    continue_run.trim_outputs(out, point)
    say(f"continuing {out} from window {point['particles'][0]} at t = {point['particles'][1]:.6g} s")
    return point


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("scene", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--check", action="store_true", help="validate the scene, run nothing")
    parser.add_argument("--progress-s", type=float, default=5.0, help="wall seconds between progress lines")
    parser.add_argument("--continue", dest="resume", action="store_true",
                        help="continue the stopped coupled run in --out from its restart files")
    args = parser.parse_args()

    scene = args.scene.resolve()
    build = args.build.resolve()
    mode, data = read_scene(scene)
    set_openmp_spins(mode, data)
    particles = build / "particles" / "kiln-particles"
    out = (args.out or pathlib.Path("runs") / scene.parent.name).resolve()
    common = [str(scene), "--threads", str(args.threads)]
    if args.check:
        code = subprocess.run([str(particles)] + common + ["--check"]).returncode
        if code == 0 and mode == "coupled" and data.get("coupling", {}).get("fluid", "kiln-fluid") == "kiln-fluid":
            code = subprocess.run([str(build / "fluid" / "kiln-fluid")] + common + ["--check"]).returncode
        sys.exit(code)
    if mode not in ("prescribed_gas", "dem", "coupled"):
        fail(f"{scene}: [run] mode '{mode}' is not one of prescribed_gas, dem, coupled", 2)
    run = data.get("run", {})
    started = time.monotonic()
    out.mkdir(parents=True, exist_ok=True)
    coupled = mode == "coupled"
    point = continue_point(out, scene, data) if args.resume else None
    # A previous run's files in the folder must not feed this run's progress, books, index or plots
    # (a continued run keeps those it appends to, from which the rows it writes again were dropped).
    for stale in REBUILT if point else STALE:
        (out / stale).unlink(missing_ok=True)
    argv = common + ["--out", str(out)]
    extra = {side: continue_run.restart_args(out, side) if point else [] for side in ("particles", "fluid")}
    # The particle side binds the bridge endpoint; the fluid connects (and retries until it is there).
    processes = [Process("particles", [str(particles)], argv + extra["particles"], out / "particles.log", bool(point))]
    if coupled:
        processes.append(Process("fluid", fluid_command(build, scene, data), argv + extra["fluid"], out / "fluid.log",
                                 bool(point)))
    monitor = ProgressMonitor(out, float(run.get("end_time_s", 0.0)) or 1.0, float(run.get("window_s", 0.0)),
                              args.progress_s, coupled, point["particles"][1] if point else 0.0)
    outcome = supervise(processes, monitor)
    ledger_code = after_coupled(out, outcome) if coupled else 0
    plot(out)
    if not outcome.ok:
        report_failure(outcome, scene, out, args.threads)
    if ledger_code:
        sys.exit(ledger_code)
    say(f"{scene.name} finished in {time.monotonic() - started:.1f} s; results in {out}")


if __name__ == "__main__":
    main()
