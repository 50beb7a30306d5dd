#!/usr/bin/python3
"""Steady-state heat balance along a pneumatic-line run (cases/pneumatic_pipe), section by section.

    line_balance.py RUN_DIR --from T0 [--to T1] [--bins N] [--csv FILE]

Once the line is full, the first law across the pipe from the inlet to a cross-section at x, with
walls that exchange no heat (the scenes' walls do not), is

    m_g c_p,g (T_g0 - T_g(x)) = m_s(x) c_p,s (T_s(x) - T_s0)

with T_g the bulk (mixing-cup) gas temperature and T_s the solids' flux-weighted temperature
sum m u T / sum m u of the pellets in the section. This script takes both sides from the run's
outputs, time-averaged over [T0, T1] (snapshots of particles.h5 and fields.h5): the left side from
the gas inflow (kiln-fluid's balance.csv) and the heat capacity of air from IAPWS (Lemmon et al. 2000, Debian
python3-iapws, not kiln's), the right side from the pellets. Their agreement tests that the line is
steady and that the heat the pellets took is the heat the gas lost, locally; the solids mass flux
m_s(x) = sum m u / dx against the feed rate tests that the line is full. It also prints the
outlet solids flow from ledger.csv (particles removed at the end of the line) over [T0, T1].
"""
import argparse
import csv
import math
import pathlib
import sys

import numpy as np
from iapws.humidAir import Air

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from pipe_profiles import Run  # noqa: E402


def solids_sections(run, t0, t1, edges):
    """Per section, time means of sum m u / dx (kg/s) and sum m u T / sum m u (K)."""
    n = len(edges) - 1
    mu_sum, muT_sum, frames = np.zeros(n), np.zeros(n), 0
    rho = run.scene["material"]["dry_density_kg_per_m3"]
    for g, k, ok in run.binned_snapshots(t0, t1, edges):
        u = g["velocity_m_per_s"][:, run.axis]
        m = rho * math.pi / 6.0 * (2.0 * g["radius_m"][:]) ** 3
        np.add.at(mu_sum, k[ok], (m * u)[ok])
        np.add.at(muT_sum, k[ok], (m * u * g["temperature_K"][:])[ok])
        frames += 1
    if frames == 0:
        sys.exit(f"{run.dir}: no particle snapshot in [{t0}, {t1}] s")
    dx = np.diff(edges)
    return mu_sum / frames / dx, muT_sum / mu_sum, frames


def rate(path, column, t0, t1):
    """Mean rate of a cumulative column of a per-window CSV (ledger.csv, balance.csv) over [t0, t1],
    between the rows nearest to t0 and t1."""
    rows = list(csv.DictReader(open(path)))
    a, b = (min(rows, key=lambda r: abs(float(r["time_s"]) - t)) for t in (t0, t1))
    return (float(b[column]) - float(a[column])) / (float(b["time_s"]) - float(a["time_s"]))


def outlet_flow(run, t0, t1):
    """(kg/s, pellets/s) removed at the end of the line over [t0, t1], from ledger.csv."""
    ledger = run.dir / "ledger.csv"
    return rate(ledger, "outlet_mass_kg", t0, t1), rate(ledger, "outlet_particles", t0, t1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--from", dest="t0", type=float, required=True, help="start of the steady period (s)")
    ap.add_argument("--to", dest="t1", type=float, help="end (default: the end of the run)")
    ap.add_argument("--bins", type=int, default=16)
    ap.add_argument("--csv", help="write the sections here")
    a = ap.parse_args()
    run = Run(a.run)
    t1 = a.t1 if a.t1 is not None else run.end
    edges = np.linspace(0.0, run.length, a.bins + 1)
    x = 0.5 * (edges[1:] + edges[:-1])
    ms, Ts, frames = solids_sections(run, a.t0, t1, edges)
    s, Tg_cells = run.gas_profile(a.t0, t1)
    Tg = np.interp(x, s, Tg_cells)

    ins = run.scene["insertion"][0]
    feed, Ts0 = ins["mass_rate_kg_per_s"], ins["temperature_K"]
    cps = run.scene["material"]["solid_heat_capacity_J_per_kgK"]
    inlet = run.scene["fluid"]["boundaries"]["x_min"]
    Tg0 = inlet["temperature_K"]
    gas_kg_s = gas_inflow(run, a.t0, t1)
    cpg = Air(T=0.5 * (Tg0 + float(np.nanmin(Tg))), P=0.101325).cp * 1e3
    gas_loss = gas_kg_s * cpg * (Tg0 - Tg)
    solids_gain = ms * cps * (Ts - Ts0)
    out_kg_s, out_n = outlet_flow(run, a.t0, t1)
    print(f"{run.dir}: {frames} snapshots in [{a.t0:g}, {t1:g}] s; gas {gas_kg_s:.5f} kg/s at {Tg0:g} K, "
          f"c_p {cpg:.1f} J/(kg K) (IAPWS); feed {feed:.5f} kg/s at {Ts0:g} K")
    print(f"outlet: {out_kg_s:.5f} kg/s of pellets ({out_n:.0f} per s), {out_kg_s / feed:.3f} of the feed")
    print(" x (m)  solids kg/s  /feed   T_solids K  T_gas K   gas lost W  solids gained W  gained/lost")
    rows = []
    for i in range(len(x)):
        ratio = solids_gain[i] / gas_loss[i] if gas_loss[i] > 0 else float("nan")
        rows.append((x[i], ms[i], ms[i] / feed, Ts[i], Tg[i], gas_loss[i], solids_gain[i], ratio))
        print(f"{x[i]:6.3f}  {ms[i]:10.5f}  {ms[i] / feed:6.3f}  {Ts[i]:10.3f}  {Tg[i]:8.3f}  {gas_loss[i]:10.2f}"
              f"  {solids_gain[i]:14.2f}  {ratio:10.3f}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["x_m", "solids_kg_s", "solids_over_feed", "T_solids_flux_K", "T_gas_bulk_K", "gas_heat_lost_W",
                        "solids_heat_gained_W", "gained_over_lost"])
            for r in rows:
                w.writerow([f"{v:.6g}" for v in r])


def gas_inflow(run, t0, t1):
    """Gas mass flow through the inlet (kg/s) over [t0, t1], from kiln-fluid's balance.csv."""
    return rate(run.dir / "balance.csv", "mass_in_kg", t0, t1)


if __name__ == "__main__":
    main()
