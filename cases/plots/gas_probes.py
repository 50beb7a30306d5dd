#!/usr/bin/python3
"""Gas at the fluid's probes: DIR/probes.png from DIR/probes.csv (kiln-fluid, one row per step or window).

Two panels share the time axis: gas temperature and water-vapour mass fraction at each probe
(`[[fluid.output.probe]] position_m` in the scene; the labels come from DIR/scene.toml when the
particle side copied it there). Usage: gas_probes.py RUN_DIR [--title TEXT] [--scene SCENE.toml]
"""
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure  # noqa: E402


def probe_positions(run_dir):
    return [p.get("position_m") for p in figure.scene(run_dir).get("fluid", {}).get("output", {}).get("probe", [])]


def plot(run_dir, title, scene_file=None):
    data = np.atleast_1d(np.genfromtxt(run_dir / "probes.csv", delimiter=",", names=True))
    probes = sorted({int(m.group(1)) for name in data.dtype.names if (m := re.match(r"p(\d+)_T_K$", name))})
    where = probe_positions(run_dir)
    t = data["time_s"]
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 6.5), constrained_layout=True)
    for i in probes:
        label = f"probe {i}"
        if i < len(where) and where[i]:
            label += " at (" + ", ".join(f"{1000 * x:.0f}" for x in where[i]) + ") mm"
        a1.plot(t, data[f"p{i}_T_K"], label=label)
        a2.plot(t, data[f"p{i}_Y"] * 1e3, label=label)
    a1.set_ylabel("gas temperature [K]")
    a2.set_ylabel("vapour mass fraction [g/kg]")
    a2.set_xlabel("time [s]")
    for a in (a1, a2):
        a.ticklabel_format(axis="y", useOffset=False)
        a.legend(fontsize=8)
    return figure.save(fig, run_dir, "probes.png", title, scene_file, "gas at the probes")


if __name__ == "__main__":
    figure.main(__doc__, plot)
