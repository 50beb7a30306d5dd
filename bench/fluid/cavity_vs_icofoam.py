#!/usr/bin/python3
"""Lid-driven cavity, kiln-fluid side by side with OpenFOAM icoFoam on this machine, same session.

  bench/fluid/cavity_vs_icofoam.py --kiln BUILD/fluid/kiln-fluid [--reps 3] [--steady]
        [--sizes 128 256] [--steps 500 200] [--re 100] [--work DIR]

Wall-clock medians are the headline; CPU-second medians are printed beside them because on a busy
shared machine they are the steadier measure of work (for 2 cores they add both processes/threads).

Both codes run the unit cavity (lid speed 1, nu = 1/Re) on the same N x N x 1 mesh with the same
time step dt = 1/N (lid Courant number 1) and the same number of steps from rest, on 1 and 2 cores
(icoFoam: 1 process or mpirun -np 2; kiln-fluid: OMP_NUM_THREADS). Timings are of the whole solver
process (start-up and the final write included), medians of --reps runs; the load of other
processes during each run is measured as in the OpenFOAM scripts. icoFoam is driven by the shared
peer-benchmark scripts (shared/bench/openfoam: run_case.py, centreline.py), which this script calls.

--steady also runs both codes to a steady state (centreline change below 1e-4 per unit time,
sampled once per unit time) and reports the time to reach it and max |u - u_Ghia| on x = 0.5
(Ghia, Ghia & Shin 1982, Table I, at the 15 interior points, u from the mean of the two cell
centres either side of the line, as centreline.py does for OpenFOAM).

OpenFOAM comes from Debian: the script runs `apt-get install -y openfoam` when it is missing.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def shared_openfoam():
    for cand in (os.environ.get("KILN_SHARED", ""), os.path.join(REPO, "..", "shared"), "/work/shared"):
        d = os.path.join(cand, "bench", "openfoam")
        if cand and os.path.isfile(os.path.join(d, "run_case.py")):
            return os.path.abspath(d)
    sys.exit("cannot find shared/bench/openfoam (set KILN_SHARED to the shared folder)")


OF = shared_openfoam()
sys.path.insert(0, OF)
import run_case  # noqa: E402  (the shared scripts: proc_stat_busy, parse_log)
import centreline  # noqa: E402  (load_ghia, interp)


def ensure_openfoam():
    if shutil.which("icoFoam"):
        return
    print("# installing openfoam (apt-get install -y openfoam)", flush=True)
    subprocess.run(["apt-get", "update", "-qq"], check=True)
    subprocess.run(["apt-get", "install", "-y", "-qq", "openfoam"], check=True,
                   env={**os.environ, "DEBIAN_FRONTEND": "noninteractive"})


def foam(args, cwd):
    cmd = f". {OF}/env.sh && /usr/bin/python3 {OF}/" + " ".join(args)
    out = subprocess.run(["bash", "-c", cmd], cwd=cwd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"OpenFOAM script failed: {cmd}\n{out.stdout}\n{out.stderr}")
    return [json.loads(l) for l in out.stdout.splitlines() if l.startswith("{")]


SCENE = """[run]
end_time_s = {end}
[fluid]
energy = false
vapour = false
[fluid.grid]
size_m = [1.0, 1.0, {h}]
cells = [{n}, {n}, 1]
[fluid.gas]
model = "constant"
density_kg_m3 = 1.0
viscosity_Pa_s = {nu}
[fluid.time]
{time}
[fluid.numerics]
momentum_scheme = "central"   # icoFoam's Gauss linear
pressure_tolerance = 1e-6
momentum_tolerance = 1e-5
[fluid.output]
interval_s = {interval}
[fluid.boundaries]
x_min = {{ type = "wall" }}
x_max = {{ type = "wall" }}
y_min = {{ type = "wall" }}
y_max = {{ type = "wall", velocity_m_s = [1.0, 0.0, 0.0] }}
z_min = {{ type = "symmetry" }}
z_max = {{ type = "symmetry" }}
"""


def run_kiln(kiln, work, name, n, re_, steps, threads, interval=None, courant=None):
    """steps at dt = 1/n, or (courant given) the same simulated time with an adaptive step"""
    case = os.path.join(work, "kiln", name)
    os.makedirs(case, exist_ok=True)
    end = steps / n
    time_table = f"time_step_s = {1.0 / n!r}" if courant is None else f"courant = {courant!r}\nmax_courant = 10.0"
    with open(os.path.join(case, "scene.toml"), "w") as f:
        f.write(SCENE.format(end=repr(end), h=repr(1.0 / n), n=n, nu=repr(1.0 / re_),
                             interval=repr(interval or end), time=time_table))
    env = {**os.environ, "OMP_NUM_THREADS": str(threads)}
    with open(os.path.join(case, "log"), "w") as log:
        busy0 = run_case.proc_stat_busy()
        t0 = time.perf_counter()
        p = subprocess.Popen([kiln, "scene.toml", "--out", "out"], cwd=case, stdout=log, stderr=log, env=env)
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        busy1 = run_case.proc_stat_busy()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"kiln-fluid failed, see {case}/log")
    cpu = ru.ru_utime + ru.ru_stime
    return {"wall_s": wall, "cpu_s": cpu, "others_cores": max(0.0, busy1 - busy0 - cpu) / wall,
            "cell_steps_per_s": n * n * steps / wall, "case": case}


def kiln_centreline(case, n):
    """u on x = 0.5 (mean of the two cells either side) per snapshot, from out/fields.h5."""
    import h5py
    rows = []
    with h5py.File(os.path.join(case, "out", "fields.h5"), "r") as f:
        for k in sorted(k for k in f if k.startswith("step_")):
            u = f[k]["gas_velocity"][0, :, :, 0]  # [y, x]
            rows.append((float(f[k].attrs["time_s"]), [0.5 * (u[j, n // 2 - 1] + u[j, n // 2]) for j in range(n)]))
    return rows


def log_clock(case):
    """(simulated t, wall seconds since start) from the kiln-fluid log's output lines."""
    stamps, t0 = [], None
    for line in open(os.path.join(case, "log")):
        m = re.match(r"\[(\d+):(\d+):(\d+\.\d+)\]", line)
        if not m:
            continue
        s = int(m.group(1)) * 3600 + int(m.group(2)) * 60 + float(m.group(3))
        t0 = s if t0 is None else t0
        mt = re.search(r" t = (\S+) s:", line)
        if mt:
            stamps.append((float(mt.group(1)), s - t0))
    return stamps


def ghia_error(ucentre, n, re_):
    ys = [0.0] + [(j + 0.5) / n for j in range(n)] + [1.0]
    uc = [0.0] + list(ucentre) + [1.0]
    errs = [abs(centreline.interp(ys, uc, y) - us[re_]) for y, us in centreline.load_ghia() if 0.0 < y < 1.0]
    return max(errs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kiln", required=True)
    ap.add_argument("--work", default=os.path.join(REPO, "build-bench-fluid"))
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 256])
    ap.add_argument("--steps", type=int, nargs="+", default=[500, 200])
    ap.add_argument("--re", type=int, default=100)
    ap.add_argument("--procs", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--steady", action="store_true")
    ap.add_argument("--steady-size", type=int, default=128)
    ap.add_argument("--steady-units", type=int, default=30, help="time units (L/U) to run from rest")
    ap.add_argument("--skip-timing", action="store_true")
    a = ap.parse_args()
    kiln = os.path.abspath(a.kiln)
    ensure_openfoam()
    os.makedirs(a.work, exist_ok=True)
    print(f"# {time.strftime('%Y-%m-%d %H:%M')}, load average before: {open('/proc/loadavg').read().split()[:3]}")
    print("| mesh | Re | cores | steps | icoFoam wall s | kiln wall s | icoFoam cell-steps/s | kiln cell-steps/s "
          "| ratio (wall) | icoFoam CPU s | kiln CPU s | ratio (CPU) | other load (cores) foam / kiln |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n, steps in zip(a.sizes, a.steps):
        if a.skip_timing:
            break
        for np_ in a.procs:
            name = f"n{n}_re{a.re}_np{np_}"
            fo = foam([f"run_case.py bench_{name} --n {n} --re {a.re} --steps {steps} --np {np_} --reps {a.reps} "
                       "--tag kiln-bench"], a.work)
            ki = [run_kiln(kiln, a.work, name, n, a.re, steps, np_) for _ in range(a.reps)]
            fw = statistics.median(r["wall_s"] for r in fo)
            kw = statistics.median(r["wall_s"] for r in ki)
            fc = statistics.median(r["cpu_s"] for r in fo)
            kc = statistics.median(r["cpu_s"] for r in ki)
            cells = n * n * steps
            print(f"| {n}x{n} | {a.re} | {np_} | {steps} | {fw:.2f} | {kw:.2f} | {cells / fw:.3g} | {cells / kw:.3g} "
                  f"| {fw / kw:.1f} | {fc:.2f} | {kc:.2f} | {fc / kc:.1f} "
                  f"| {statistics.mean(r['others_cores'] for r in fo):.2f} / "
                  f"{statistics.mean(r['others_cores'] for r in ki):.2f} |", flush=True)
    if not a.steady:
        return
    print("\n| code | mesh | Re | time step | t_ss (change < 1e-4 per unit t) | wall s to t_ss | CPU s whole run "
          "| max abs err vs Ghia (end of run) |")
    print("|---|---|---|---|---|---|---|---|")
    n = a.steady_size
    units = a.steady_units
    name = f"steady_n{n}_re{a.re}"
    fo = foam([f"run_case.py {name} --n {n} --re {a.re} --steps {units * n} --reps 1 --probe-every {n} "
               "--tag kiln-steady"], a.work)[0]
    cl = foam([f"centreline.py work/{name} --n {n} --re {a.re}"], a.work)[0]
    print(f"| icoFoam | {n}x{n} | {a.re} | 1/{n} | {cl.get('t_ss')} | {cl.get('foam_clock_s_to_ss')} "
          f"| {fo['cpu_s']:.1f} | {cl['max_abs_err_ghia']:.4f} |", flush=True)
    for label, courant in ((f"1/{n}", None), ("adaptive, Courant 4", 4.0)):
        r = run_kiln(kiln, a.work, f"{name}_{'fixed' if courant is None else 'co4'}", n, a.re, units * n, 1,
                     interval=1.0, courant=courant)
        rows = kiln_centreline(r["case"], n)
        t_ss = next((t1 for (t0, u0), (t1, u1) in zip(rows, rows[1:])
                     if max(abs(p - q) for p, q in zip(u0, u1)) < 1e-4), None)
        clock = dict(log_clock(r["case"]))
        wall_ss = min(clock.items(), key=lambda kv: abs(kv[0] - t_ss))[1] if t_ss else float("nan")
        print(f"| kiln-fluid | {n}x{n} | {a.re} | {label} | {t_ss} | {wall_ss:.1f} | {r['cpu_s']:.1f} "
              f"| {ghia_error(rows[-1][1], n, a.re):.4f} |", flush=True)


if __name__ == "__main__":
    main()
