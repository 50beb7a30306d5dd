#!/usr/bin/python3
"""Drying curves of a run: DIR/drying.png from DIR/summary.csv.

Three panels share the time axis: mean moisture (wet basis) with the particle spread (+-1 std)
shaded, mean particle temperature with its spread and the gas temperature, and the drying rate
with the number of particles in each regime. Usage: drying_curves.py RUN_DIR [--title TEXT]
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure  # noqa: E402


def read_summary(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(data)


def shade(ax, t, mean, std, colour, label):
    ax.plot(t, mean, color=colour, label=label)
    if np.any(std > 0):
        ax.fill_between(t, mean - std, mean + std, color=colour, alpha=0.25, linewidth=0, label=f"{label} +- 1 std")


def mark_periods(ax, s):
    """Shades the falling-rate period (some particle has a dry crust) and the dry period."""
    t = s["time_s"]
    crust = s["n_receding_core"] > 0
    dry = (s["n_dry"] == s["n_wet_surface"] + s["n_receding_core"] + s["n_dry"]) & (s["n_dry"] > 0)
    for mask, colour, label in ((crust, "tab:orange", "falling rate (crust)"), (dry, "0.8", "all dry")):
        if mask.any():
            ax.axvspan(t[mask][0], t[mask][-1], color=colour, alpha=0.12, label=label)


def plot(run_dir, title):
    s = read_summary(run_dir / "summary.csv")
    t = s["time_s"]
    fig, (a1, a2, a3) = plt.subplots(3, 1, sharex=True, figsize=(7.5, 9), constrained_layout=True)
    shade(a1, t, s["moisture_wb_mean"], s["moisture_wb_std"], "tab:blue", "mean moisture")
    a1.set_ylabel("moisture, wet basis [kg/kg]")
    mark_periods(a1, s)
    a1.legend(loc="upper right", fontsize=8)
    shade(a2, t, s["T_mean_K"], s["T_std_K"], "tab:red", "mean particle T")
    # In a coupled run the gas columns are the gas of the window before each row: none at t = 0.
    gas = slice(1, None) if figure.scene_mode(run_dir) == "coupled" else slice(None)
    a2.plot(t[gas], s["gas_temperature_K"][gas], color="k", linestyle="--", label="gas T")
    a2.set_ylabel("temperature [K]")
    a2.legend(loc="lower right", fontsize=8)
    a3.plot(t, s["drying_rate_kg_per_s"] * 1e6, color="tab:green", label="drying rate")
    a3.set_ylabel("drying rate [mg/s]")
    a3.set_xlabel("time [s]")
    counts = a3.twinx()
    for key, colour in (("n_wet_surface", "tab:blue"), ("n_receding_core", "tab:orange"), ("n_dry", "0.5")):
        counts.plot(t, s[key], color=colour, linestyle=":", label=key[2:].replace("_", " "))
    counts.set_ylabel("particles in regime")
    lines = a3.get_legend_handles_labels()
    more = counts.get_legend_handles_labels()
    a3.legend(lines[0] + more[0], lines[1] + more[1], loc="upper right", fontsize=8)
    return figure.save(fig, run_dir, "drying.png", title)


if __name__ == "__main__":
    figure.main(__doc__, plot)
