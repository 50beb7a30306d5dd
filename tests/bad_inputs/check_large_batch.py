#!/usr/bin/python3
"""`./kiln check` of the documented maximum, [particles] count = 5e7, must not build the particles
(issue 13, item 14: it took 45 s and 5.1 GB). Both scenes below (every particle alike, and a
log-normal diameter, which draws and checks every particle) are checked through the runner under
a 1 GiB address-space limit; holding 5e7 particles needs 5 GB, so a check that builds them fails.

    check_large_batch.py BUILD_DIR WORK_DIR
"""
import pathlib
import resource
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
RUNNER = HERE.parents[1] / "cases" / "runner" / "kiln_run.py"
LIMIT = 1 << 30

SCENE = """[run]
mode = "prescribed_gas"
end_time_s = 10.0
window_s = 1.0

[prescribed_gas]
temperature_K = 373.15
relative_humidity = 0.01

[particles]
count = 50000000
diameter_m = {diameter}
temperature_K = 293.15
moisture_dry_basis = 0.30

[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
porosity = 0.5

[heat_transfer]
model = "ranz_marshall"

[drying]
model = "constant_rate"
"""


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (LIMIT, LIMIT))


def main():
    build, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    work.mkdir(parents=True, exist_ok=True)
    failed = []
    for name, diameter in (("alike", "3.0e-3"),
                           ("log_normal", '{ distribution = "log_normal", median = 3e-3, geometric_std = 1.3 }')):
        scene = work / f"batch_5e7_{name}.toml"
        scene.write_text(SCENE.format(diameter=diameter))
        done = subprocess.run(["/usr/bin/python3", str(RUNNER), "--build", str(build), "--check", str(scene)],
                              capture_output=True, text=True, preexec_fn=limit, timeout=600)
        ok = done.returncode == 0 and "scene is valid" in done.stderr + done.stdout
        print(f"{name}: exit {done.returncode}" + ("" if ok else f"\n{done.stdout}{done.stderr}"))
        if not ok:
            failed.append(name)
    if failed:
        sys.exit(f"a check of 5e7 particles failed within {LIMIT >> 20} MiB: {', '.join(failed)}")
    print(f"both checks of 5e7 particles passed within {LIMIT >> 20} MiB of address space")


if __name__ == "__main__":
    main()
