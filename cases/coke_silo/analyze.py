#!/usr/bin/python3
"""Drying periods, zone differences and gas outlet temperature of a coke_silo run folder.

    /usr/bin/python3 cases/coke_silo/analyze.py OUT_DIR [--json]

Reads the run's own outputs (summary.csv, zones.csv, ledger.csv from kiln-particles, balance.csv
from kiln-fluid) and prints what README.md compares with the seed (zhou-2025-coke-silo-cfd-dem.txt):

- periods of the bed's drying rate (seed Figure 12c): pre-heating while the rate rises to 90 % of
  its peak, constant rate while it stays within 10 % of the peak, falling rate after it drops below;
- mean moisture (wet basis) and temperature at the end, and per zone the relative moisture drop
  (seed Figure 14a: zone 1 bottom -17 %, zone 2 middle -87 %, zone 3 top -43 % at 240 s);
- the gas outlet temperature per window from the fluid's energy and mass outflow;
- the water books across both processes: water the particles lost (from their holdings) against
  vapour in the gas plus vapour out of the outlet (fluid books).
"""
import csv
import json
import pathlib
import sys
import tomllib

import numpy as np

T_REF = 298.15  # K, the fluid's enthalpy reference (docs/fluid.md)


def read_csv(path):
    with open(path, encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return rows


def column(rows, key):
    return np.array([float(r[key]) for r in rows])


def scheme(out):
    """The coupling scheme of the run (the scene as run, scene.toml in the run folder)."""
    with open(pathlib.Path(out) / "scene.toml", "rb") as f:
        return tomllib.load(f).get("coupling", {}).get("scheme", "serial")


def initial_water_kg(out):
    """Water the particles hold at t = 0, from the scene (monodisperse particles): count x dry mass x X_db."""
    with open(pathlib.Path(out) / "scene.toml", "rb") as f:
        sc = tomllib.load(f)
    p = sc["particles"]
    dry = sc["material"]["dry_density_kg_per_m3"] * np.pi / 6 * p["diameter_m"] ** 3
    X_db = p["moisture_dry_basis"] if "moisture_dry_basis" in p else p["moisture_wet_basis"] / (1 - p["moisture_wet_basis"])
    return p["count"] * dry * X_db


def periods(t, rate, plateau=0.9):
    """(t_end_preheat, t_end_constant, peak) of a drying-rate curve; None where a period is missing."""
    if len(rate) < 3 or np.max(rate) <= 0:
        return None, None, 0.0
    peak = float(np.max(rate))
    k_peak = int(np.argmax(rate))
    above = rate >= plateau * peak
    k1 = int(np.argmax(above))  # first sample within the plateau band
    k2 = k_peak
    while k2 + 1 < len(rate) and above[k2 + 1]:
        k2 += 1
    t1 = float(t[k1]) if k1 > 0 else None
    t2 = float(t[k2]) if k2 + 1 < len(rate) else None
    return t1, t2, peak


def smooth(y, n=3):
    if n <= 1 or len(y) < n:
        return y
    k = np.ones(n) / n
    pad = np.concatenate([np.full(n // 2, y[0]), y, np.full(n // 2, y[-1])])
    return np.convolve(pad, k, mode="valid")[: len(y)]


def analyze(out):
    out = pathlib.Path(out)
    s = read_csv(out / "summary.csv")
    t = column(s, "time_s")
    X = column(s, "moisture_wb_mean")
    T = column(s, "T_mean_K")
    rate = column(s, "drying_rate_kg_per_s")
    # the first row (t = 0) has no rate yet
    tr, rr = t[1:], smooth(rate[1:])
    t1, t2, peak = periods(tr, rr)
    res = {
        "end_time_s": float(t[-1]),
        "moisture_wb_start": float(X[0]),
        "moisture_wb_end": float(X[-1]),
        "T_mean_end_K": float(T[-1]),
        "T_std_end_K": float(column(s, "T_std_K")[-1]),
        "moisture_wb_std_end": float(column(s, "moisture_wb_std")[-1]),
        "rate_peak_kg_per_s": peak,
        "rate_first_kg_per_s": float(rr[0]),
        "rate_end_kg_per_s": float(rr[-1]),
        "preheat_end_s": t1,
        "constant_end_s": t2,
    }
    # zones
    zones = {}
    for r in read_csv(out / "zones.csv"):
        zones.setdefault(r["zone"], []).append(r)
    res["zones"] = {}
    for name, rows in zones.items():
        x = column(rows, "moisture_wb_mean")
        tz = column(rows, "T_mean_K")
        res["zones"][name] = {
            "particles": int(float(rows[-1]["particles"])),
            "moisture_wb_end": float(x[-1]),
            "moisture_drop_pct": float(100.0 * (x[0] - x[-1]) / x[0]) if x[0] > 0 else 0.0,
            "T_mean_end_K": float(tz[-1]),
        }
    # gas outlet temperature per window from the fluid's outflow (constant c_p of the scene's gas)
    b = read_csv(out / "balance.csv")
    m_out = column(b, "mass_out_kg")
    e_out = column(b, "energy_out_J")
    tb = column(b, "time_s")
    cp = 1006.0
    dm, de = np.diff(m_out), np.diff(e_out)
    ok = dm > 0
    T_out = T_REF + de[ok] / (dm[ok] * cp)
    res["gas_outlet_T_min_K"] = float(T_out.min()) if ok.any() else None
    res["gas_outlet_T_max_K"] = float(T_out.max()) if ok.any() else None
    res["gas_outlet_T_end_K"] = float(T_out[-1]) if ok.any() else None
    res["gas_mass_in_kg_per_s"] = float((column(b, "mass_in_kg")[-1]) / tb[-1])
    # water across both processes: lost by particles = vapour now in the gas + vapour out of the outlet
    # (parallel scheme: the fluid receives a window's sources with the next window, so it never gets
    # the last window's; compare with the particles' holdings one window before the end)
    led = read_csv(out / "ledger.csv")
    w_particles = column(led, "particle_water_kg")
    last = -2 if scheme(out) == "parallel" and len(led) > 2 else -1
    lost = float(initial_water_kg(out) - w_particles[last])
    vap_stored = column(b, "vapour_stored_kg")
    gas_gain = float(vap_stored[-1] - vap_stored[0] + column(b, "vapour_out_kg")[-1] - column(b, "vapour_in_kg")[-1])
    res["water_lost_by_particles_kg"] = lost
    res["water_gained_by_gas_kg"] = gas_gain
    res["water_relative_mismatch"] = abs(lost - gas_gain) / max(abs(lost), 1e-300)
    return res, (t, X, T, rate)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    res, _ = analyze(sys.argv[1])
    if "--json" in sys.argv:
        print(json.dumps(res, indent=1))
        return
    f = lambda v, fmt="{:.4g}": "-" if v is None else fmt.format(v)
    print(f"mean moisture (wb) {res['moisture_wb_start']:.4f} -> {res['moisture_wb_end']:.4f} in {res['end_time_s']:.4g} s; "
          f"T_mean {res['T_mean_end_K']:.1f} K (std {res['T_std_end_K']:.1f} K)")
    print(f"drying rate: first {res['rate_first_kg_per_s']:.4g}, peak {res['rate_peak_kg_per_s']:.4g}, end "
          f"{res['rate_end_kg_per_s']:.4g} kg/s; pre-heating to {f(res['preheat_end_s'])} s, constant rate to "
          f"{f(res['constant_end_s'])} s, falling rate after")
    for name, z in res["zones"].items():
        print(f"zone {name:7s}: {z['particles']:6d} particles, moisture {z['moisture_wb_end']:.4f} "
              f"(-{z['moisture_drop_pct']:.1f} %), T {z['T_mean_end_K']:.1f} K")
    print(f"gas outlet T {f(res['gas_outlet_T_min_K'], '{:.1f}')}..{f(res['gas_outlet_T_max_K'], '{:.1f}')} K "
          f"(end {f(res['gas_outlet_T_end_K'], '{:.1f}')} K); gas in {res['gas_mass_in_kg_per_s']:.3f} kg/s")
    print(f"water: particles lost {res['water_lost_by_particles_kg']:.6g} kg, gas gained "
          f"{res['water_gained_by_gas_kg']:.6g} kg (relative mismatch {res['water_relative_mismatch']:.2e})")


if __name__ == "__main__":
    main()
