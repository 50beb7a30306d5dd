#!/usr/bin/python3
"""Drying curves of a run: DIR/drying.png from DIR/summary.csv.

Three panels share the time axis: mean moisture (wet basis) with the particle spread (+-1 std)
shaded, mean particle temperature with its spread and the gas temperature, and the drying rate of
all particles together with the number of particles in each regime. A mean over no particle (an
inflow scene before the first particle enters) is left out rather than drawn at 0, and the spread
stays inside the physical range (moisture in [0, 1), temperature above 0 K). A scene without drying
gets the temperature and particle-count panels only. The drying-rate curve against moisture is
krischer_curve.py's. Usage: drying_curves.py RUN_DIR [--title TEXT] [--scene SCENE.toml]
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure  # noqa: E402

REGIMES = (("n_wet_surface", "tab:blue", "wet surface"), ("n_receding_core", "tab:orange", "receding core"),
           ("n_dry", "0.5", "dry"))


def read_summary(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(data)


def particles(s):
    return s["n_wet_surface"] + s["n_receding_core"] + s["n_dry"]


def mark_periods(ax, s):
    """Shades the falling-rate period (some particle has a dry crust) and the dry period."""
    t = s["time_s"]
    crust = s["n_receding_core"] > 0
    dry = (s["n_dry"] == particles(s)) & (s["n_dry"] > 0)
    for mask, colour, label in ((crust, "tab:orange", "falling rate (crust)"), (dry, "0.8", "all dry")):
        if mask.any():
            ax.axvspan(t[mask][0], t[mask][-1], color=colour, alpha=0.12, label=label)


def moisture_panel(ax, s, n):
    figure.shade(ax, s["time_s"], figure.where_particles(s["moisture_wb_mean"], n), s["moisture_wb_std"], "tab:blue",
                 "mean moisture", low=0.0, high=1.0)
    ax.set_ylabel("moisture, wet basis [kg/kg]")
    mark_periods(ax, s)
    ax.legend(loc="upper right", fontsize=8)


def temperature_panel(ax, s, n, coupled):
    t = s["time_s"]
    figure.shade(ax, t, figure.where_particles(s["T_mean_K"], n), s["T_std_K"], "tab:red", "mean particle T", low=0.0)
    # In a coupled run the gas columns are the gas of the window before each row: none at t = 0.
    gas = slice(1, None) if coupled else slice(None)
    ax.plot(t[gas], figure.where_particles(s["gas_temperature_K"], n)[gas] if coupled else s["gas_temperature_K"][gas],
            color="k", linestyle="--", label="gas T" + (" seen by the particles" if coupled else ""))
    ax.set_ylabel("temperature [K]")
    ax.legend(loc="lower right", fontsize=8)


def regime_counts(ax, s, dried):
    for key, colour, label in REGIMES if dried else ():
        ax.plot(s["time_s"], s[key], color=colour, linestyle=":", label=label)
    ax.plot(s["time_s"], particles(s), color="k", linestyle="-" if not dried else ":", linewidth=0.8,
            label="all particles")
    ax.set_ylabel("particles" + (" in regime" if dried else ""))


def plot(run_dir, title, scene_file=None):
    s = read_summary(run_dir / "summary.csv")
    n = particles(s)
    dried = figure.has_drying(run_dir)
    coupled = figure.scene_mode(run_dir) == "coupled"
    rows = 3 if dried else 2
    fig, axes = plt.subplots(rows, 1, sharex=True, figsize=(7.5, 3 * rows), constrained_layout=True)
    if dried:
        moisture_panel(axes[0], s, n)
    temperature_panel(axes[-2], s, n, coupled)
    last = axes[-1]
    if dried:
        # the water all particles together gave off per second, averaged over the output interval that
        # ends at each row; the first row (the start) has no interval before it
        rate = s["drying_rate_kg_per_s"] * 1e6
        rate[0] = np.nan
        last.plot(s["time_s"], rate, color="tab:green", label="drying rate, all particles")
        last.set_ylabel("drying rate of all particles\ntogether [mg/s]")
        counts = last.twinx()
        regime_counts(counts, s, dried)
        lines, more = last.get_legend_handles_labels(), counts.get_legend_handles_labels()
        last.legend(lines[0] + more[0], lines[1] + more[1], loc="center right", fontsize=8)
    else:
        regime_counts(last, s, dried)
        last.legend(loc="lower right", fontsize=8)
    last.set_xlabel("time [s]")
    return figure.save(fig, run_dir, "drying.png", title, scene_file)


if __name__ == "__main__":
    figure.main(__doc__, plot)
