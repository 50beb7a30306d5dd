#!/usr/bin/python3
"""Drying curves per zone: DIR/zones.png from DIR/zones.csv (the scene's [[zones]] boxes).

Three panels share the time axis, one curve per zone: mean moisture (wet basis) with the spread of
the zone's particles (+-1 std) shaded, mean temperature with its spread, and the zone's drying
rate (evaporation of the particles in the zone per output interval). The number of particles in
each zone is in the legend (at the last output). Usage: zone_curves.py RUN_DIR [--title TEXT]
"""
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure  # noqa: E402

from drying_curves import shade  # noqa: E402


def read_zones(path):
    """{zone: {column: array}} in file order."""
    zones = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            z = zones.setdefault(row["zone"], {})
            for key, value in row.items():
                if key != "zone":
                    z.setdefault(key, []).append(float(value))
    return {name: {k: np.asarray(v) for k, v in cols.items()} for name, cols in zones.items()}


def plot(run_dir, title):
    zones = read_zones(run_dir / "zones.csv")
    fig, (a1, a2, a3) = plt.subplots(3, 1, sharex=True, figsize=(7.5, 9), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (name, z) in enumerate(zones.items()):
        colour = colours[k % len(colours)]
        label = f"{name} ({int(z['particles'][-1])} particles)"
        shade(a1, z["time_s"], z["moisture_wb_mean"], z["moisture_wb_std"], colour, label)
        shade(a2, z["time_s"], z["T_mean_K"], z["T_std_K"], colour, label)
        a3.plot(z["time_s"], z["drying_rate_kg_per_s"] * 1e6, color=colour, label=label)
    a1.set_ylabel("moisture, wet basis [kg/kg]")
    a2.set_ylabel("temperature [K]")
    a3.set_ylabel("drying rate [mg/s]")
    a3.set_xlabel("time [s]")
    for a in (a1, a2, a3):
        a.legend(fontsize=8)
    return figure.save(fig, run_dir, "zones.png", title or f"{run_dir.name}: by zone")


if __name__ == "__main__":
    figure.main(__doc__, plot)
