#!/usr/bin/python3
"""The drying-rate curve (Krischer diagram) of a run: DIR/krischer.png from DIR/particles.h5.

The drying rate -dX/dt of the batch against its moisture content X (dry basis), the curve drying
engineers read first: after the pre-heating it runs flat through the constant-rate period, bends at
the critical moisture and falls towards zero in the falling-rate period; drying proceeds from right
to left. X is the water of the tracked particles over their dry mass, and the rate over each output
interval is the change of X over it (both from the same particles, so one bead, or a batch written
with particle_stride 1, is exact). Thin grey lines: a few single particles, whose own periods the
batch mean blends. The scene's critical moisture ([material] critical_moisture_dry_basis) is marked.

Needs the fixed particles' series (series/moisture_kg, particles/dry_mass_kg: prescribed-gas runs
and coupled runs without DEM) and a drying model; otherwise it draws nothing and says why.
Usage: krischer_curve.py RUN_DIR [--title TEXT] [--scene SCENE.toml]
"""
import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure  # noqa: E402

SINGLE_PARTICLES = 6


class NotDrawn(Exception):
    """Why a run has no drying-rate curve."""


def read_series(path):
    """(t [rows], water [rows, particles] in kg, dry mass [particles] in kg)."""
    try:
        with h5py.File(path, "r") as f:
            if "series/moisture_kg" not in f or "particles/dry_mass_kg" not in f:
                raise NotDrawn(f"{path.name} has no series/moisture_kg with particles/dry_mass_kg (moving particles "
                               f"are written as snapshots, a scene without drying has no moisture)")
            t = np.asarray(f["time_s"][()], dtype=float).reshape(-1)
            water = np.asarray(f["series/moisture_kg"][()], dtype=float)
            dry = np.asarray(f["particles/dry_mass_kg"][()], dtype=float)
    except OSError as e:
        raise NotDrawn(f"{path.name} does not read: {e}") from e
    rows = min(len(t), water.shape[0])
    return t[:rows], water[:rows], dry


def rate_curve(t, water, dry):
    """(X at the middle of each output interval, -dX/dt over it), X = water / dry mass of the particles
    that exist at both ends of the interval (kg/kg, 1/s)."""
    x_mid, rate = [], []
    for k in range(1, len(t)):
        both = np.isfinite(water[k - 1]) & np.isfinite(water[k]) & (dry > 0)
        dt = t[k] - t[k - 1]
        if not both.any() or dt <= 0:
            continue
        solid = dry[both].sum()
        before, after = water[k - 1, both].sum() / solid, water[k, both].sum() / solid
        x_mid.append(0.5 * (before + after))
        rate.append((before - after) / dt)
    return np.asarray(x_mid), np.asarray(rate)


def plot(run_dir, title, scene_file=None):
    if not figure.has_drying(run_dir):
        raise NotDrawn("the scene has no drying model")
    t, water, dry = read_series(run_dir / "particles.h5")
    x, rate = rate_curve(t, water, dry)
    if len(x) < 2:
        raise NotDrawn("fewer than three output times")
    fig, ax = plt.subplots(figsize=(7.5, 5.5), constrained_layout=True)
    columns = np.unique(np.linspace(0, water.shape[1] - 1, min(SINGLE_PARTICLES, water.shape[1])).astype(int))
    if water.shape[1] > 1:
        for n, c in enumerate(columns):
            xi, ri = rate_curve(t, water[:, [c]], dry[[c]])
            ax.plot(xi, ri * 1e3, color="0.6", linewidth=0.7,
                    label=f"single particles ({len(columns)} of {water.shape[1]})" if n == 0 else None)
    ax.plot(x, rate * 1e3, color="tab:green", marker=".", markersize=3,
            label="batch" if water.shape[1] > 1 else "particle")
    critical = figure.scene(run_dir).get("material", {}).get("critical_moisture_dry_basis")
    if isinstance(critical, (int, float)) and critical > 0:
        ax.axvline(critical, color="tab:orange", linestyle="--", linewidth=1,
                   label=f"critical moisture {critical:g} kg/kg (scene)")
    ax.set_xlabel("moisture content X, dry basis [kg water / kg dry solid]   (drying runs from right to left)")
    ax.set_ylabel("drying rate -dX/dt [g water / (kg dry solid s)]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=min(0.0, float(np.nanmin(rate * 1e3))))
    ax.legend(fontsize=8)
    return figure.save(fig, run_dir, "krischer.png", title, scene_file, "drying rate against moisture")


if __name__ == "__main__":
    try:
        figure.main(__doc__, plot)
    except NotDrawn as e:
        print(f"krischer.png not drawn: {e}")
