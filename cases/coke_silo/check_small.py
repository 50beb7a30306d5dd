#!/usr/bin/python3
"""Physical oracles on a finished coke_silo run (ctest coke_silo.small; README.md):

    /usr/bin/python3 cases/coke_silo/check_small.py OUT_DIR

1. the books close: water the particles lost (their holdings, ledger.csv) equals the vapour the gas
   gained (stored now + out of the outlet, the fluid's balance.csv) to 1e-6 relative, and the
   particle run's own energy and water residuals stay below 1e-8 of the heat exchanged;
2. the bed's drying rate has the seed's three periods (Figure 12c): it starts below 60 % of its
   peak (pre-heating), stays within 10 % of the peak for at least 10 % of the run (constant rate),
   and ends below 85 % of the peak (falling rate); the mean moisture never rises;
3. the dead zone (seed Figure 14a): the bottom zone loses less than half the relative moisture the
   middle zone (the inlets' zone) loses;
4. the gas leaving the outlet is never hotter than the inlet gas (413 K) and never colder than the
   adiabatic-saturation temperature of the initial gas (the particles and gas start at 300 K, dry;
   evaporation cannot cool the gas below it: 282.3 K for dry air at 300 K, 1 atm, from IAPWS-95 via
   python3-iapws: see adiabatic_saturation_K below).
Exit status 1 with one line per failed oracle.
"""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from analyze import analyze, read_csv, column  # noqa: E402

T_INLET_K = 413.0
T_INITIAL_K = 300.0


def adiabatic_saturation_K(T_dry_K, p_Pa=101325.0):
    """Temperature at which dry air at T_dry, cooled by evaporating water, saturates (psychrometric
    energy balance cp_a (T - Ts) = Y_s(Ts) h_fg(Ts), with p_sat and h_fg from IAPWS-95)."""
    from iapws import IAPWS95
    cp_air = 1006.0
    lo, hi = 250.0, T_dry_K
    for _ in range(60):
        Ts = 0.5 * (lo + hi)
        liq = IAPWS95(T=Ts, x=0)
        vap = IAPWS95(T=Ts, x=1)
        psat = liq.P * 1e6
        Ys = 0.622 * psat / (p_Pa - 0.378 * psat)  # kg vapour per kg humid gas
        hfg = (vap.h - liq.h) * 1e3
        f = cp_air * (T_dry_K - Ts) * (1 - Ys) - Ys * hfg
        if f > 0:
            lo = Ts
        else:
            hi = Ts
    return 0.5 * (lo + hi)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    res, (t, X, T, rate) = analyze(out)
    failures = []

    # 1. books
    if not res["water_relative_mismatch"] < 1e-6:
        failures.append(f"water: particles lost {res['water_lost_by_particles_kg']:.9g} kg but the gas gained "
                        f"{res['water_gained_by_gas_kg']:.9g} kg")
    led = read_csv(out / "ledger.csv")
    scale = max(abs(column(led, "heat_from_gas_J")[-1]), 1.0)
    for key in ("energy_residual_J",):
        if abs(column(led, key)[-1]) > 1e-8 * scale:
            failures.append(f"ledger {key} = {column(led, key)[-1]:.3e} J, above 1e-8 of {scale:.3e} J")
    wscale = max(abs(column(led, "water_lost_kg")[-1]), 1e-12)
    if abs(column(led, "water_residual_kg")[-1]) > 1e-8 * wscale:
        failures.append(f"ledger water_residual_kg = {column(led, 'water_residual_kg')[-1]:.3e} kg")
    if not res["water_lost_by_particles_kg"] > 0:
        failures.append("the particles did not dry")

    # 2. periods
    peak = res["rate_peak_kg_per_s"]
    if not res["rate_first_kg_per_s"] < 0.6 * peak:
        failures.append(f"no pre-heating: the first drying rate {res['rate_first_kg_per_s']:.4g} kg/s is not below 60 % "
                        f"of the peak {peak:.4g} kg/s")
    t1, t2 = res["preheat_end_s"], res["constant_end_s"]
    if t1 is None or t2 is None or not (t2 - t1) >= 0.1 * res["end_time_s"]:
        failures.append(f"no constant-rate period of at least 10 % of the run: within 10 % of the peak from {t1} to {t2} s")
    if not res["rate_end_kg_per_s"] < 0.85 * peak:
        failures.append(f"no falling-rate period: the last rate {res['rate_end_kg_per_s']:.4g} kg/s is not below 85 % of "
                        f"the peak {peak:.4g} kg/s")
    if np.any(np.diff(X) > 1e-12):
        failures.append("the mean moisture rose at some output time")

    # 3. dead zone
    z = res["zones"]
    if "bottom" not in z or "middle" not in z:
        failures.append(f"zones bottom and middle expected, found {sorted(z)}")
    elif not z["bottom"]["moisture_drop_pct"] < 0.5 * z["middle"]["moisture_drop_pct"]:
        failures.append(f"no dead zone: the bottom lost {z['bottom']['moisture_drop_pct']:.1f} % of its moisture, the "
                        f"middle {z['middle']['moisture_drop_pct']:.1f} %")

    # 4. outlet temperature
    T_low = adiabatic_saturation_K(T_INITIAL_K)
    lo, hi = res["gas_outlet_T_min_K"], res["gas_outlet_T_max_K"]
    if lo is None:
        failures.append("no gas left through the outlet")
    else:
        if not hi <= T_INLET_K + 1e-6:
            failures.append(f"gas outlet temperature {hi:.3f} K above the inlet's {T_INLET_K} K")
        if not lo >= T_low:
            failures.append(f"gas outlet temperature {lo:.3f} K below the adiabatic-saturation temperature {T_low:.2f} K")

    print(f"coke_silo check of {out}: water {res['water_lost_by_particles_kg']:.6g} kg lost / "
          f"{res['water_gained_by_gas_kg']:.6g} kg gained; rate first/peak/end {res['rate_first_kg_per_s']:.4g}/"
          f"{peak:.4g}/{res['rate_end_kg_per_s']:.4g} kg/s, plateau {t1}-{t2} s; zone drops "
          + ", ".join(f"{k} {v['moisture_drop_pct']:.1f} %" for k, v in z.items())
          + f"; outlet {lo:.2f}..{hi:.2f} K (bounds {T_low:.2f}..{T_INLET_K} K)")
    for f in failures:
        print("FAILED:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
