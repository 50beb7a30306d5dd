#!/usr/bin/python3
"""Both processes of cases/single_particle_coupled started by hand (docs/coupling.md, "By hand"), over
tcp on the loopback, each with its own run folder as on two machines: kiln-particles binds
tcp://127.0.0.1:PORT, kiln-fluid connects to it. Both must finish, and the books of the two
folders must close across the processes (coupled_ledger.py RUN_DIR --fluid-dir FLUID_DIR).

Usage: by_hand_tcp.py BUILD_DIR WORK_DIR
"""
import pathlib
import socket
import subprocess
import sys

import harness

build, work = pathlib.Path(sys.argv[1]).resolve(), harness.fresh(sys.argv[2])
with socket.socket() as s:  # a free port (the controller could also bind tcp://127.0.0.1:* and log it)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
text = harness.COUPLED_SCENE.read_text()
assert '\n[coupling]\nscheme = "serial"\n' in text
text = text.replace('\n[coupling]\nscheme = "serial"\n', f'\n[coupling]\nscheme = "serial"\nendpoint = "tcp://127.0.0.1:{port}"\n')
scene = work / "scene.toml"
scene.write_text(text)
env = harness.environment()
particles = subprocess.Popen([str(build / "particles/kiln-particles"), str(scene), "--out", str(work / "particles"),
                              "--threads", "1"], env=env, stderr=subprocess.PIPE, text=True)
fluid = subprocess.Popen([str(build / "fluid/kiln-fluid"), str(scene), "--out", str(work / "fluid"), "--threads", "1"],
                         env=env, stderr=subprocess.PIPE, text=True)
try:
    perr = particles.communicate(timeout=90)[1]
    ferr = fluid.communicate(timeout=30)[1]
except subprocess.TimeoutExpired:
    particles.kill()
    fluid.kill()
    sys.exit("the processes did not finish within 90 s")
print(f"kiln-particles: status {particles.returncode}; kiln-fluid: status {fluid.returncode}")
if particles.returncode or fluid.returncode:
    print(perr[-2000:], ferr[-2000:])
    sys.exit(1)
if f"tcp://127.0.0.1:{port}" not in perr:
    sys.exit("the controller's log does not show the tcp endpoint")
ledger = subprocess.run(["/usr/bin/python3", str(harness.ROOT / "cases/runner/coupled_ledger.py"), str(work / "particles"),
                         "--fluid-dir", str(work / "fluid")], capture_output=True, text=True)
print(ledger.stdout.strip(), ledger.stderr.strip())
sys.exit(ledger.returncode)
