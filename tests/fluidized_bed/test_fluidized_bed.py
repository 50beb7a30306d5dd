#!/usr/bin/python3
"""Integration test of cases/fluidized_bed/scene_small.toml (GitHub issue 6, scene 4).

Runs the reduced bed through both processes (the runner), then checks it against oracles that
cases/fluidized_bed/analyse.py computes from the scene's inputs alone (Ergun 1952 at the voidage
measured from the bead positions, the beads' weight per area, the inlet schedule):

1. fixed bed: between the in-bed taps dP/L is within ERGUN_TOL of Ergun at the measured voidage,
   for every velocity bin from 0.2 m/s to 0.75 U_mf (Wen-Yu);
2. fluidized (U > 1.5 U_mf): the mean plenum-to-freeboard dP is within WEIGHT_TOL of
   N m_p g (1 - rho_g/rho_p) / A, and no bin is beyond 2 WEIGHT_TOL;
3. books: the momentum the cells received equals minus the drag impulse on the beads (1e-8), the gas
   mass books close (1e-6 of the inflow), and in the fixed bed the drag the beads received (ledger)
   plus the gas's momentum change equals the gas's own sum of eps (-dp/dz) V (fields.h5) within
   DRAG_TOL: the momentum crosses the bridge intact;
4. the bed does not move below 0.75 U_mf (height within 2 %) and expands above 1.5 U_mf (> 5 %).
U_mf (measured against Wen-Yu and Ergun) is printed, not asserted: README.md says why.

    test_fluidized_bed.py --build BUILD --scene SCENE --out DIR [--reuse]
"""
import argparse
import math
import os
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "cases" / "fluidized_bed"))
import analyse  # noqa: E402

# Tolerances (README.md, "Oracles and tolerances" says why)
ERGUN_TOL = 0.05
WEIGHT_TOL = 0.10
DRAG_TOL = 0.02

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", type=pathlib.Path, required=True)
    ap.add_argument("--scene", type=pathlib.Path, required=True)
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--reuse", action="store_true", help="analyse an existing run in --out")
    a = ap.parse_args()
    if not a.reuse:
        env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
        code = subprocess.run(["/usr/bin/python3", str(ROOT / "cases" / "runner" / "kiln_run.py"), "--build",
                               str(a.build), str(a.scene), "--out", str(a.out), "--threads", "1"], env=env).returncode
        if code != 0:
            print(f"FAIL  the coupled run exited with status {code}")
            return 1
    sc, rows, s = analyse.analyse(a.scene, a.out)
    W, umf_wy = s["weight_per_area_Pa"], s["umf_wen_yu_m_s"]
    print(f"weight/area {W:.1f} Pa, U_mf Wen-Yu {umf_wy:.3f} m/s, Ergun (settled eps {s['packed']['eps_slab']:.3f}) "
          f"{s['umf_ergun_packed_m_s']:.3f} m/s, measured {s['umf_measured_m_s']:.3f} m/s")

    fixed = [r for r in rows if 0.2 <= r["U_m_s"] <= 0.75 * umf_wy]
    check(len(fixed) >= 5, f"{len(fixed)} velocity bins in the fixed bed (>= 5)")
    for r in fixed:
        dev = r["dPdz_bed_Pa_m"] / r["ergun_dPdz_Pa_m"] - 1
        check(abs(dev) <= ERGUN_TOL, f"U = {r['U_m_s']:.3f} m/s: dP/L {r['dPdz_bed_Pa_m']:.0f} Pa/m vs Ergun "
              f"{r['ergun_dPdz_Pa_m']:.0f} Pa/m at eps {r['eps_between_taps']:.4f}: {dev:+.1%} (tol {ERGUN_TOL:.0%})")

    fluid = [r for r in rows if r["U_m_s"] > analyse.FLUIDIZED * umf_wy]
    check(len(fluid) >= 3, f"{len(fluid)} velocity bins above {analyse.FLUIDIZED} U_mf (>= 3)")
    if fluid:
        mean = sum(r["dP_total_Pa"] for r in fluid) / len(fluid)
        check(abs(mean / W - 1) <= WEIGHT_TOL,
              f"fluidized: mean dP {mean:.1f} Pa vs weight/area {W:.1f} Pa: {mean / W - 1:+.1%} (tol {WEIGHT_TOL:.0%})")
        worst = max(fluid, key=lambda r: abs(r["dP_total_Pa"] / W - 1))
        check(abs(worst["dP_total_Pa"] / W - 1) <= 2 * WEIGHT_TOL,
              f"fluidized: worst bin U = {worst['U_m_s']:.3f} m/s dP {worst['dP_total_Pa']:.1f} Pa "
              f"({worst['dP_total_Pa'] / W - 1:+.1%}, tol {2 * WEIGHT_TOL:.0%})")

    b = s["books"]
    check(b["momentum_closure_rel"] <= 1e-8,
          f"momentum: cells received {b['momentum_sent_z_Ns']:.6g} N s, beads {b['drag_impulse_z_Ns']:.6g} N s "
          f"(relative {b['momentum_closure_rel']:.1e} <= 1e-8)")
    check(b["gas_mass_imbalance_rel"] <= 1e-6,
          f"gas mass: in {b['gas_mass_in_kg']:.6g} kg, out {b['gas_mass_out_kg']:.6g} kg, "
          f"imbalance {b['gas_mass_imbalance_rel']:.1e} of the inflow (<= 1e-6)")
    pairs = [q for q in b["drag_vs_gas"] if q[1] >= 0.2]
    check(len(pairs) >= 3, f"{len(pairs)} gas snapshots in the fixed bed above 0.2 m/s (>= 3)")
    for tf, u, drag, gas in pairs:
        check(abs(drag / gas - 1) <= DRAG_TOL, f"t = {tf:.2f} s, U = {u:.3f} m/s: beads' drag + gas acceleration "
              f"{drag:.5f} N vs gas sum eps (-dp/dz) V {gas:.5f} N: {drag / gas - 1:+.2%} (tol {DRAG_TOL:.0%})")

    h0 = s["packed"]["height_m"]
    still = [r for r in rows if r["U_m_s"] <= 0.75 * umf_wy]
    if still:
        worst = max(abs(r["bed_height_m"] / h0 - 1) for r in still)
        check(worst <= 0.02, f"fixed bed: height within {worst:.1%} of the settled {h0 * 1000:.1f} mm (<= 2 %)")
    if fluid:
        hf = sum(r["bed_height_m"] for r in fluid) / len(fluid)
        check(hf / h0 - 1 >= 0.05, f"fluidized: bed height {hf * 1000:.1f} mm, {hf / h0 - 1:+.1%} of the settled (>= +5 %)")
    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
