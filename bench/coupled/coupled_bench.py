#!/usr/bin/python3
"""Coupled-run benchmark on the coke_silo scene (README.md beside this file).

    /usr/bin/python3 bench/coupled/coupled_bench.py --build BUILD [--out out/bench_coupled]
        [--scene cases/coke_silo/scene_small.toml] [--end-time 20] [--repeats 3]
        [--windows 0.01 0.02 0.04] [--reference-window 0.005] [--full-end-time 0] [--threads 1]

For each (scheme, coupling interval) it runs the scene through the runner `--repeats` times and
reads the processes' own timers (the "timing: ..." line each process logs at the end, see
common/include/kiln/log/phase_clock.hpp):

  kiln-particles: dem, drying (CVODE), coupling (locate, sample, drag, source fields), bridge
                  (send, receive and waiting for the fluid), output
  kiln-fluid:     fluid (sources applied, gas advanced), bridge (waiting for the particles), output

and prints medians: wall time per simulated second, the shares, and the largest absolute
difference of the mean moisture curve (wet basis) from the reference run (serial scheme at
--reference-window). With --full-end-time T it also runs the full-size scene (scene.toml) for T
simulated seconds with the parallel scheme and projects the wall time of the seed's 240 s.
The load average is printed before and after: the machine is shared and its numbers are noisy.
"""
import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "cases" / "coke_silo"))
from variant import make_variant  # noqa: E402

RUNNER = ROOT / "cases" / "runner" / "kiln_run.py"


def timing(log):
    """The key=value pairs of the last 'timing:' line of a process log."""
    line = None
    for l in pathlib.Path(log).read_text(encoding="utf-8", errors="replace").splitlines():
        if "timing: wall_s=" in l:
            line = l
    if line is None:
        raise SystemExit(f"{log}: no timing line")
    return {k: float(v) for k, v in re.findall(r"(\w+)=([-0-9.eE+naninf]+)", line.split("timing:", 1)[1])}


def moisture_curve(out):
    d = np.genfromtxt(pathlib.Path(out) / "summary.csv", delimiter=",", names=True)
    return d["time_s"], d["moisture_wb_mean"]


def run(build, scene, out, threads):
    """Runs the scene into `out` (a finished run already there is reused: delete it to repeat)."""
    out = pathlib.Path(out)
    try:
        if (out / "summary.csv").exists():
            return timing(out / "particles.log"), timing(out / "fluid.log")
    except (SystemExit, OSError):
        pass
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    argv = ["/usr/bin/python3", str(RUNNER), "--build", str(build), str(scene), "--out", str(out)]
    if threads:
        argv += ["--threads", str(threads)]
    r = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    if r.returncode != 0:
        lines = [l for l in r.stderr.strip().splitlines() if "error" in l]
        raise RunFailed(lines[-1] if lines else f"exit {r.returncode}")
    return timing(pathlib.Path(out) / "particles.log"), timing(pathlib.Path(out) / "fluid.log")


class RunFailed(Exception):
    pass


def report_full(p, f):
    """Wall time per simulated second, shares, and the 240 s projections (measured wall time, and the
    CPU-time bound on 2 idle cores: each process has one, the slower one sets the pace)."""
    per_s = p["wall_per_simulated_s"]
    sim = p["simulated_s"]
    cpu_p = p.get("cpu_s", float("nan")) / sim
    cpu_f = f.get("cpu_s", float("nan")) / sim
    print(f"  {per_s:.3f} s wall per simulated s; particles: dem {p['dem_pct']:.1f} %, drying {p['drying_pct']:.1f} %, "
          f"coupling {p['coupling_pct']:.1f} %, bridge+wait {p['bridge_pct']:.1f} %, output {p['output_pct']:.1f} %; "
          f"fluid: fluid {f['fluid_pct']:.1f} %, bridge+wait {f['bridge_pct']:.1f} %")
    print(f"  CPU time per simulated s: particles {cpu_p:.3f} s, fluid {cpu_f:.3f} s")
    print(f"  projected wall time of 240 s simulated: {240 * per_s / 3600:.2f} h as measured (this load); "
          f"{240 * max(cpu_p, cpu_f) / 3600:.2f} h on 2 idle cores (the slower process's CPU time)")


def median(xs):
    """Median of the finite values (runs of an older build have no cpu_s)."""
    xs = [x for x in xs if x == x]
    return statistics.median(xs) if xs else float("nan")


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--build", required=True)
    a.add_argument("--out", default="out/bench_coupled")
    a.add_argument("--scene", default=str(ROOT / "cases" / "coke_silo" / "scene_small.toml"))
    a.add_argument("--full-scene", default=str(ROOT / "cases" / "coke_silo" / "scene.toml"))
    a.add_argument("--end-time", type=float, default=20.0)
    a.add_argument("--repeats", type=int, default=3)
    a.add_argument("--windows", type=float, nargs="*", default=[0.01, 0.02, 0.04])
    a.add_argument("--reference-window", type=float, default=0.005)
    a.add_argument("--schemes", nargs="*", default=["serial", "parallel"])
    a.add_argument("--full-end-time", type=float, default=0.0)
    a.add_argument("--threads", type=int, default=1, help="threads per process (runner --threads); 1 + 1 = the 2 cores")
    o = a.parse_args()
    out = pathlib.Path(o.out)
    out.mkdir(parents=True, exist_ok=True)
    load0 = os.getloadavg()
    print(f"load average before: {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f} ({os.cpu_count()} cores)", flush=True)

    # reference: serial scheme, finest interval, once
    ref_dir = out / f"reference_serial_w{o.reference_window:g}"
    ref_scene = make_variant(o.scene, out / f"{ref_dir.name}.toml", end_time=o.end_time, scheme="serial",
                             window=o.reference_window)
    if not (ref_dir / "summary.csv").exists():
        print(f"reference: serial, window {o.reference_window:g} s", flush=True)
        run(o.build, ref_scene, ref_dir, o.threads)
    t_ref, X_ref = moisture_curve(ref_dir)

    rows = []
    for scheme in o.schemes:
        for w in o.windows:
            scene = make_variant(o.scene, out / f"{scheme}_w{w:g}.toml", end_time=o.end_time, scheme=scheme, window=w)
            ps, fs, errs = [], [], []
            for k in range(o.repeats):
                d = out / f"{scheme}_w{w:g}_r{k}"
                try:
                    p, f = run(o.build, scene, d, o.threads)
                except RunFailed as e:
                    print(f"  {scheme:8s} window {w:<6g} run {k}: FAILED: {e}", flush=True)
                    break
                ps.append(p)
                fs.append(f)
                t, X = moisture_curve(d)
                errs.append(float(np.max(np.abs(np.interp(t_ref, t, X) - X_ref))))
                print(f"  {scheme:8s} window {w:<6g} run {k}: {p['wall_per_simulated_s']:.3f} s per simulated s, "
                      f"bridge {p['bridge_pct']:.1f} %, max |dX| {errs[-1]:.2e}", flush=True)
            rows.append((scheme, w, ps, fs, errs))

    print()
    print(f"scene {pathlib.Path(o.scene).name}, {o.end_time:g} s simulated, median of {o.repeats} runs; reference: serial, "
          f"window {o.reference_window:g} s")
    print("| scheme | window [s] | wall per simulated s [s] | CPU per simulated s, particles / fluid [s] "
          "| particles: dem / drying / coupling / bridge+wait / output [%] "
          "| fluid: fluid / bridge+wait [%] | max abs diff of mean moisture (wb) |")
    print("|---|---|---|---|---|---|---|")
    for scheme, w, ps, fs, errs in rows:
        if not ps:
            print(f"| {scheme} | {w:g} | failed (see the run log above) | | | | |")
            continue
        m = lambda key, src=ps: median([x[key] for x in src])
        cpu = lambda src: median([x.get("cpu_s", float("nan")) / x["simulated_s"] for x in src])
        print(f"| {scheme} | {w:g} | {m('wall_per_simulated_s'):.3f} | {cpu(ps):.3f} / {cpu(fs):.3f} | "
              f"{m('dem_pct'):.1f} / {m('drying_pct'):.1f} / "
              f"{m('coupling_pct'):.1f} / {m('bridge_pct'):.1f} / {m('output_pct'):.1f} | "
              f"{m('fluid_pct', fs):.1f} / {m('bridge_pct', fs):.1f} | {median(errs):.2e} |")

    if o.full_end_time > 0:
        d = out / f"full_parallel_{o.full_end_time:g}s"
        scene = make_variant(o.full_scene, out / f"{d.name}.toml", end_time=o.full_end_time, scheme="parallel")
        print(f"\nfull-size scene, parallel, {o.full_end_time:g} s simulated:", flush=True)
        p, f = run(o.build, scene, d, o.threads)
        report_full(p, f)
    load1 = os.getloadavg()
    print(f"\nload average after: {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f}")


if __name__ == "__main__":
    main()
