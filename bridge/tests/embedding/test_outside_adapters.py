"""The bridge as an outside project sees it: install it into a temporary prefix, build three fluid
adapters from examples/ against the installed files only (a C program with a plain gcc line and
pkg-config, the same code as a plug-in .so loaded with dlopen by a host program built with CMake's
find_package, and a Fortran program with gfortran and the installed module source), run each as
the fluid of a coupled scene with kiln-particles through the runner, and require exit 0: the
runner's cross-process ledger closed. Then kill -9 the particle side under each adapter: the
host must survive, get the bridge's error and its exit status, and run its atexit handlers.

Usage: test_outside_adapters.py BUILD_DIR SOURCE_DIR"""
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

BUILD = pathlib.Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else None
SOURCE = pathlib.Path(sys.argv[2]).resolve() if len(sys.argv) > 2 else None
PEER_LOST = 64 + 9

SCENE = """# The single_particle_coupled scene, short, with a fluid code from outside kiln.
[run]
mode = "coupled"
end_time_s = {end_time_s}
window_s = 1.0
output_interval_s = 5.0

[coupling]
scheme = "serial"
fluid = "{fluid}"

[particles]
count = 1
diameter_m = 3.0e-3
temperature_K = 293.15
moisture_dry_basis = 0.40
positions_m = [0.075, 0.045, 0.045]

[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
solid_conductivity_W_per_mK = 0.8
porosity = 0.5
critical_moisture_dry_basis = 0.20

[heat_transfer]
model = "ranz_marshall"

[mass_transfer]
vapour_diffusivity = "fuller"

[drying]
model = "receding_core"
crust_porosity = 0.3
crust_tortuosity = 4.0

[integrator]
model = "cvode"
rtol = 1e-6
"""


def run(command, **kw):
    done = subprocess.run(command, capture_output=True, text=True, **kw)
    if done.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, command))} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}")
    return done


class OutsideAdapters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="kiln-embed-"))
        cls.prefix = cls.tmp / "prefix"
        run(["cmake", "--install", str(BUILD), "--component", "bridge", "--prefix", str(cls.prefix)])
        cls.env = dict(os.environ, PKG_CONFIG_PATH=str(cls.prefix / "lib" / "pkgconfig"))
        cls.libdir = cls.prefix / "lib"
        cls.adapters = {"c": cls.build_c(), "plugin": cls.build_plugin(), "fortran": cls.build_fortran()}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def pkg_config(cls, *what):
        return run(["pkg-config", *what, "kiln_bridge"], env=cls.env).stdout.split()

    @classmethod
    def build_c(cls):
        exe = cls.tmp / "gas_box"
        src = SOURCE / "examples" / "c_gas_box"
        run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(src / "main.c"), str(src / "gas_box.c"),
             *cls.pkg_config("--cflags", "--libs"), f"-Wl,-rpath,{cls.libdir}"])
        return [str(exe)]

    @classmethod
    def build_plugin(cls):
        out = cls.tmp / "cmake"
        run(["cmake", "-S", str(SOURCE / "examples" / "c_gas_box"), "-B", str(out), f"-DCMAKE_PREFIX_PATH={cls.prefix}",
             "-DCMAKE_BUILD_TYPE=Release"])
        run(["cmake", "--build", str(out)])
        return [str(out / "gas_box_host"), str(out / "libgas_box_plugin.so")]

    @classmethod
    def build_fortran(cls):
        exe = cls.tmp / "gas_box_f"
        module = cls.prefix / "include" / "kiln" / "kiln_bridge.f90"
        run(["gfortran", "-std=f2008", "-Wall", "-J", str(cls.tmp), "-o", str(exe), str(module),
             str(SOURCE / "examples" / "fortran_gas_box" / "gas_box.f90"), *cls.pkg_config("--libs"),
             f"-Wl,-rpath,{cls.libdir}"])
        return [str(exe)]

    def scene(self, name, command, end_time_s):
        """A scene whose fluid is `command` (a wrapper script, as the runner starts one program)."""
        folder = self.tmp / name
        folder.mkdir(exist_ok=True)
        wrapper = folder / "fluid.sh"
        wrapper.write_text("#!/bin/sh\nexec " + " ".join(f"'{c}'" for c in command) + ' "$@"\n')
        wrapper.chmod(0o755)
        scene = folder / "scene.toml"
        scene.write_text(SCENE.format(end_time_s=end_time_s, fluid=wrapper.name))
        return scene

    def coupled_run_closes_the_ledger(self, name):
        scene = self.scene(name, self.adapters[name], 20.0)
        out = scene.parent / "run"
        done = subprocess.run(["/usr/bin/python3", str(SOURCE / "cases" / "runner" / "kiln_run.py"), "--build", str(BUILD),
                               str(scene), "--out", str(out), "--threads", "1"], capture_output=True, text=True,
                              timeout=300)
        self.assertEqual(done.returncode, 0, f"{done.stdout}\n{done.stderr}")
        rows = (out / "balance.csv").read_text().splitlines()
        self.assertEqual(len(rows), 1 + 1 + 20, "the header, the start and one row per window")
        said = done.stdout + done.stderr
        print(f"\n{name}: " + next((l for l in said.splitlines() if "ledger at" in l), "no ledger line"), file=sys.stderr)
        self.assertNotIn("ledger not checked", said)
        self.assertRegex(said, r"ledger at t = 20 s: water closes to \S+, energy closes to \S+ relative")
        self.assertTrue((out / "ledger_summary.csv").exists())

    def test_c_program_built_with_pkg_config(self):
        self.coupled_run_closes_the_ledger("c")

    def test_c_plugin_loaded_with_dlopen(self):
        self.coupled_run_closes_the_ledger("plugin")

    def test_fortran_program(self):
        self.coupled_run_closes_the_ledger("fortran")

    def host_survives_the_peer_killed(self, name):
        scene = self.scene(name + "_killed", self.adapters[name], 1.0e6)  # never ends by itself
        out = scene.parent / "run"
        out.mkdir(exist_ok=True)
        particles = subprocess.Popen([str(BUILD / "particles" / "kiln-particles"), str(scene), "--out", str(out),
                                      "--threads", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        host = subprocess.Popen(self.adapters[name] + [str(scene), "--out", str(out)], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        try:
            balance = out / "balance.csv"
            deadline = time.monotonic() + 60
            while not (balance.exists() and len(balance.read_text().splitlines()) >= 3):
                self.assertLess(time.monotonic(), deadline, "the adapter never completed two windows")
                if host.poll() is not None:
                    self.fail(f"the adapter ended ({host.returncode}) before the peer was killed: {host.stderr.read()}")
                time.sleep(0.05)
            particles.send_signal(signal.SIGKILL)
            _, err = host.communicate(timeout=60)
        finally:
            particles.kill()
            host.kill()
        self.assertEqual(host.returncode, PEER_LOST, err)
        self.assertIn("[peer lost]", err)
        return err

    def test_c_host_survives_kill_9_of_the_peer(self):
        self.host_survives_the_peer_killed("c")

    def test_plugin_host_carries_on_and_runs_its_atexit_handlers(self):
        err = self.host_survives_the_peer_killed("plugin")
        self.assertIn("the host carries on", err)
        self.assertIn("atexit handler ran", err)

    def test_fortran_host_survives_kill_9_of_the_peer(self):
        self.host_survives_the_peer_killed("fortran")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
