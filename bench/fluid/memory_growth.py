#!/usr/bin/python3
"""kiln-fluid's memory over a long coupled run: cases/single_particle_coupled (1 s windows, a field
snapshot every `--output-every` windows), run for N and for 2N windows with kiln-particles; prints
kiln-fluid's anonymous resident memory (RssAnon: the heap, not the mapped libraries) at the end of
each and the growth per window between them. Not a test (common/tests/io/hdf5_test.cpp holds the
assertion); issue 13 item 14 measured about 53 B per window on main.

    bench/fluid/memory_growth.py --build build [--windows 4000] [--output-every 800]
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENE = ROOT / "cases" / "single_particle_coupled" / "scene.toml"


def rss_anon_kb(pid):
    try:
        return int(re.search(r"RssAnon:\s+(\d+)", pathlib.Path(f"/proc/{pid}/status").read_text()).group(1))
    except (OSError, AttributeError):
        return None


def run(build, windows, output_every, work):
    out = work / f"w{windows}"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    text = SCENE.read_text()
    text = re.sub(r"(?m)^end_time_s = .*$", f"end_time_s = {float(windows)}", text)
    text = re.sub(r"(?m)^output_interval_s = .*$", f"output_interval_s = {float(output_every)}", text)
    scene = out / "scene.toml"
    scene.write_text(text)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
    args = [str(scene), "--out", str(out), "--threads", "1"]
    logs = [open(out / n, "w") for n in ("particles.log", "fluid.log")]
    particles = subprocess.Popen([str(build / "particles" / "kiln-particles")] + args, stderr=logs[0], env=env)
    fluid = subprocess.Popen([str(build / "fluid" / "kiln-fluid")] + args, stderr=logs[1], env=env)
    last = None
    while fluid.poll() is None:  # the last sample: after the last window, before the process ends
        last = rss_anon_kb(fluid.pid) or last
        time.sleep(0.05)
    particles.wait()
    for f in logs:
        f.close()
    if fluid.returncode or particles.returncode:
        raise SystemExit(f"{windows} windows: exit {fluid.returncode} (fluid), {particles.returncode} (particles); see {out}")
    return last


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    ap.add_argument("--windows", type=int, default=4000, help="N (the second run has 2N)")
    ap.add_argument("--output-every", type=int, default=800, help="windows between field snapshots")
    ap.add_argument("--work", type=pathlib.Path, default=ROOT / "build-bench-fluid" / "memory")
    a = ap.parse_args()
    n = a.windows
    first, second = (run(a.build.resolve(), w, a.output_every, a.work) for w in (n, 2 * n))
    print("| windows | snapshots | kiln-fluid RssAnon kB |\n|---:|---:|---:|")
    for w, kb in ((n, first), (2 * n, second)):
        print(f"| {w} | {w // a.output_every + 1} | {kb} |")
    print(f"growth: {(second - first) * 1024 / n:.1f} B per window")


if __name__ == "__main__":
    main()
