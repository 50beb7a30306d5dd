#!/usr/bin/python3
"""Work-precision table of the particle integrators (issue 2), as a `kiln study` (docs/study.md).

For each scene it runs kiln-particles with CVODE at several tolerances and with the fixed-step
Euler methods at several sub-steps, compares each run with a tight reference (CVODE, rtol 1e-10)
and prints the study's table: the error of the mean moisture over the run (L-inf, kg/kg wet
basis), the error of the time to dry (the mean moisture down to 1 % of its start) and the wall
time (median of --repeats runs, one run at a time). Usage:

    work_precision.py --build build [--repeats 3] [--batch-count 1000] [--out DIR]
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
STUDY = ROOT / "cases" / "runner" / "kiln_study.py"

INTEGRATORS = ([f'{{model="cvode",rtol={r:g},batch_size=16}}' for r in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)]
               + [f'{{model="implicit_euler",step_s={h:g},batch_size=16}}' for h in (1.0, 0.25, 0.05)]
               + [f'{{model="explicit_euler",step_s={h:g},batch_size=16}}' for h in (1.0, 0.25, 0.05)])
REFERENCE = '{model="cvode",rtol=1e-10,batch_size=16}'

# (scene, mean moisture at the start, wet basis: time_to_moisture is taken at 1 % of it)
SCENES = (("cases/single_particle/scene.toml", 0.4 / 1.4), ("cases/particle_batch/scene.toml", 0.244))


def study(build, scene, start_moisture, repeats, count, out):
    fixed = ["--vary", "run.output_interval_s=1.0", "--vary", "particle_output.particle_series=false"]
    if count:
        fixed += ["--vary", f"particles.count={count}"]
    command = [sys.executable, str(STUDY), "--build", str(build), str(ROOT / scene), "--vary",
               "integrator=" + ",".join(INTEGRATORS), *fixed, "--reference", f"integrator={REFERENCE}",
               "--moisture", f"{0.01 * start_moisture:.6g}", "--metric", "moisture_mean_linf", "--metric",
               "time_to_moisture", "--jobs", "1", "--repeats", str(repeats), "--out", str(out)]
    done = subprocess.run(command, stdout=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"the study of {scene} failed (status {done.returncode})")
    print(f"\n### {scene}" + (f" ({count} particles)" if count else "") + "\n")
    print(done.stdout)
    sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--batch-count", type=int, default=1000, help="particles of the particle_batch scene")
    parser.add_argument("--out", type=pathlib.Path, help="keep the study folders here (default: a temporary folder)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or pathlib.Path(tmp)
        (scene_sp, x_sp), (scene_pb, x_pb) = SCENES
        study(args.build.resolve(), scene_sp, x_sp, args.repeats, None, out / "single_particle")
        study(args.build.resolve(), scene_pb, x_pb, max(1, args.repeats // 3), args.batch_count, out / "particle_batch")


if __name__ == "__main__":
    main()
