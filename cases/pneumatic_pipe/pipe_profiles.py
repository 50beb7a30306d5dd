#!/usr/bin/python3
"""Axial temperature profiles of pneumatic-line runs (cases/pneumatic_pipe).

    pipe_profiles.py RUN_DIR [RUN_DIR ...] [--from T0] [--to T1] [--bins N] [--png FILE] [--oracle]

For each run folder (from kiln_run.py; the scene as run is RUN_DIR/scene.toml):
  - particles: every snapshot of particles.h5 between T0 and T1 (default: the second half of the run),
    binned along the pipe axis: mean temperature and axial velocity per bin;
  - gas: the bulk (mixing-cup, sum eps rho u T / sum eps rho u over the cross-section) temperature
    of kiln-fluid's fields.h5 over the fluid cells, or the cells of plug_flow.py's axial_profiles.csv,
    averaged over the same times;
writes RUN_DIR/profiles.csv (x_m, T_particle_K, particle_samples, u_particle_m_s, T_gas_K) and draws one
PNG with the profiles of all runs (and the oracle of oracle.py for plug-flow runs with --oracle) and
their time history (mean particle temperature in the first and last zones, outlet gas temperature).
"""
import argparse
import csv
import pathlib
import sys
import tomllib

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import oracle  # noqa: E402


class Run:
    def __init__(self, folder):
        self.dir = pathlib.Path(folder)
        with open(self.dir / "scene.toml", "rb") as f:
            self.scene = tomllib.load(f)
        self.end = self.scene["run"]["end_time_s"]
        fluid = self.scene.get("coupling", {}).get("fluid", "kiln-fluid")
        self.plug = fluid != "kiln-fluid"
        if self.plug:
            pf = self.scene["fluid"]["plug_flow"]
            self.axis = "xyz".index(pf["axis"][-1])
            self.origin = pf.get("inlet_centre_m", [0, 0, 0])[self.axis]
            self.length = pf["length_m"]
        else:
            grid = self.scene["fluid"]["grid"]
            self.axis = int(np.argmax(grid["size_m"]))  # the pipe runs along the longest side
            self.origin = grid.get("origin_m", [0, 0, 0])[self.axis]
            self.length = grid["size_m"][self.axis]
        self.diameter = self.scene["insertion"][0]["diameter_m"]
        self.label = f"{self.diameter * 1e3:g} mm, {'plug flow' if self.plug else 'kiln-fluid'}"

    # ---- particles ------------------------------------------------------------------------------
    def binned_snapshots(self, t0, t1, edges):
        """Each snapshot of particles.h5 in [t0, t1] with particles: (group, bin of each particle
        along the axis, mask of those inside the bins)."""
        with h5py.File(self.dir / "particles.h5", "r") as f:
            for g in f["snapshots"].values():
                if not (t0 - 1e-9 <= g.attrs["time_s"] <= t1 + 1e-9) or g["position_m"].shape[0] == 0:
                    continue
                k = np.digitize(g["position_m"][:, self.axis] - self.origin, edges) - 1
                yield g, k, (k >= 0) & (k < len(edges) - 1)

    def particle_profile(self, t0, t1, edges):
        n = len(edges) - 1
        T_sum, u_sum, count, frames = np.zeros(n), np.zeros(n), np.zeros(n), 0
        for g, k, ok in self.binned_snapshots(t0, t1, edges):
            np.add.at(T_sum, k[ok], g["temperature_K"][:][ok])
            np.add.at(u_sum, k[ok], g["velocity_m_per_s"][:, self.axis][ok])
            np.add.at(count, k[ok], 1)
            frames += 1
        with np.errstate(invalid="ignore", divide="ignore"):
            return T_sum / count, u_sum / count, count, frames

    # ---- gas ------------------------------------------------------------------------------------
    def gas_profile(self, t0, t1):
        """(axial positions of the cell centres from the inlet, time-mean bulk gas temperature)."""
        if self.plug:
            rows = list(csv.DictReader(open(self.dir / "axial_profiles.csv")))
            rows = [r for r in rows if t0 - 1e-9 <= float(r["time_s"]) <= t1 + 1e-9]
            s = np.array(sorted({float(r["s_m"]) for r in rows}))
            T = np.zeros(len(s))
            for r in rows:
                T[np.searchsorted(s, float(r["s_m"]))] += float(r["T_K"])
            return s, T / (len(rows) / len(s))
        with h5py.File(self.dir / "fields.h5", "r") as f:
            solid = f["grid/solid"][:].astype(bool)
            spacing = f["grid/spacing_m"][:]
            counts = f["grid/counts"][:]
            acc, frames = None, 0
            for name, g in f.items():
                if not name.startswith("step_") or not (t0 - 1e-9 <= g.attrs["time_s"] <= t1 + 1e-9):
                    continue
                T = g["gas_temperature"][:]
                w = g["gas_volume_fraction"][:] * g["gas_velocity"][..., self.axis]
                if "gas_density" in g:
                    w = w * g["gas_density"][:]
                w = np.where(solid.reshape(T.shape), 0.0, w)
                other = tuple(a for a in (0, 1, 2) if a != 2 - self.axis)  # arrays are [z, y, x]
                bulk = (w * T).sum(axis=other) / w.sum(axis=other)
                acc = bulk if acc is None else acc + bulk
                frames += 1
        s = (np.arange(counts[self.axis]) + 0.5) * spacing[self.axis]
        return s, acc / frames

    def history(self):
        """(time, mean particle T of the first zone, of the last zone, outlet gas T)."""
        zones = {}
        for r in csv.DictReader(open(self.dir / "zones.csv")):
            zones.setdefault(r["zone"], []).append((float(r["time_s"]), float(r["T_mean_K"]) if int(r["particles"]) else np.nan))
        names = list(zones)
        first, last = (np.array(zones[n]) for n in (names[0], names[-1]))
        if self.plug:
            rows = list(csv.DictReader(open(self.dir / "axial_profiles.csv")))
            n = max(int(r["cell"]) for r in rows) + 1
            out = np.array([(float(r["time_s"]), float(r["T_K"])) for r in rows if int(r["cell"]) == n - 1])
        else:
            out = []
            with h5py.File(self.dir / "fields.h5", "r") as f:
                for name, g in f.items():
                    if name.startswith("step_"):
                        out.append((g.attrs["time_s"], self._bulk_last(f, g)))
            out = np.array(sorted(out))
        return names[0], first, names[-1], last, out

    def _bulk_last(self, f, g):
        solid = f["grid/solid"][:].astype(bool)
        T = g["gas_temperature"][:]
        w = g["gas_volume_fraction"][:] * g["gas_velocity"][..., self.axis]
        w = np.where(solid.reshape(T.shape), 0.0, w)
        sl = [slice(None)] * 3
        sl[2 - self.axis] = -1
        return float((w[tuple(sl)] * T[tuple(sl)]).sum() / w[tuple(sl)].sum())


def profiles(run, t0, t1, bins):
    edges = np.linspace(0.0, run.length, bins + 1)
    x = 0.5 * (edges[1:] + edges[:-1])
    Tp, up, count, frames = run.particle_profile(t0, t1, edges)
    s, Tg = run.gas_profile(t0, t1)
    Tg_at = np.interp(x, s, Tg)
    with open(run.dir / "profiles.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x_m", "T_particle_K", "particle_samples", "u_particle_m_s", "T_gas_K"])
        for row in zip(x, Tp, count, up, Tg_at):
            w.writerow([f"{row[0]:.6g}", f"{row[1]:.6f}", int(row[2]), f"{row[3]:.5g}", f"{row[4]:.6f}"])
    return x, Tp, count, up, s, Tg, frames


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--from", dest="t0", type=float, help="start of the averaging (default: half the run)")
    ap.add_argument("--to", dest="t1", type=float, help="end of the averaging (default: the end)")
    ap.add_argument("--bins", type=int, default=20)
    ap.add_argument("--png", default=None, help="plot file (default: profiles.png in the first run folder)")
    ap.add_argument("--oracle", action="store_true", help="draw the two-stream plug-flow oracle (oracle.py) of each run")
    a = ap.parse_args()
    fig, (ax, axh) = plt.subplots(1, 2, figsize=(13, 5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, folder in enumerate(a.runs):
        run = Run(folder)
        t0 = a.t0 if a.t0 is not None else 0.5 * run.end
        t1 = a.t1 if a.t1 is not None else run.end
        x, Tp, count, up, s, Tg, frames = profiles(run, t0, t1, a.bins)
        c = colours[i % len(colours)]
        ax.plot(x, Tp, "o-", color=c, ms=3, label=f"particles {run.label}")
        ax.plot(s, Tg, "-", color=c, lw=2, alpha=0.6, label=f"gas {run.label}")
        print(f"{folder}: {frames} snapshots in [{t0:g}, {t1:g}] s; particle T {Tp[0]:.3f} -> {Tp[-1]:.3f} K, "
              f"gas T {Tg[0]:.3f} -> {Tg[-1]:.3f} K; mean axial particle speed {np.nanmean(up):.3g} m/s")
        if a.oracle:
            line = oracle.line_from_scene(run.scene) if run.plug else None
            if line is not None:
                prof = oracle.solve(line, run.length)
                ax.plot(prof["x_m"], prof["T_p"], "--", color="k", lw=1)
                ax.plot(prof["x_m"], prof["T_g"], ":", color="k", lw=1)
        z0, first, z1, last, out = run.history()
        axh.plot(first[:, 0], first[:, 1], "-", color=c, label=f"particles in {z0}, {run.label}")
        axh.plot(last[:, 0], last[:, 1], "--", color=c, label=f"particles in {z1}")
        axh.plot(out[:, 0], out[:, 1], ":", color=c, label="gas at the outlet")
    if a.oracle:
        ax.plot([], [], "--", color="k", lw=1, label="oracle: particles (two-stream plug flow)")
        ax.plot([], [], ":", color="k", lw=1, label="oracle: gas")
    ax.set_xlabel("axial distance from the gas inlet (m)")
    ax.set_ylabel("temperature (K)")
    ax.set_title("steady profiles (time mean)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    axh.set_xlabel("time (s)")
    axh.set_ylabel("temperature (K)")
    axh.set_title("time history")
    axh.legend(fontsize=7)
    axh.grid(alpha=0.3)
    fig.tight_layout()
    png = pathlib.Path(a.png) if a.png else pathlib.Path(a.runs[0]) / "profiles.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
