#!/usr/bin/python3
"""Drying curves per zone: DIR/zones.png from DIR/zones.csv (the scene's [[zones]] boxes).

Three panels share the time axis, one curve per zone: mean moisture (wet basis) with the spread of
the zone's particles (+-1 std) shaded, mean temperature with its spread, and the zone's drying
rate (what its particles together gave off per second over each output interval). A zone holds no
value while no particle is in it (it is not drawn at 0), and the spread stays in the physical range.
A scene without drying gets the temperature and particle-count panels. The number of particles in
each zone is in the legend (at the last output). Usage: zone_curves.py RUN_DIR [--title TEXT] [--scene SCENE.toml]
"""
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure  # noqa: E402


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


def plot(run_dir, title, scene_file=None):
    zones = read_zones(run_dir / "zones.csv")
    dried = figure.has_drying(run_dir)
    rows = 3 if dried else 2
    fig, axes = plt.subplots(rows, 1, sharex=True, figsize=(7.5, 3 * rows), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (name, z) in enumerate(zones.items()):
        colour = colours[k % len(colours)]
        label = f"{name} ({int(z['particles'][-1])} particles)"
        t, n = z["time_s"], z["particles"]
        if dried:
            figure.shade(axes[0], t, figure.where_particles(z["moisture_wb_mean"], n), z["moisture_wb_std"], colour,
                         label, low=0.0, high=1.0)
            rate = z["drying_rate_kg_per_s"] * 1e6
            rate[0] = np.nan  # the first row (the start) has no interval before it
            axes[2].plot(t, rate, color=colour, label=label)
        figure.shade(axes[1 if dried else 0], t, figure.where_particles(z["T_mean_K"], n), z["T_std_K"], colour, label,
                     low=0.0)
        if not dried:
            axes[1].plot(t, n, color=colour, label=label)
    if dried:
        axes[0].set_ylabel("moisture, wet basis [kg/kg]")
        axes[2].set_ylabel("drying rate of the zone's\nparticles together [mg/s]")
    else:
        axes[1].set_ylabel("particles in the zone")
    axes[1 if dried else 0].set_ylabel("temperature [K]")
    axes[-1].set_xlabel("time [s]")
    for a in axes:
        a.legend(fontsize=8)
    return figure.save(fig, run_dir, "zones.png", title, scene_file, "by zone")


if __name__ == "__main__":
    figure.main(__doc__, plot)
