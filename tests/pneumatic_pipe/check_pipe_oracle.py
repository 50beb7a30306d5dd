#!/usr/bin/python3
"""Integration test of the reduced pneumatic line (cases/pneumatic_pipe/scene_small_plug*.toml):
runs kiln-particles with the Python plug-flow fluid through the runner for 3 mm and 1 mm pellets and
compares the time-mean axial profiles of particle and gas temperature with the independent oracle of
cases/pneumatic_pipe/oracle.py (steady two-stream heat exchange in plug flow, Li-Mason Nusselt
correlation, IAPWS air properties: no kiln code, no number a run printed).

Checks (tolerances and why: cases/pneumatic_pipe/README.md, "Oracle"):
  1. particle temperature rise T_p - T_p0 and gas temperature drop T_g0 - T_g in every bin between
     0.2 m and 1.8 m within 8 % of the oracle's rise/drop plus 0.05 K;
  2. the distance in which T_g - T_p falls to half its inlet value is within 0.15 m of the oracle's,
     and shorter for 1 mm than for 3 mm pellets (by the oracle: 0.46 m against 1.07 m).

    check_pipe_oracle.py --build BUILD --out DIR [--reuse]
"""
import argparse
import pathlib
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
CASE = ROOT / "cases" / "pneumatic_pipe"
sys.path.insert(0, str(CASE))
import oracle  # noqa: E402
import pipe_profiles  # noqa: E402

REL, ABS = 0.08, 0.05          # profile tolerance: 8 % of the oracle's change + 0.05 K
HALF_TOL_M = 0.15              # half-approach distance tolerance
X_LO, X_HI = 0.2, 1.8          # bins compared (away from the feed and the outlet cells)


def half_distance(x, dT, dT0):
    """First x where dT falls below dT0 / 2 (linear between bins)."""
    below = np.nonzero(dT < 0.5 * dT0)[0]
    if len(below) == 0:
        return np.inf
    k = below[0]
    if k == 0:
        return x[0]
    return float(np.interp(0.5 * dT0, [dT[k], dT[k - 1]], [x[k], x[k - 1]]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--reuse", action="store_true", help="use existing runs in --out (development)")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    failures, halves = [], {}
    for scene in ("scene_small_plug.toml", "scene_small_plug_1mm.toml"):
        run_dir = out / scene.removesuffix(".toml")
        if not (a.reuse and (run_dir / "particles.h5").exists()):
            started = time.monotonic()
            # one thread: a few thousand particles gain nothing from a second one on a shared machine
            code = subprocess.run(["/usr/bin/python3", str(ROOT / "cases" / "runner" / "kiln_run.py"), "--build", a.build,
                                   str(CASE / scene), "--out", str(run_dir), "--threads", "1"]).returncode
            print(f"{scene}: runner exit {code} after {time.monotonic() - started:.0f} s")
            if code != 0:
                print(f"FAIL: {scene} did not run (exit {code})")
                return 1
        run = pipe_profiles.Run(run_dir)
        x, Tp, count, up, s, Tg, frames = pipe_profiles.profiles(run, 0.5 * run.end, run.end, 20)
        line = oracle.line_from_scene(run.scene)
        prof = oracle.solve(line, run.length)
        Tp_o, Tg_o = oracle.at(prof, x, "T_p"), oracle.at(prof, x, "T_g")
        Tg_sim = np.interp(x, s, Tg)
        Tp0, Tg0 = line.particle_T0_K, line.gas_T0_K
        sel = (x >= X_LO) & (x <= X_HI)
        print(f"{scene}: {frames} snapshots, {int(count.sum())} particle samples; oracle R = {prof['R']:.4f}")
        print("   x_m   T_p sim  T_p oracle   T_g sim  T_g oracle   u_p sim  u_p oracle")
        for i in np.nonzero(sel)[0]:
            print(f"  {x[i]:5.2f}  {Tp[i]:8.3f}  {Tp_o[i]:8.3f}  {Tg_sim[i]:8.3f}  {Tg_o[i]:8.3f}  {up[i]:7.3f}  "
                  f"{oracle.at(prof, x[i], 'u_p'):7.3f}")
        rise_err = np.abs((Tp - Tp0) - (Tp_o - Tp0))[sel]
        rise_tol = (REL * (Tp_o - Tp0) + ABS)[sel]
        drop_err = np.abs((Tg0 - Tg_sim) - (Tg0 - Tg_o))[sel]
        drop_tol = (REL * (Tg0 - Tg_o) + ABS)[sel]
        print(f"  worst particle-rise error {np.max(rise_err / rise_tol):.2f} of the tolerance "
              f"(max {np.max(rise_err):.3f} K); gas-drop error {np.max(drop_err / drop_tol):.2f} of it "
              f"(max {np.max(drop_err):.3f} K)")
        if np.any(rise_err > rise_tol) or not np.all(np.isfinite(rise_err)):
            failures.append(f"{scene}: particle temperature rise off the oracle by up to {np.max(rise_err):.3f} K")
        if np.any(drop_err > drop_tol) or not np.all(np.isfinite(drop_err)):
            failures.append(f"{scene}: gas temperature drop off the oracle by up to {np.max(drop_err):.3f} K")
        dT0 = Tg0 - Tp0
        h_sim = half_distance(x, Tg_sim - Tp, dT0)
        xo = prof["x_m"]
        h_or = half_distance(xo, prof["T_g"] - prof["T_p"], dT0)
        halves[scene] = h_sim
        print(f"  T_g - T_p halves within {h_sim:.3f} m (oracle {h_or:.3f} m)")
        if not abs(h_sim - h_or) <= HALF_TOL_M:
            failures.append(f"{scene}: half-approach distance {h_sim:.3f} m, oracle {h_or:.3f} m")
    if not halves["scene_small_plug_1mm.toml"] < halves["scene_small_plug.toml"]:
        failures.append("1 mm pellets do not approach the gas temperature in a shorter distance than 3 mm pellets")
    for f in failures:
        print("FAIL:", f)
    print("PASS" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
