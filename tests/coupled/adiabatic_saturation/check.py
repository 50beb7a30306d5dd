#!/usr/bin/python3
"""The psychrometric oracle of a coupled run: hot dry air through a shallow bed of wet particles
leaves on the adiabatic-saturation line of the inlet air (scene.toml here).

Oracle (first law for the steady stream, independent of kiln): per kilogram of dry air entering at
T_in with no vapour, while the wet particles hold a steady temperature T_p, everything the gas gives
up goes into evaporating water that leaves as vapour,

    c_p (T_in - T_out) = omega_out (h_v(T_out) - h_l(T_p)),   omega = Y / (1 - Y),

with the enthalpies of saturated vapour and liquid water from IAPWS-95 (Wagner & Pruss 2002, Debian
python3-iapws) and c_p the scene's gas heat capacity (1010 J/(kg K)). The line ends at the
adiabatic-saturation temperature (298.97 K for dry air of 350 K at 101325 Pa, where omega is the
saturated value); the bed here stops the gas part-way along it. A gas that took the evaporated water's
latent heat back as sensible heat (its energy equation adding the whole vapour enthalpy to its
temperature) would leave the bed barely cooler than it came, far off the line.

Tolerance 1.5 % of the heat: the model's gas carries its vapour with the gas's c_p (1010 instead of
~1870 J/(kg K): omega (1870 - 1010) (T_out - T_p) = 0.5 % here), a little vapour diffuses back out
through the inlet (0.3 %), and the particles are steady only to the drift the check also bounds (a
run started 3.5 K above the wet-bulb temperature was still 3 % off after 150 s: their cooling gave heat).

Usage: check.py BUILD_DIR WORK_DIR
"""
import pathlib
import sys

import numpy as np
from iapws import IAPWS95

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import harness  # noqa: E402

SCENE = pathlib.Path(__file__).resolve().parent / "scene.toml"
T_IN, P, CP = 350.0, 101325.0, 1010.0
M_AIR, M_W = 0.0289647, 0.018015268


def saturated_mass_fraction(T):
    x = IAPWS95(T=T, x=0).P * 1e6 / P
    return x * M_W / (x * M_W + (1 - x) * M_AIR)


def latent_heat(T):
    return (IAPWS95(T=T, x=1).h - IAPWS95(T=T, x=0).h) * 1e3


def adiabatic_saturation_temperature():
    def excess(T):  # > 0 while the gas could still give up more heat
        Y = saturated_mass_fraction(T)
        return CP * (T_IN - T) - Y / (1 - Y) * latent_heat(T)
    lo, hi = 273.2, T_IN - 1e-6
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def main():
    build, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    out = harness.fresh(work / "adiabatic_saturation")
    code, stderr, wall = harness.run_runner(build, SCENE, out, timeout=300)
    print(stderr[-1500:])
    if code != 0:
        sys.exit(f"the coupled run failed with status {code}")
    probes = np.genfromtxt(out / "probes.csv", delimiter=",", names=True)
    t = probes["time_s"]
    T = probes["p0_T_K"]
    Y = probes["p0_Y"]
    T_as = adiabatic_saturation_temperature()
    last = t >= t[-1] - 20.0
    T_out, Y_out = float(T[-1]), float(Y[-1])
    drift = float(T[last].max() - T[last].min())
    summary = np.genfromtxt(out / "summary.csv", delimiter=",", names=True)
    T_p = float(summary["T_mean_K"][-1])
    gas_heat = CP * (T_IN - T_out)
    carried = Y_out / (1 - Y_out) * (IAPWS95(T=T_out, x=1).h - IAPWS95(T=T_p, x=0).h) * 1e3
    print(f"run {wall:.1f} s; outlet after {t[-1]:.4g} s: T = {T_out:.3f} K, Y = {Y_out:.5f} (saturated at T_out: "
          f"{saturated_mass_fraction(T_out):.5f}); drift over the last 20 s {drift:.4f} K; particles at {T_p:.3f} K")
    print(f"oracle, first law per kg of dry air: the gas gave up c_p (T_in - T_out) = {gas_heat:.0f} J, the vapour "
          f"took omega (h_v - h_l) = {carried:.0f} J ({carried / gas_heat - 1:+.2%}); the line ends at "
          f"{T_as:.3f} K")
    failures = []
    if drift > 0.02:
        failures.append(f"the outlet is not steady: it moved by {drift:.4f} K over the last 20 s")
    if not (T_as + 1.0 < T_out < T_IN - 5.0):
        failures.append(f"the outlet at {T_out:.3f} K is not part-way along the line ({T_as:.2f} to {T_IN} K): "
                        "the check needs a part-saturated gas")
    if abs(carried / gas_heat - 1) > 0.015:
        failures.append(f"the outlet is off the adiabatic-saturation line: the gas gave up {gas_heat:.0f} J/kg, the "
                        f"evaporated water took {carried:.0f} J/kg (1.5 %)")
    if failures:
        sys.exit("\n".join(failures))
    print("ok")


if __name__ == "__main__":
    main()
