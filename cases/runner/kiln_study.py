#!/usr/bin/python3
"""kiln study: runs a scene over a matrix of settings and measures what each costs and how far it is
from a reference run (docs/study.md).

Usage (normally through ./kiln study):
    kiln_study.py --build BUILD SCENE.toml --vary KEY=V1,V2,... [--vary ...] [--reference KEY=V ...]
                  [--metric NAME ...] [--tolerance X | NAME=X ...] [--moisture X] [--out DIR] [--jobs N]

Each KEY is a dotted path into the scene's TOML (`run.window_s`, `integrator.rtol`,
`fluid.grid.cells`, `prescribed_gas.schedule.1.temperature_K`); a value is a TOML value (`1e-6`,
`[8, 20, 1]`, `{model = "implicit_euler", step_s = 0.5}`, which replaces the whole table) or a bare
word taken as a string (`implicit_euler`). The settings are the Cartesian product of the --vary
lists. A `[study]` table in the scene gives the same options (docs/study.md); the command line
overrides it. Each run's scene, with its overrides, is written to DIR/scenes/ and runs through the
runner (cases/runner/kiln_run.py) into DIR/runs/; the study writes DIR/study.csv, DIR/pareto.png and
DIR/study.md (the table and the recommendation: the cheapest setting within the tolerance).

Exit statuses: 0 the study ran (also when some settings failed: their rows say why), 1 the
reference run failed, 2 a command-line or scene error (one line).
"""
import argparse
import concurrent.futures
import copy
import csv
import json
import math
import os
import pathlib
import re
import statistics
import subprocess
import sys
import threading
import time
import tomllib

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import study_metrics  # noqa: E402

RUNNER = HERE / "kiln_run.py"
PY = "/usr/bin/python3"


class StudyError(Exception):
    """A command-line or scene error: one line, exit status 2."""


def fail(message, code=2):
    print(f"kiln: error: {message}", file=sys.stderr, flush=True)
    sys.exit(code)


def say(message):
    print(f"kiln study: {message}", file=sys.stderr, flush=True)


# ---- values and keys -------------------------------------------------------------------------

def split_top_level(text, sep=","):
    """Splits at `sep` outside brackets, braces and quotes: '[1,2],[3,4]' -> ['[1,2]', '[3,4]']."""
    parts, depth, quote, start = [], 0, None, 0
    for i, c in enumerate(text):
        if quote:
            if c == quote and text[i - 1] != "\\":
                quote = None
        elif c in "\"'":
            quote = c
        elif c in "[{":
            depth += 1
        elif c in "]}":
            depth -= 1
        elif c == sep and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts]


def parse_value(text):
    """A TOML value ('1e-6', '[8, 20, 1]', '{model = "cvode"}', '"x"') or else a bare word as a string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.\-/]*", text):
            return text
        raise StudyError(f"'{text}' is neither a TOML value nor a bare word")


KEY_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.([A-Za-z_][A-Za-z0-9_]*|[0-9]+))*")


def check_key(key, option):
    if not KEY_PATTERN.fullmatch(key):
        raise StudyError(f"{option} {key}: a key is a dotted path into the scene, e.g. run.window_s or integrator.rtol")
    return key


def parse_vary(spec, option="--vary"):
    """'KEY=V1,V2' -> (KEY, [(text, value), ...])."""
    if "=" not in spec:
        raise StudyError(f"{option} {spec}: expected KEY=V1,V2,... (e.g. --vary run.window_s=0.5,1,2)")
    key, values = spec.split("=", 1)
    key = check_key(key.strip(), option)
    texts = split_top_level(values)
    if any(t == "" for t in texts):
        raise StudyError(f"{option} {spec}: an empty value in the list (values are separated by single commas)")
    try:
        parsed = [(t, parse_value(t)) for t in texts]
    except StudyError as e:
        raise StudyError(f"{option} {key}: {e}")
    seen = []
    for t, v in parsed:
        if v in seen:
            raise StudyError(f"{option} {key}: the value {t} is listed twice")
        seen.append(v)
    return key, parsed


def value_text(value):
    """A TOML rendering of a value for labels and for the scene files."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise StudyError(f"{value} is not a finite number (scenes hold finite numbers only)")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(value_text(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{toml_key(k)} = {value_text(v)}" for k, v in value.items()) + "}"
    raise StudyError(f"cannot write {value!r} into a scene")


def toml_key(key):
    return key if re.fullmatch(r"[A-Za-z0-9_-]+", key) else json.dumps(key)


# ---- scenes ---------------------------------------------------------------------------------

def is_table_array(value):
    return isinstance(value, list) and value and all(isinstance(v, dict) for v in value)


def dump_toml(data):
    """The scene as TOML text: plain keys first, then sub-tables and arrays of tables."""
    lines = []

    def table(body, path):
        for k, v in body.items():
            if not isinstance(v, dict) and not is_table_array(v):
                lines.append(f"{toml_key(k)} = {value_text(v)}")
        for k, v in body.items():
            name = f"{path}.{toml_key(k)}" if path else toml_key(k)
            if isinstance(v, dict):
                lines.append(f"\n[{name}]")
                table(v, name)
            elif is_table_array(v):
                for item in v:
                    lines.append(f"\n[[{name}]]")
                    table(item, name)

    table(data, "")
    return "\n".join(lines).lstrip("\n") + "\n"


def set_key(data, key, value):
    """Sets the dotted `key` in the scene dict (creating tables on the way); a number in the path
    indexes an array of tables (prescribed_gas.schedule.1.time_s)."""
    parts = key.split(".")
    node = data
    for i, part in enumerate(parts[:-1]):
        where = ".".join(parts[:i + 1])
        if isinstance(node, list):
            index = int(part) if part.isdigit() else None
            if index is None or index >= len(node):
                raise StudyError(f"--vary {key}: {'.'.join(parts[:i])} has {len(node)} entries; {part} is not one of them")
            node = node[index]
            continue
        if part.isdigit():
            raise StudyError(f"--vary {key}: {'.'.join(parts[:i]) or 'the scene'} is not an array of tables")
        child = node.setdefault(part, {})
        if not isinstance(child, (dict, list)):
            raise StudyError(f"--vary {key}: {where} is a value in the scene, not a table")
        node = child
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            raise StudyError(f"--vary {key}: {'.'.join(parts[:-1])} has {len(node)} entries; {last} is not one of them")
        node[int(last)] = copy.deepcopy(value)
    else:
        node[last] = copy.deepcopy(value)


def absolute_paths(data, scene_dir):
    """Relative paths in a scene are relative to its file: a string that names an existing file or
    folder next to the scene becomes absolute, so that the varied scene in the study folder runs the same."""
    def fix(v):
        if isinstance(v, dict):
            return {k: fix(x) for k, x in v.items()}
        if isinstance(v, list):
            return [fix(x) for x in v]
        if isinstance(v, str) and v and not os.path.isabs(v) and ("/" in v or "." in v):
            candidate = scene_dir / v
            if candidate.exists():
                return str(candidate.resolve())
        return v
    return fix(data)


def read_scene(path):
    if not path.is_file():
        raise StudyError(f"{path}: {'not a file' if path.exists() else 'no such file'}; expected a scene (TOML)")
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise StudyError(f"{path}: not a readable TOML scene: {e}")


# ---- the matrix -----------------------------------------------------------------------------

SMALLEST = re.compile(r"(_s|rtol|atol|tolerance|courant|cfl|residual)$")
LARGEST = re.compile(r"(cells|max_order|resolution|substeps|max_iterations)$")


def finest(key, values):
    """(index of the finest value, why): the smallest time, time step or tolerance, the most cells;
    otherwise (categorical keys, tables) the first listed."""
    name = key.split(".")[-1]

    def size(v):
        if isinstance(v, bool) or not isinstance(v, (int, float, list)):
            return None
        if isinstance(v, list):
            return math.prod(v) if v and all(isinstance(x, (int, float)) for x in v) else None
        return v

    sizes = [size(v) for _, v in values]
    if None not in sizes:
        if SMALLEST.search(name):
            return sizes.index(min(sizes)), "smallest"
        if LARGEST.search(name):
            return sizes.index(max(sizes)), "largest"
    return 0, "first listed"


class Setting:
    def __init__(self, index, overrides, reference=False):
        self.index = index
        self.overrides = overrides  # [(key, text, value)]
        self.reference = reference
        self.name = f"run_{index:03d}"
        self.label = " ".join(f"{k}={t}" for k, t, _ in overrides)
        self.result = None
        self.end_time_s = 0.0


def build_matrix(vary, reference_specs):
    """The settings (Cartesian product of the --vary lists, in the order given, the last key fastest)
    and the reference: the finest value of each varied key unless --reference names it; a --reference
    value not in the matrix (or of a key not varied) adds the reference as a run of its own."""
    combos = [[]]
    for key, values in vary:
        combos = [c + [(key, t, v)] for c in combos for t, v in values]
    settings = [Setting(i + 1, c) for i, c in enumerate(combos)]
    named = {}
    for spec in reference_specs:
        if "=" not in spec:
            raise StudyError(f"--reference {spec}: expected KEY=VALUE (e.g. --reference integrator.rtol=1e-10)")
        key, text = (s.strip() for s in spec.split("=", 1))
        check_key(key, "--reference")
        try:
            named[key] = (text, parse_value(text))
        except StudyError as e:
            raise StudyError(f"--reference {key}: {e}")
    ref, why = [], []
    for key, values in vary:
        if key in named:
            ref.append((key, *named.pop(key)))
            why.append(f"{key} named")
        else:
            k, rule = finest(key, values)
            ref.append((key, *values[k]))
            why.append(f"{key} {rule}")
    extra = [(k, t, v) for k, (t, v) in named.items()]
    match = [s for s in settings if not extra and [v for _, _, v in s.overrides] == [v for _, _, v in ref]]
    if match:
        match[0].reference = True
        reference = match[0]
    else:
        reference = Setting(len(settings) + 1, ref + extra, reference=True)
        settings.append(reference)
        why += [f"{k} named" for k, _, _ in extra]
    return settings, reference, "; ".join(why)


# ---- the [study] table --------------------------------------------------------------------

STUDY_KEYS = ("vary", "reference", "metrics", "tolerance", "moisture_target", "jobs")


def study_table_options(data, scene):
    """The [study] table as command-line style options (docs/study.md)."""
    table = data.get("study", {})
    if not isinstance(table, dict):
        raise StudyError(f"{scene}: study must be a table ([study])")
    for key in table:
        if key not in STUDY_KEYS:
            raise StudyError(f"{scene}: [study] {key}: unknown key; [study] takes {', '.join(STUDY_KEYS)}")
    opts = {}
    vary = table.get("vary", {})
    if not isinstance(vary, dict) or not all(isinstance(v, list) and v for v in vary.values()):
        raise StudyError(f'{scene}: [study] vary: expected a table of non-empty arrays, e.g. "run.window_s" = [0.5, 1.0]')
    opts["vary"] = [f"{k}=" + ",".join(value_text(x) for x in v) for k, v in vary.items()]
    reference = table.get("reference", {})
    if not isinstance(reference, dict):
        raise StudyError(f'{scene}: [study] reference: expected a table, e.g. {{"integrator.rtol" = 1e-10}}')
    opts["reference"] = [f"{k}={value_text(v)}" for k, v in reference.items()]
    metrics = table.get("metrics", [])
    if not isinstance(metrics, list) or not all(isinstance(m, str) for m in metrics):
        raise StudyError(f"{scene}: [study] metrics: expected an array of metric names")
    opts["metric"] = metrics
    tolerance = table.get("tolerance")
    if isinstance(tolerance, dict):
        opts["tolerance"] = [f"{k}={v}" for k, v in tolerance.items()]
    elif tolerance is not None:
        opts["tolerance"] = [str(tolerance)]
    for key, option in (("moisture_target", "moisture"), ("jobs", "jobs")):
        if key in table:
            opts[option] = table[key]
    return opts


# ---- running --------------------------------------------------------------------------------

class RunResult:
    def __init__(self, status, error, wall_s, cpu_s, peak_MB):
        self.status, self.error = status, error
        self.wall_s, self.cpu_s, self.peak_MB = wall_s, cpu_s, peak_MB
        self.metrics = {}

    @property
    def ok(self):
        return self.status == 0


def error_line(text):
    """The one line that says why a run failed: the runner's 'kiln: error:' line, else the last error."""
    lines = [re.sub(r"^(\[[^\]]*\] )+", "", ln.strip()) for ln in text.splitlines() if ln.strip()]
    for marker in ("kiln: error:", "error:", "[error]"):
        hits = [ln for ln in lines if marker in ln]
        if hits:
            line = hits[-1]
            return line.split("kiln: error:", 1)[-1].strip() if marker == "kiln: error:" else line
    return lines[-1] if lines else "no output"


def check_setting(build, scene_path):
    """kiln_run.py --check on one varied scene: '' or the one line of its refusal."""
    done = subprocess.run([PY, str(RUNNER), "--build", str(build), str(scene_path), "--check", "--threads", "1"],
                          capture_output=True, text=True, errors="replace", stdin=subprocess.DEVNULL)
    return "" if done.returncode == 0 else error_line(done.stdout + done.stderr)


def run_command(build, scene_path, out, threads, coupled):
    """A coupled scene runs through the runner (both processes, the ledger across them); a
    particles-only scene runs kiln-particles itself, as the runner would, without the runner's own
    start-up in its wall time (it was checked before)."""
    if coupled:
        return [PY, str(RUNNER), "--build", str(build), str(scene_path), "--out", str(out), "--threads", str(threads),
                "--progress-s", "1e9", "--no-plots"]
    return [str(build / "particles" / "kiln-particles"), str(scene_path), "--out", str(out), "--threads", str(threads),
            "--log-level", "warn"]


def run_setting(command, out):
    """Runs one setting; wall time, CPU time and the peak resident memory of the largest of its
    processes (wait4: the process and every child it waited for)."""
    out.mkdir(parents=True, exist_ok=True)
    log = out.parent / f"{out.name}.log"
    started = time.monotonic()
    with open(log, "w") as f:
        proc = subprocess.Popen(command, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                env=dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "passive")))
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)  # Popen must not wait for it again
    wall = time.monotonic() - started
    code = proc.returncode
    error = "" if code == 0 else f"status {code}: " + error_line(log.read_text(errors="replace"))
    return RunResult(code, error, wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0)


class Progress:
    """One line: runs done/total, failed, elapsed, ETA (from the runs done and how far the running
    ones are, read from their books). Rewritten in place on a terminal, else every 10 s."""

    def __init__(self, total):
        self.total = total
        self.started = time.monotonic()
        self.done = self.failed = 0
        self.running = {}
        self.tty = sys.stderr.isatty()
        self.last_print = 0.0
        self.lock = threading.Lock()

    def fraction_running(self):
        import kiln_run
        total = 0.0
        for out, end in list(self.running.values()):
            times = [kiln_run.ProgressMonitor.last_time(out / n) for n in ("ledger.csv", "summary.csv", "dem_summary.csv")]
            times = [t for t in times if t is not None]
            total += min(1.0, max(times) / end) if times and end > 0 else 0.0
        return total

    def show(self, force=False):
        now = time.monotonic()
        if not force and now - self.last_print < (1.0 if self.tty else 10.0):
            return
        self.last_print = now
        elapsed = now - self.started
        progress = self.done + self.fraction_running()
        eta = f"{elapsed * (self.total - progress) / progress:.0f} s" if progress > 0 else "?"
        line = (f"kiln study: {self.done}/{self.total} runs done" + (f" ({self.failed} failed)" if self.failed else "")
                + f", {len(self.running)} running, elapsed {elapsed:.0f} s, ETA {eta}")
        if self.tty:
            sys.stderr.write("\r" + line.ljust(100) + ("\n" if force else ""))
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


def repeated(command, run_dir, repeats):
    """Runs a setting `repeats` times (one after the other, into the same folder): the median wall and
    CPU time, the largest peak memory; the first failure ends it."""
    results = []
    for _ in range(repeats):
        results.append(run_setting(command, run_dir))
        if not results[-1].ok:
            return results[-1]
    return RunResult(0, "", statistics.median(r.wall_s for r in results), statistics.median(r.cpu_s for r in results),
                     max(r.peak_MB for r in results))


def run_all(settings, build, out, jobs, threads, coupled, repeats=1):
    progress = Progress(len(settings))

    def one(setting):
        run_dir = out / "runs" / setting.name
        with progress.lock:
            progress.running[setting.name] = (run_dir, setting.end_time_s)
        result = repeated(run_command(build, out / "scenes" / f"{setting.name}.toml", run_dir, threads, coupled),
                          run_dir, repeats)
        with progress.lock:
            del progress.running[setting.name]
            progress.done += 1
            progress.failed += not result.ok
        if not result.ok:
            if progress.tty:
                sys.stderr.write("\n")
            say(f"{setting.name} ({setting.label}) failed: {result.error}")
        return result

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(one, s): s for s in settings if s.result is None}
        pending = set(futures)
        while pending:
            finished, pending = concurrent.futures.wait(pending, timeout=0.5)
            for f in finished:
                futures[f].result = f.result()
            progress.show()
    progress.show(force=True)


# ---- the outputs ----------------------------------------------------------------------------

def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def write_csv(path, settings, keys, metric_names, values_names):
    columns = (["run", "reference", "status"] + keys + ["wall_s", "cpu_s", "peak_memory_MB"] + metric_names
               + values_names + ["error"])
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for s in settings:
            r = s.result
            by_key = {k: t for k, t, _ in s.overrides}
            status = "ok" if r.ok else ("refused" if r.status == "refused" else "failed")
            row = [s.name, "yes" if s.reference else "", status] + [by_key.get(k, "") for k in keys]
            row += [f"{r.wall_s:.3f}", f"{r.cpu_s:.3f}", f"{r.peak_MB:.1f}"] if r.wall_s is not None else ["", "", ""]
            row += [fmt(r.metrics.get(m)) for m in metric_names + values_names]
            row.append(r.error)
            w.writerow(row)


def fmt(x):
    if x is None:
        return ""
    if is_number(x):
        return "inf" if math.isinf(x) else f"{x:.6g}"
    return str(x)


def dominated(a, b):
    """b dominates a: no worse in cost and error and better in one."""
    return b[0] <= a[0] and b[1] <= a[1] and (b[0] < a[0] or b[1] < a[1])


def pareto_front(points):
    return [i for i, p in enumerate(points) if not any(dominated(p, q) for j, q in enumerate(points) if j != i)]


def recommend(settings, metric_names, tolerances, cost):
    """The cheapest successful setting whose every deciding metric is within its tolerance."""
    ok = [s for s in settings if s.result.ok and all(
        s.result.metrics.get(m) is not None and s.result.metrics[m] <= tolerances[m] for m in metric_names)]
    return min(ok, key=lambda s: getattr(s.result, cost)) if ok else None


def draw_pareto(path, settings, metric_names, cost, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(metric_names), figsize=(5.5 * len(metric_names), 4.2), squeeze=False)
    for ax, m in zip(axes[0], metric_names):
        runs = [s for s in settings if s.result.ok and s.result.metrics.get(m) is not None
                and math.isfinite(s.result.metrics[m])]
        if not runs:
            ax.set_title(f"{m}: no value")
            continue
        positive = [s.result.metrics[m] for s in runs if s.result.metrics[m] > 0]
        floor = min(positive) / 10 if positive else 1e-16
        points = [(getattr(s.result, cost), max(s.result.metrics[m], floor)) for s in runs]
        front = set(pareto_front([(getattr(s.result, cost), s.result.metrics[m]) for s in runs]))
        for i, (s, (x, y)) in enumerate(zip(runs, points)):
            on = i in front
            ax.plot(x, y, "o" if on else "x", color="C3" if on else "C0", ms=7 if on else 6,
                    mfc="none" if s.reference else None)
            ax.annotate(s.name.replace("run_", "") + (" ref" if s.reference else ""), (x, y), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        fx = sorted(points[i] for i in front)
        ax.plot([p[0] for p in fx], [p[1] for p in fx], "-", color="C3", lw=0.8, label="non-dominated")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(f"{'wall' if cost == 'wall_s' else 'CPU'} time [s]")
        zero = any(s.result.metrics[m] == 0 for s in runs)
        ax.set_ylabel(f"{m} [{study_metrics.UNITS.get(m, '')}]" + (" (0 drawn at the floor)" if zero else ""))
        ax.legend(fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markdown(settings, keys, metric_names, values_names, reference, why, choice, tolerances, cost, scene, deciding):
    head = ["run"] + keys + ["wall [s]", "CPU [s]", "peak [MB]"] + metric_names + values_names + ["status"]
    lines = [f"Study of `{scene}`; reference {reference.name} ({reference.label}; {why}).", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in settings:
        r = s.result
        by_key = {k: t for k, t, _ in s.overrides}
        row = [s.name.replace("run_", "") + (" (ref)" if s.reference else "")] + [by_key.get(k, "") for k in keys]
        row += [f"{r.wall_s:.2f}", f"{r.cpu_s:.2f}", f"{r.peak_MB:.0f}"] if r.wall_s is not None else ["", "", ""]
        row += [fmt(r.metrics.get(m)) for m in metric_names + values_names]
        row.append("ok" if r.ok else (r.error[:120]).replace("|", "/"))
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    lines.append(front_line(settings, deciding, cost))
    lines.append(recommendation_line(choice, deciding, tolerances, cost))
    return "\n".join(lines) + "\n"


def front_line(settings, deciding, cost):
    """The non-dominated settings of the first deciding metric, cheapest first."""
    if not deciding:
        return ""
    m = deciding[0]
    runs = [s for s in settings if s.result.ok and s.result.metrics.get(m) is not None]
    front = sorted((runs[i] for i in pareto_front([(getattr(s.result, cost), s.result.metrics[m]) for s in runs])),
                   key=lambda s: getattr(s.result, cost))
    return (f"Non-dominated in {'wall' if cost == 'wall_s' else 'CPU'} time and {m} (cheapest first): "
            + ", ".join(s.name.replace("run_", "") for s in front) + ".\n")


def recommendation_line(choice, metric_names, tolerances, cost):
    if not metric_names or all(math.isinf(tolerances[m]) for m in metric_names):
        return "Recommendation: give --tolerance X to have the cheapest setting within X named."
    within = " and ".join(f"{m} <= {tolerances[m]:g}" for m in metric_names)
    if choice is None:
        return f"Recommendation: no setting has {within}."
    return (f"Recommendation: {choice.name} ({choice.label}) is the cheapest setting with {within} "
            f"({getattr(choice.result, cost):.2f} s of {'wall' if cost == 'wall_s' else 'CPU'} time).")


# ---- main -----------------------------------------------------------------------------------

def parse_tolerances(specs, metric_names):
    tol = {m: math.inf for m in metric_names}
    for spec in specs or []:
        name, _, text = spec.rpartition("=")
        try:
            value = float(text)
        except ValueError:
            raise StudyError(f"--tolerance {spec}: expected a number or METRIC=NUMBER")
        if not math.isfinite(value) or value < 0:
            raise StudyError(f"--tolerance {spec}: expected a finite number >= 0")
        if name:
            if name not in metric_names:
                raise StudyError(f"--tolerance {spec}: {name} is not one of the deciding metrics ({', '.join(metric_names)})")
            tol[name] = value
        else:
            tol = {m: value for m in metric_names}
    return tol


def make_parser():
    parser = argparse.ArgumentParser(prog=os.environ.get("KILN_PROG", "kiln_study.py"),
                                     description=" ".join(__doc__.split("\n\n")[0].split()),
                                     epilog="Metrics: " + ", ".join(study_metrics.ERRORS) + " (docs/study.md).")
    parser.add_argument("--build", type=pathlib.Path, default=HERE.parents[1] / "build", metavar="DIR")
    parser.add_argument("scene", type=pathlib.Path, help="the scene file")
    parser.add_argument("--vary", action="append", metavar="KEY=V1,V2,...", help="a scene key and its values")
    parser.add_argument("--reference", action="append", metavar="KEY=V", help="the reference's value of a key")
    parser.add_argument("--metric", action="append", metavar="NAME", help="a metric that decides (Pareto plot, --tolerance)")
    parser.add_argument("--tolerance", action="append", metavar="X|NAME=X", help="the error a setting may have")
    parser.add_argument("--moisture", type=float, metavar="X", help="mean moisture (wet basis) of time_to_moisture")
    parser.add_argument("--out", type=pathlib.Path, metavar="DIR", help="study folder (default runs/study_<scene>)")
    parser.add_argument("--jobs", type=int, metavar="N", help="runs at once (default: the cores)")
    parser.add_argument("--threads", type=int, default=0, metavar="N", help="threads of each run (default cores/jobs)")
    parser.add_argument("--repeats", type=int, default=1, metavar="N",
                        help="run each setting N times: median wall and CPU time (default 1)")
    parser.add_argument("--cost", choices=("wall", "cpu"), default="wall", help="the cost of the Pareto plot")
    return parser


def main(argv=None):
    args = make_parser().parse_args(argv)
    try:
        return study(args)
    except StudyError as e:
        fail(str(e))


def study(args):
    scene = args.scene.resolve()
    build = args.build.resolve()
    data = read_scene(scene)
    table = study_table_options(data, scene)
    vary_specs = args.vary or table["vary"]
    if not vary_specs:
        raise StudyError("nothing to vary: give --vary KEY=V1,V2,... (or a [study] vary table in the scene)")
    vary = [parse_vary(s) for s in vary_specs]
    if len({k for k, _ in vary}) != len(vary):
        raise StudyError("--vary: a key is given twice (give all its values in one --vary)")
    settings, reference, why = build_matrix(vary, args.reference or table["reference"])
    moisture = args.moisture if args.moisture is not None else table.get("moisture")
    if moisture is not None and not (is_number(moisture) and 0 <= moisture < 1):
        raise StudyError(f"--moisture {moisture}: expected a mean wet-basis moisture in [0, 1)")
    metric_names = args.metric or table["metric"]
    for m in metric_names:
        if m not in study_metrics.ERRORS:
            raise StudyError(f"--metric {m}: unknown metric; the metrics are {', '.join(study_metrics.ERRORS)}")
    if "time_to_moisture" in metric_names and moisture is None:
        raise StudyError("--metric time_to_moisture needs --moisture X (the mean wet-basis moisture to reach)")
    jobs = args.jobs or table.get("jobs") or os.cpu_count() or 1
    if not isinstance(jobs, int) or jobs < 1:
        raise StudyError(f"--jobs {jobs}: expected a whole number >= 1")
    if args.repeats < 1:
        raise StudyError(f"--repeats {args.repeats}: expected a whole number >= 1")
    threads = args.threads or max(1, (os.cpu_count() or 1) // jobs)
    cost = "wall_s" if args.cost == "wall" else "cpu_s"
    out = (args.out or pathlib.Path("runs") / f"study_{scene.stem}_{scene.parent.name}").resolve()

    base = absolute_paths({k: v for k, v in data.items() if k != "study"}, scene.parent)
    (out / "scenes").mkdir(parents=True, exist_ok=True)
    (out / "runs").mkdir(exist_ok=True)
    for s in settings:
        variant = copy.deepcopy(base)
        for key, _, value in s.overrides:
            set_key(variant, key, value)
        s.end_time_s = float(variant.get("run", {}).get("end_time_s", 0.0) or 0.0)  # for the progress line
        header = f"# {scene} with {s.label}" + (" (the study's reference)" if s.reference else "") + "\n"
        (out / "scenes" / f"{s.name}.toml").write_text(header + dump_toml(variant))
    say(f"{len(settings)} settings of {scene.name}; reference {reference.name} ({reference.label}; {why}); "
        f"{jobs} at once, {threads} thread(s) each; folder {out}")

    check_all(settings, build, out, jobs)
    run_all(settings, build, out, jobs, threads, base.get("run", {}).get("mode") == "coupled", args.repeats)

    keys = list(dict.fromkeys(k for s in settings for k, _, _ in s.overrides))
    if reference.result.ok:
        ref_series = study_metrics.Series.read(out / "runs" / reference.name, base)
        for s in settings:
            if s.result.ok:
                s.result.metrics = study_metrics.compute(out / "runs" / s.name, base, ref_series, moisture)
    available = [m for m in study_metrics.ERRORS if any(m in s.result.metrics for s in settings)]
    values_names = [m for m in study_metrics.VALUES if any(m in s.result.metrics for s in settings)]
    if not metric_names:
        metric_names = [m for m in study_metrics.DEFAULT_ORDER if m in available][:1] or available[:1]
    tolerances = parse_tolerances(args.tolerance or table.get("tolerance"), metric_names)
    write_csv(out / "study.csv", settings, keys, available, values_names)
    failed = [s for s in settings if not s.result.ok]
    if not reference.result.ok:
        say(f"wrote {out / 'study.csv'}")
        fail(f"the reference {reference.name} ({reference.label}) failed: {reference.result.error}; "
             f"no errors can be measured (name another with --reference)", 1)
    missing = [m for m in metric_names if m not in available]
    if missing:
        say(f"no values for {', '.join(missing)} in these runs' outputs")
        metric_names = [m for m in metric_names if m in available]
    choice = recommend(settings, metric_names, tolerances, cost) if metric_names else None
    if metric_names:
        draw_pareto(out / "pareto.png", settings, metric_names, cost, f"{scene.parent.name}/{scene.name}: "
                    + ", ".join(keys))
    shown = metric_names + [m for m in ("time_to_moisture", "books") if m in available and m not in metric_names]
    text = markdown(settings, keys, shown, values_names, reference, why, choice, tolerances, cost,
                    f"{scene.parent.name}/{scene.name}", metric_names)
    (out / "study.md").write_text(text)
    print(text)
    say(f"wrote {out / 'study.csv'}, {out / 'pareto.png'} and {out / 'study.md'}"
        + (f"; {len(failed)} of {len(settings)} settings failed (their rows say why)" if failed else ""))
    return 0


def check_all(settings, build, out, jobs):
    """Every varied scene through the solvers' --check first: a scene every setting makes invalid is a
    bad --vary (exit 2 with the solver's line); a setting only some refuse is a failed row."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        errors = list(pool.map(lambda s: check_setting(build, out / "scenes" / f"{s.name}.toml"), settings))
    if all(errors):
        raise StudyError(f"every setting is refused; {settings[0].name} ({settings[0].label}): {errors[0]}")
    for s, e in zip(settings, errors):
        if e:
            s.result = RunResult("refused", f"refused: {e}", None, None, None)
            say(f"{s.name} ({s.label}) is refused: {e}")


if __name__ == "__main__":
    sys.exit(main())
