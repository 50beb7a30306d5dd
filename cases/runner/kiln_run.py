#!/usr/bin/python3
"""Runs a kiln scene: launches the solver processes, supervises them, keeps their logs, draws plots.

Usage (normally through ./kiln run / ./kiln check):
    kiln_run.py --build BUILD_DIR SCENE.toml [--out DIR] [--threads N] [--check] [--progress-s S] [--continue] [--no-plots]

Before anything else the scene is checked by the executables themselves (kiln-particles --check,
then kiln-fluid --check for a coupled kiln-fluid run): a scene they refuse ends with their one
file:line error line and exit status 2, and no process starts. The scene's [run] mode decides which
processes run:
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
Exit statuses: 0 done, 2 scene error, 3 a conservation book leaks, 4 the run folder cannot be used
(another run holds it, or a write failed), 130 stopped on request, the failing process's status when it
is below 128, 1 otherwise (e.g. a process killed by a signal). The runner and its processes hold the
folder's locks for the whole run (FolderLocks): a second run into it is refused at once.
"""
import argparse
import ctypes
import errno
import fcntl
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

# One script per figure family, drawn when its input exists: (script, input file, output).
PLOT_SCRIPTS = (("drying_curves.py", "summary.csv", "drying.png"), ("gas_probes.py", "probes.csv", "probes.png"),
                ("zone_curves.py", "zones.csv", "zones.png"), ("krischer_curve.py", "particles.h5", "krischer.png"))
REBUILT = ("ledger_summary.csv", "run.xmf", "run_particles.h5", "kiln-bridge.settings") + tuple(out for _, _, out in PLOT_SCRIPTS)
STALE = ("ledger.csv", "summary.csv", "balance.csv", "probes.csv", "zones.csv", continue_run.PARTICLES_RESTART,
         continue_run.FLUID_RESTART) + REBUILT
# What the processes write into a run folder (their logs and scene.toml aside): removed again when a
# run is refused before its first window ends, so that a refused run does not look like one.
OUTPUTS = STALE + ("fields.h5", "fields.xmf", "particles.h5", "particles.xmf", "dem_summary.csv", "restart.h5")
BRIDGE_STATUS = range(65, 64 + 21)  # 64 + bridge error code (bridge/PROTOCOL.md section 8)
PEER_ABORTED = 64 + 12  # the peer sent ABORT: the one that sent it is the cause
PEER_SILENT = (64 + 9, 64 + 10)  # peer_lost, stall_timeout: the peer stopped answering or delivering
OUTPUT_ERROR = 4  # the run folder cannot be used: another run holds it, or a write failed (as the solvers)


def say(message):
    print(f"kiln: {message}", file=sys.stderr, flush=True)


def fail(message, code=1):
    print(f"kiln: error: {message}", file=sys.stderr, flush=True)
    sys.exit(code)


MODES = ("prescribed_gas", "dem", "coupled")


def read_scene(scene):
    """The scene's [run] mode and its tables. The solvers have checked the scene first (solver_check),
    so this reads a valid TOML file; whatever it still finds wrong is refused in one line too."""
    try:
        with open(scene, "rb") as f:
            data = tomllib.load(f)
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        fail(f"{scene}: not a readable TOML scene: {e}", 2)
    except OSError as e:
        fail(f"{scene}: {e.strerror}", 2)
    for table in ("run", "coupling"):
        if not isinstance(data.setdefault(table, {}), dict):
            fail(f"{scene}: {table} must be a table ([{table}])", 2)
    mode = data["run"].get("mode")
    if mode not in MODES:
        fail(f"{scene}: [run] mode must be one of {', '.join(MODES)}", 2)
    if not isinstance(data["coupling"].get("fluid", "kiln-fluid"), str):
        fail(f"{scene}: [coupling] fluid must be a string (kiln-fluid or a path)", 2)
    return mode, data


def solver_check(build, scene, threads, quiet):
    """kiln-particles --check, then for a coupled run kiln-fluid --check (or that the fluid code named
    by [coupling] fluid exists): the solvers own the scene's keys and refuse a bad scene with file:line
    before the runner reads it. Quiet (before a run): their output only when they refuse. Exits with
    the status of the first that refuses; returns (mode, data)."""
    if not scene.is_file():
        fail(f"{scene}: {'not a file' if scene.exists() else 'no such file'}; expected a scene (TOML)", 2)

    def check(command):
        command = command + [str(scene), "--threads", str(threads), "--check"]
        if not quiet:
            return subprocess.run(command, stdin=subprocess.DEVNULL).returncode
        done = subprocess.run(command + ["--log-level", "error"], capture_output=True, text=True, errors="replace",
                              stdin=subprocess.DEVNULL)
        if done.returncode:
            sys.stderr.write(done.stdout + done.stderr)
        return done.returncode

    code = check([str(build / "particles" / "kiln-particles")])
    if code:
        sys.exit(code)
    mode, data = read_scene(scene)
    if mode == "coupled":
        fluid = fluid_command(build, scene, data)  # refuses a fluid code that is not there
        if fluid == [str(build / "fluid" / "kiln-fluid")] and (code := check(fluid)):
            sys.exit(code)
    return mode, data


class FolderLocks:
    """The run folder's locks of both roles (common/include/kiln/io/run_folder.hpp): DIR/.kiln-particles.lock
    and DIR/.kiln-fluid.lock, flock'ed with this runner's pid, taken before the runner deletes or writes
    anything in DIR. The solvers it starts inherit the open descriptors (pass_fds, listed in
    KILN_RUN_LOCK_FDS) and share the locks; any other run into DIR, by the runner or a solver started by
    hand, is refused at once with the holder's pid. Released when the runner exits."""

    ROLES = ("particles", "fluid")

    def __init__(self, out):
        self.fds = []
        for role in self.ROLES:
            path = out / f".kiln-{role}.lock"
            try:
                fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            except OSError as e:
                fail(write_failure(path, e), OUTPUT_ERROR)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                fail(f"{out} is in use by another run: {self.holder(path)} holds {path.name}; wait for it to end "
                     f"or choose another --out (nothing in the folder was touched)", OUTPUT_ERROR)
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()} kiln_run.py\n".encode(), 0)
            self.fds.append(fd)

    @staticmethod
    def holder(path):
        """'kiln-fluid (pid 4242)' from a lock file (its holder writes it right after locking)."""
        for _ in range(20):
            try:
                pid, program = path.read_text().split()[:2]
                return f"{program} (pid {int(pid)})"
            except (OSError, ValueError):
                time.sleep(0.01)
        return "a process that did not say its pid"

    def environment(self):
        return dict(os.environ, KILN_RUN_LOCK_FDS=",".join(str(fd) for fd in self.fds))


def write_failure(path, error):
    """'disk full at PATH' for ENOSPC, else 'cannot write PATH: <reason>' (as the solvers say it)."""
    if error.errno == errno.ENOSPC:
        return f"disk full at {path}"
    if error.errno == errno.EDQUOT:
        return f"disk quota exceeded at {path}"
    return f"cannot write {path}: {error.strerror or error}"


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
    terminal; records when it ended and the last error line it printed. The copying never stops
    while the process runs: a log that cannot be written (a full disk) is given up with one line and
    the output goes on to the terminal, so that the process never blocks on a full pipe."""

    def __init__(self, name, command, args, log_path, append=False, locks=None):
        self.name = name
        self.label = pathlib.Path(command[-1]).name  # kiln-fluid, plug_flow.py, ...
        self.log_path = log_path
        try:
            self.log = open(log_path, "a" if append else "w", encoding="utf-8")  # a continued run keeps the first's log
        except OSError as e:
            fail(write_failure(log_path, e), OUTPUT_ERROR)
        if append:
            self.write_log(f"---- kiln: continued with {' '.join(args)}\n")
        # Own session: a Ctrl-C in the terminal reaches the runner only, which passes it to the
        # controller (see supervise). The parent-death signal stops a process at its next window
        # if the runner itself is killed.
        self.proc = subprocess.Popen(command + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     bufsize=1, start_new_session=True, preexec_fn=_stop_when_parent_dies,
                                     pass_fds=locks.fds if locks else (), env=locks.environment() if locks else None)
        self.last_error = ""
        self.signalled = False  # the runner sent it a signal (stop after another's failure, Ctrl-C)
        self.state_at_failure = None  # its /proc state when another process failed while it still ran
        self.seen_stopped = False
        self.ended_at = None
        self.code = None
        self.pump = threading.Thread(target=self._pump, daemon=True)
        self.pump.start()
        self.waiter = threading.Thread(target=self._wait, daemon=True)
        self.waiter.start()

    def write_log(self, line):
        if self.log is None:
            return
        try:
            self.log.write(line)
            self.log.flush()
        except OSError as e:
            say(f"{write_failure(self.log_path, e)}: {self.label}'s output goes on to the terminal only")
            try:
                self.log.close()
            except OSError:
                pass  # the unwritten rest is lost with the log; the terminal has it
            self.log = None

    def _pump(self):
        for line in self.proc.stdout:
            self.write_log(line)
            if not is_progress_line(line):
                try:
                    sys.stderr.write(line)
                except OSError:
                    pass  # no terminal any more: keep draining the pipe all the same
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
        if self.log is not None:
            try:
                self.log.close()
            except OSError as e:
                say(write_failure(self.log_path, e))
        return self.code

    def signal(self, sig):
        if self.running():
            self.signalled = True
            try:
                self.proc.send_signal(sig)
            except ProcessLookupError:
                pass

    def state(self):
        """The kernel's one-letter state (/proc/PID/stat): R, S, D, T (stopped), t (traced), Z; '' when gone."""
        try:
            stat = pathlib.Path(f"/proc/{self.proc.pid}/stat").read_text()
        except OSError:
            return ""
        return stat[stat.rfind(")") + 2:][:1]  # after "pid (comm) ": the comm may hold spaces and ')'

    def note_if_stopped(self):
        """Says once that the process is stopped (SIGSTOP, Ctrl-Z on it, a debugger): the run waits for it."""
        if self.running() and not self.seen_stopped and self.state() in ("T", "t"):
            self.seen_stopped = True
            say(f"{self.label} (pid {self.proc.pid}) is stopped (SIGSTOP or Ctrl-Z); the run waits for it "
                f"(kill -CONT {self.proc.pid} lets it go on)")

    def cause(self):
        """One line: why this process ended."""
        if self.state_at_failure in ("T", "t"):
            return (f"it was stopped (SIGSTOP or Ctrl-Z: state {self.state_at_failure} in /proc/{self.proc.pid}/stat) "
                    f"and answered its peer no more; the runner then ended it")
        if self.state_at_failure:
            return "its peer heard nothing from it, or got nothing it waited for, while it still ran; the runner then ended it"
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
                if any(p.code in PEER_SILENT for p in failed):
                    for p in processes:  # whoever still runs is the peer that went silent: how it stands
                        if p.running():
                            p.state_at_failure = p.state() or None
                stop([p for p in processes if p.running()], grace_s)
                break
            if monitor:
                monitor.tick()
            for p in processes:
                p.note_if_stopped()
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
    # was stopped by the runner comes after one that failed on its own, and one that received the
    # peer's ABORT after the one that sent it (which may exit a moment later, writing its outputs). But when a process lost its
    # peer or waited in vain for it while that peer still ran (stopped by SIGSTOP, stuck, busy), the
    # peer is the cause, stopped ones first.
    silent = sorted((p for p in processes if p.state_at_failure), key=lambda p: p.state_at_failure not in ("T", "t"))
    if silent:
        root = silent[0]
    else:
        root = min(failed, key=lambda p: (p.signalled, p.code in BRIDGE_STATUS, p.code == PEER_ABORTED, p.ended_at)) \
            if failed else None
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


def plot(out, scene):
    """Every figure family whose input exists, drawn side by side (matplotlib's start-up dominates),
    titled by the scene. A figure that cannot be drawn or written (a full disk) is one line, not the
    script's traceback."""
    jobs = [(output, subprocess.Popen(["/usr/bin/python3", str(PLOTS / script), str(out), "--scene", str(scene)],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True))
            for script, needs, output in PLOT_SCRIPTS if (out / needs).exists()]
    for output, job in jobs:
        _, err = job.communicate()
        if job.returncode != 0:
            lines = [line for line in err.strip().splitlines() if line.strip()]
            say(f"{output} not drawn: {lines[-1] if lines else f'status {job.returncode}'}")


def after_coupled(out, outcome):
    """run.xmf and the cross-process ledger; returns the ledger's exit status (0 when it closes or a
    failed run was not checked)."""
    import run_xdmf  # h5py and numpy: imported by the runs that need them, not by every ./kiln check
    try:
        path, frames, notes = run_xdmf.write(out)
        say(f"{path.name}: {frames} output times" + (f" ({'; '.join(notes)})" if notes else ""))
    except (OSError, KeyError, RuntimeError) as e:  # h5py reports a failed flush as RuntimeError
        say(f"no run.xmf: {e}")
    try:
        code, message = coupled_ledger.run(out)
    except OSError as e:
        if not outcome.ok:
            say(f"no ledger_summary.csv: {write_failure(out / 'ledger_summary.csv', e)}")
            return 0
        print(f"kiln: error: {write_failure(out / 'ledger_summary.csv', e)}", file=sys.stderr, flush=True)
        return OUTPUT_ERROR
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


def simulated_until(out):
    """How far the run got as a whole: the simulated time of the last row of the particle side's books
    and, when there is one, the fluid's balance.csv, whichever is earlier (a window has ended when both
    sides have it); 0 or None when not one window ended."""
    particle = [ProgressMonitor.last_time(out / n) for n in ("ledger.csv", "summary.csv", "dem_summary.csv")]
    particle = [t for t in particle if t is not None]
    sides = [max(particle) if particle else None]
    if (out / "balance.csv").exists():
        sides.append(ProgressMonitor.last_time(out / "balance.csv"))
    return None if None in sides else min(sides)


def remove_refused(out, before):
    """A fresh run that failed before its first window ended leaves only its logs: the output files it
    had begun (the t = 0 rows and snapshots, a fluid's empty fields.h5) go, so that the folder does not
    look like a run. Files that were there before the run are kept."""
    until = simulated_until(out)
    if until is not None and until > 0:
        return
    removed = []
    for name in OUTPUTS:
        path = out / name
        if name not in before and path.exists():
            try:
                path.unlink()
                removed.append(name)
            except OSError as e:
                say(f"could not remove {path}: {e.strerror}")
    if removed:
        say(f"the run was refused before its first window ended: removed what it had begun ({', '.join(removed)}); "
            f"the logs are kept")


def continue_point(out, scene, data):
    """Where both processes continue (refusing with one line when they cannot); trims the outputs."""
    if data.get("run", {}).get("mode") != "coupled" or data.get("coupling", {}).get("fluid", "kiln-fluid") != "kiln-fluid":
        fail(f"{scene}: --continue continues coupled runs of kiln-particles and kiln-fluid only", 2)
    end = data.get("run", {}).get("end_time_s")
    finished = ProgressMonitor.last_time(out / "ledger.csv")
    if isinstance(end, (int, float)) and finished is not None and finished >= end * (1.0 - 1e-12):
        fail(f"the run in {out} finished at t = {finished:.6g} s ([run] end_time_s = {end:.6g} s); nothing to "
             f"continue (raise end_time_s in the scene to run it further)", 2)
    try:
        point = continue_run.continue_point(out)
    except continue_run.CannotContinue as e:
        fail(f"cannot continue: {e}", 2)
    continue_run.trim_outputs(out, point)
    say(f"continuing {out} from window {point['particles'][0]} at t = {point['particles'][1]:.6g} s")
    return point


SOLVER_OWNED = ("--out", "-o", "--continue-from", "--check")  # the runner sets these for both processes


def split_solver_args(argv):
    """(runner's arguments, solver arguments): what follows '--' goes to both processes, for example
    `-- --log-level debug`; `--threads N` there is the runner's --threads."""
    if "--" not in argv:
        return argv, []
    k = argv.index("--")
    runner, solver = argv[:k], argv[k + 1:]
    for owned in SOLVER_OWNED:
        if any(a == owned or a.startswith(owned + "=") for a in solver):
            fail(f"{owned} after '--': the runner sets it for both processes (give --out DIR before '--')", 2)
    for k, a in enumerate(solver):
        if a in ("--threads", "-t") and k + 1 < len(solver):
            return runner + ["--threads", solver[k + 1]], solver[:k] + solver[k + 2:]
        if a.startswith("--threads="):
            return runner + [a], solver[:k] + solver[k + 1:]
    return runner, solver


def main():
    parser = argparse.ArgumentParser(
        prog=os.environ.get("KILN_PROG", "kiln_run.py"), description=__doc__.splitlines()[0],
        usage="%(prog)s SCENE.toml [--out DIR] [--threads N] [--progress-s S] [--continue] [-- SOLVER ARGS]",
        epilog="SOLVER ARGS (after --) go to both processes, e.g. -- --log-level debug (--threads N there is the "
               "runner's --threads). Exit statuses: 0 done, 1 failed, 2 scene or command-line error, 3 a book leaks, "
               "4 the run folder cannot be used, 64+code a bridge error, 130 stopped on request: the table is in "
               "README.md, 'Exit statuses'.")
    parser.add_argument("--build", type=pathlib.Path, default=HERE.parents[1] / "build", metavar="DIR",
                        help="folder with the built executables (default: build/ of this checkout; ./kiln passes it)")
    parser.add_argument("scene", type=pathlib.Path, help="the scene file (docs/scenes.md)")
    parser.add_argument("--out", type=pathlib.Path, metavar="DIR", help="run folder (default: runs/<the scene's folder name>)")
    parser.add_argument("--threads", type=int, default=0, metavar="N", help="OpenMP threads of each process (0: all cores)")
    parser.add_argument("--check", action="store_true", help="validate the scene, run nothing")
    parser.add_argument("--progress-s", type=float, default=5.0, metavar="S", help="wall seconds between progress lines")
    parser.add_argument("--no-plots", action="store_true", help="draw no figures (kiln study's runs)")
    parser.add_argument("--continue", dest="resume", action="store_true",
                        help="continue the stopped coupled run in --out from its restart files")
    runner_args, solver_args = split_solver_args(sys.argv[1:])
    args = parser.parse_args(runner_args)

    scene = args.scene.resolve()
    build = args.build.resolve()
    mode, data = solver_check(build, scene, args.threads, quiet=not args.check)
    if args.check:
        sys.exit(0)
    set_openmp_spins(mode, data)
    particles = build / "particles" / "kiln-particles"
    out = (args.out or pathlib.Path("runs") / scene.parent.name).resolve()
    common = [str(scene), "--threads", str(args.threads)] + solver_args
    run = data["run"]
    started = time.monotonic()
    if args.resume and not out.is_dir():  # nothing to continue: create nothing
        fail(f"--continue: there is no run in {out} to continue" + ("" if args.out else " (give its folder with --out DIR)"),
             2)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        fail(write_failure(out, e), OUTPUT_ERROR)
    locks = FolderLocks(out)  # before anything in the folder is deleted or written
    coupled = mode == "coupled"
    try:
        point = continue_point(out, scene, data) if args.resume else None
        # A previous run's files in the folder must not feed this run's progress, books, index or plots
        # (a continued run keeps those it appends to, from which the rows it writes again were dropped).
        for stale in REBUILT if point else STALE:
            (out / stale).unlink(missing_ok=True)
    except OSError as e:
        fail(write_failure(pathlib.Path(e.filename or out), e), OUTPUT_ERROR)
    before = set(os.listdir(out))
    argv = common + ["--out", str(out)]
    extra = {side: continue_run.restart_args(out, side) if point else [] for side in ("particles", "fluid")}
    # The particle side binds the bridge endpoint; the fluid connects (and retries until it is there).
    processes = [Process("particles", [str(particles)], argv + extra["particles"], out / "particles.log", bool(point),
                         locks)]
    if coupled:
        processes.append(Process("fluid", fluid_command(build, scene, data), argv + extra["fluid"], out / "fluid.log",
                                 bool(point), locks))
    monitor = ProgressMonitor(out, float(run.get("end_time_s", 0.0)) or 1.0, float(run.get("window_s", 0.0)),
                              args.progress_s, coupled, point["particles"][1] if point else 0.0)
    outcome = supervise(processes, monitor)
    refused = not outcome.ok and not outcome.interrupted and not point and not simulated_until(out)
    if refused:
        remove_refused(out, before)
        report_failure(outcome, scene, out, args.threads)
    ledger_code = after_coupled(out, outcome) if coupled else 0
    if not args.no_plots:
        plot(out, scene)
    if not outcome.ok:
        report_failure(outcome, scene, out, args.threads)
    if ledger_code:
        sys.exit(ledger_code)
    say(f"{scene.name} finished in {time.monotonic() - started:.1f} s; results in {out}")


if __name__ == "__main__":
    main()
