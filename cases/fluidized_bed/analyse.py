#!/usr/bin/python3
"""Pressure drop against superficial velocity of a fluidized_bed run, with its oracles.

    /usr/bin/python3 cases/fluidized_bed/analyse.py SCENE.toml RUN_DIR [--plot PNG] [--csv CSV]

Reads the scene (geometry, beads, gas, inlet schedule, probe heights: the first four distinct
heights of [[fluid.output.probe]] in scene order are the plenum, the lower and upper in-bed taps and
the freeboard; probes at one height are averaged), the fluid's probes.csv
(pressure per coupling window) and balance.csv, the particles' particles.h5 snapshots and
ledger.csv. Everything it compares with is computed here from the scene's inputs alone:

- U(t): the inlet schedule of the scene, interpolated here (the inlet face lies in a gas-only
  plenum below the distributor, so the interstitial inlet velocity is the superficial velocity);
- Ergun (1952): dP/L = 150 mu U (1-e)^2 / (e^3 d^2) + 1.75 rho U^2 (1-e) / (e^3 d), at the voidage
  e measured from the bead positions (exact sphere-slab volumes) between the two in-bed taps;
- weight per area: N m_p g (1 - rho_g / rho_p) / A (bead weight less buoyancy);
- U_mf estimates: Wen & Yu (1966) Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, and Ergun at the
  measured packed-bed voidage equated to the weight per area.
The pressures are the gas_pressure of the probe cells (absolute, hydrostatic gas column included);
the gas column rho_g g dz between two taps is subtracted, so dP is what the beads cause.
"""
import argparse
import csv
import json
import math
import pathlib
import sys
import tomllib

import h5py
import numpy as np


FLUIDIZED = 1.5  # bins above this multiple of U_mf (Wen-Yu) count as fluidized


def load_scene(path):
    with open(path, "rb") as f:
        s = tomllib.load(f)
    fl = s["fluid"]
    ins = s["insertion"][0]
    box = next(w for w in s["walls"] if w["type"] == "box")
    inlet = fl["boundaries"]["z_min"]
    g = -fl["gravity_m_s2"][2]
    return {
        "d": float(ins["diameter_m"]),
        "count": int(ins["count"]),
        "rho_p": float(s["material"]["dry_density_kg_per_m3"]),
        "rho_g": float(fl["gas"]["density_kg_m3"]),
        "mu": float(fl["gas"]["viscosity_Pa_s"]),
        "g": g,
        "floor": float(box["min_m"][2]),
        "height": float(fl["grid"]["size_m"][2]),
        "area": (box["max_m"][0] - box["min_m"][0]) * (box["max_m"][1] - box["min_m"][1]),
        "schedule_t": np.array(inlet["schedule_time_s"], float),
        "schedule_u": np.array(inlet["schedule_normal_velocity_m_s"], float),
        "probes_z": [p["position_m"][2] for p in fl["output"]["probe"]],
        "window": float(s["run"]["window_s"]),
    }


def g_acc(sc):
    return sc["g"]


def superficial_velocity(sc, t):
    return np.interp(t, sc["schedule_t"], sc["schedule_u"])


def ergun_gradient(sc, U, eps):
    """Ergun (1952) pressure gradient [Pa/m] at superficial velocity U and voidage eps."""
    d, mu, rho = sc["d"], sc["mu"], sc["rho_g"]
    return 150.0 * mu * U * (1 - eps) ** 2 / (eps**3 * d**2) + 1.75 * rho * U**2 * (1 - eps) / (eps**3 * d)


def weight_per_area(sc):
    mp = sc["rho_p"] * math.pi / 6 * sc["d"] ** 3
    return sc["count"] * mp * sc["g"] * (1 - sc["rho_g"] / sc["rho_p"]) / sc["area"]


def umf_wen_yu(sc):
    d, mu, rg, rp, g = sc["d"], sc["mu"], sc["rho_g"], sc["rho_p"], sc["g"]
    ar = rg * (rp - rg) * g * d**3 / mu**2
    re = math.sqrt(33.7**2 + 0.0408 * ar) - 33.7
    return re * mu / (rg * d), ar


def umf_ergun(sc, eps):
    """U at which Ergun over a bed of voidage eps carries the beads' weight less buoyancy."""
    d, mu, rg, rp, g = sc["d"], sc["mu"], sc["rho_g"], sc["rho_p"], sc["g"]
    # weight per bed volume: (1 - eps) (rho_p - rho_g) g = Ergun gradient
    a = 1.75 * rg * (1 - eps) / (eps**3 * d)
    b = 150.0 * mu * (1 - eps) ** 2 / (eps**3 * d**2)
    c = -(1 - eps) * (rp - rg) * g
    return (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)


def slab_volume(z, r, lo, hi):
    """Volume of spheres (centres z, radius r) inside lo <= z <= hi (exact spherical segments)."""
    def below(h):  # volume of a sphere below the plane at height h relative to its centre
        h = np.clip(h, -r, r)
        cap = r + h  # height of the part below the plane
        return math.pi * cap**2 * (3 * r - cap) / 3.0
    return float(np.sum(below(hi - z) - below(lo - z)))


def read_probes(run, sc):
    with open(run / "probes.csv") as f:
        rows = list(csv.reader(f))
    head, data = rows[0], np.array(rows[1:], float)
    t = data[:, 0]
    by_z = {}
    for i, z in enumerate(sc["probes_z"]):
        col = head.index(f"p{i}_p_Pa")
        by_z.setdefault(round(z, 9), []).append(data[:, col])
    return t, {z: np.mean(cols, axis=0) for z, cols in by_z.items()}


def read_snapshots(run):
    out = []
    with h5py.File(run / "particles.h5", "r") as f:
        for name in sorted(f["snapshots"]):
            g = f["snapshots"][name]
            out.append((float(g.attrs["time_s"]), g["position_m"][:, 2].copy(), g["radius_m"][:].copy(),
                        float(np.mean(g["velocity_m_per_s"][:, 2]))))
    return out


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def hold_summary(sc, t, dp_total, snaps, ramp_end, W):
    """The bed held at the final velocity after the ramp: time-mean dP and, since a slugging bed's
    mean momentum need not be the same at both ends of a short hold, dP corrected by the beads' mean
    momentum change, M (v_end - v_start) / (duration A). None without a hold of at least 0.2 s."""
    m = t > ramp_end + 1e-9
    if not m.any() or t[m].max() - ramp_end < 0.2:
        return None
    st = np.array([s[0] for s in snaps])
    inside = (st >= ramp_end - 1e-9) & (st <= t[m].max() + 1e-9)
    if inside.sum() < 2:
        return None
    first, last = int(np.nonzero(inside)[0][0]), int(np.nonzero(inside)[0][-1])
    duration = st[last] - st[first]
    mass = sc["rho_p"] * float(np.sum(4 / 3 * math.pi * snaps[first][2] ** 3))
    inertia = mass * (snaps[last][3] - snaps[first][3]) / (duration * sc["area"])
    window = (t > st[first]) & (t <= st[last])
    mean = float(np.mean(dp_total[window]))
    return {"from_s": float(st[first]), "to_s": float(st[last]), "U_m_s": float(superficial_velocity(sc, st[last])),
            "dP_mean_Pa": mean, "dP_std_Pa": float(np.std(dp_total[window])),
            "bead_momentum_rate_Pa": float(inertia), "dP_less_bead_momentum_rate_Pa": mean - float(inertia),
            "dP_over_weight": mean / W}


def analyse(scene_path, run, bin_width=0.06):
    sc = load_scene(scene_path)
    t, p = read_probes(run, sc)
    zs = list(p)  # probe heights in the order the scene first names them: plenum, bed low, bed high, freeboard
    z_plenum, z_bed_lo, z_bed_hi, z_free = zs[:4]
    rg, g = sc["rho_g"], sc["g"]
    dp_total = p[z_plenum] - p[z_free] - rg * g * (z_free - z_plenum)
    L = z_bed_hi - z_bed_lo
    grad_bed = (p[z_bed_lo] - p[z_bed_hi]) / L - rg * g
    U = superficial_velocity(sc, t)

    snaps = read_snapshots(run)
    st = np.array([s[0] for s in snaps])
    vp = np.array([np.sum(4 / 3 * math.pi * s[2] ** 3) for s in snaps])
    eps_slab = np.array([1 - slab_volume(s[1], s[2], z_bed_lo, z_bed_hi) / (sc["area"] * L) for s in snaps])
    height = np.array([2 * (np.mean(s[1]) - sc["floor"]) for s in snaps])  # uniform bed: mean centre at H/2
    eps_bed = 1 - vp / (sc["area"] * height)

    ramp_start = sc["schedule_t"][np.argmax(sc["schedule_u"] > 0) - 1] if np.any(sc["schedule_u"] > 0) else 0.0
    settled = st <= ramp_start + 1e-9
    ref = int(np.nonzero(settled)[0][-1])  # the settled bed just before the ramp
    packed = {"time_s": st[ref], "height_m": height[ref], "eps_bed": eps_bed[ref], "eps_slab": eps_slab[ref]}

    W = weight_per_area(sc)
    umf_wy, ar = umf_wen_yu(sc)
    umf_e = umf_ergun(sc, packed["eps_slab"])

    # bins of superficial velocity over the ramp (gas rows: every window; beads: every snapshot); a
    # hold at the final velocity after the ramp is summarised on its own (hold_summary)
    rows = []
    ramp_end = float(sc["schedule_t"][-1])
    ramp = (t > ramp_start) & (t <= ramp_end + 1e-9)
    edges = np.arange(0.0, U.max() + bin_width, bin_width)
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = ramp & (U > lo) & (U <= hi)
        if m.sum() < 3:
            continue
        t_lo, t_hi = t[m].min() - sc["window"], t[m].max()
        ms = (st >= t_lo) & (st <= t_hi)
        if not ms.any():
            continue
        u = float(np.mean(U[m]))
        e = float(np.mean(eps_slab[ms]))
        rows.append({
            "U_m_s": u,
            "dP_total_Pa": float(np.mean(dp_total[m])),
            "dP_total_std_Pa": float(np.std(dp_total[m])),
            "dPdz_bed_Pa_m": float(np.mean(grad_bed[m])),
            "eps_between_taps": e,
            "ergun_dPdz_Pa_m": float(ergun_gradient(sc, u, e)),
            "bed_height_m": float(np.mean(height[ms])),
            "eps_bed": float(np.mean(eps_bed[ms])),
            "ergun_dP_packed_Pa": float(ergun_gradient(sc, u, packed["eps_bed"]) * packed["height_m"]),
            "weight_per_area_Pa": W,
        })

    # measured U_mf: the fixed-bed branch (dP below 0.8 W, fitted a U + b U^2) meets the plateau
    # (the mean dP of the bins above FLUIDIZED x U_mf,Wen-Yu)
    ru = np.array([r["U_m_s"] for r in rows])
    rp = np.array([r["dP_total_Pa"] for r in rows])
    # the fixed branch: the bins before the first one at 0.8 W (a slugging bed dips below it later)
    first_high = int(np.argmax(rp >= 0.8 * W)) if np.any(rp >= 0.8 * W) else len(rp)
    fixed = (np.arange(len(rp)) < first_high) & (ru > 0.05)
    plateau = ru > FLUIDIZED * umf_wy
    umf_measured, plateau_dp = float("nan"), float("nan")
    if fixed.sum() >= 3 and plateau.any():
        A = np.vstack([ru[fixed], ru[fixed] ** 2]).T
        a, b = np.linalg.lstsq(A, rp[fixed], rcond=None)[0]
        plateau_dp = float(np.mean(rp[plateau]))
        umf_measured = float((-a + math.sqrt(a * a + 4 * b * plateau_dp)) / (2 * b))

    books = {}
    led = read_csv(run / "ledger.csv")
    books["drag_impulse_z_Ns"] = float(led["drag_impulse_z_Ns"][-1])
    books["momentum_sent_z_Ns"] = float(led["momentum_sent_z_Ns"][-1])
    books["momentum_closure_rel"] = abs(books["drag_impulse_z_Ns"] + books["momentum_sent_z_Ns"]) / max(
        abs(books["drag_impulse_z_Ns"]), 1e-300)
    bal = read_csv(run / "balance.csv")
    mass_in, mass_out = float(bal["mass_in_kg"][-1]), float(bal["mass_out_kg"][-1])
    books["gas_mass_in_kg"] = mass_in
    books["gas_mass_out_kg"] = mass_out
    books["gas_mass_imbalance_rel"] = abs(float(bal["mass_imbalance_kg"][-1])) / max(mass_in, 1e-300)
    # momentum across the bridge: the drag the beads received in the window before each gas snapshot
    # (ledger) against what the gas's own momentum balance says it gave: sum_c eps_c (-dp'/dz)_c V_c
    # plus the rate of change of the gas momentum (model A; p' the pressure less the gas column).
    # Fixed bed only: in the bubbling bed the local gas inertia is not known from these outputs.
    tl = led["time_s"]
    pairs = []
    with h5py.File(run / "fields.h5", "r") as f:
        h = f["grid"]["spacing_m"][:]
        for name in f:
            if not name.startswith("step_"):
                continue
            g = f[name]
            tf = float(g.attrs["time_s"])
            i = int(np.argmin(np.abs(tl - tf)))
            if i == 0 or abs(tl[i] - tf) > 1e-9 or not (ramp_start < tf and superficial_velocity(sc, tf) <= 0.75 * umf_wy):
                continue
            drag = (led["drag_impulse_z_Ns"][i] - led["drag_impulse_z_Ns"][i - 1]) / (tl[i] - tl[i - 1])
            # the ramp also accelerates the gas: d/dt of its momentum rho_g U A H (eps u = U everywhere)
            dudt = (superficial_velocity(sc, tf) - superficial_velocity(sc, tf - 1e-3)) / 1e-3
            drag += rg * dudt * sc["area"] * sc["height"]
            eps = g["gas_volume_fraction"][:]
            dpdz = g["gas_pressure_gradient"][..., 2] + rg * g_acc(sc)
            gas = float(np.sum(eps * (-dpdz)) * h[0] * h[1] * h[2])
            pairs.append((tf, float(superficial_velocity(sc, tf)), drag, gas))
    books["drag_vs_gas"] = pairs
    # the settled bed as the gas sees it: the layer-mean gas fraction of the last field snapshot before the ramp
    with h5py.File(run / "fields.h5", "r") as f:
        snaps_f = sorted((float(f[n].attrs["time_s"]), n) for n in f if n.startswith("step_"))
        name = [n for tf, n in snaps_f if tf <= ramp_start + 1e-9][-1]
        packed["gas_fraction_layers"] = [float(v) for v in f[name]["gas_volume_fraction"][:].mean(axis=(1, 2))]
        packed["layer_height_m"] = float(f["grid"]["spacing_m"][2])
    books["drag_vs_gas_worst_rel"] = max((abs(d / gq - 1) for _, _, d, gq in pairs), default=float("nan"))

    summary = {
        "weight_per_area_Pa": W,
        "archimedes": ar,
        "umf_wen_yu_m_s": umf_wy,
        "umf_ergun_packed_m_s": umf_e,
        "umf_measured_m_s": umf_measured,
        "plateau_dP_Pa": plateau_dp,
        "hold": hold_summary(sc, t, dp_total, snaps, ramp_end, W),
        "packed": packed,
        "taps_m": [z_plenum, z_bed_lo, z_bed_hi, z_free],
        "books": books,
    }
    return sc, rows, summary


def plot(sc, rows, summary, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    u = np.array([r["U_m_s"] for r in rows])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    W = summary["weight_per_area_Pa"]
    uu = np.linspace(0, u.max() * 1.05, 200)
    pk = summary["packed"]
    ax[0].errorbar(u, [r["dP_total_Pa"] for r in rows], yerr=[r["dP_total_std_Pa"] for r in rows], fmt="o", ms=4,
                   label="kiln: plenum - freeboard taps")
    ax[0].plot(uu, ergun_gradient(sc, uu, pk["eps_bed"]) * pk["height_m"], "--",
               label=f"Ergun, settled bed (eps = {pk['eps_bed']:.3f}, H = {pk['height_m'] * 1000:.1f} mm)")
    layers = np.array(pk["gas_fraction_layers"])
    layers = layers[layers < 0.999]
    ax[0].plot(uu, [pk["layer_height_m"] * np.sum(ergun_gradient(sc, x, layers)) for x in uu], "-.", color="C1",
               lw=0.9, label="Ergun summed over the gas cells' voidage (settled)")
    ax[0].axhline(W, color="k", ls=":", label=f"weight / area = {W:.0f} Pa")
    ax[0].axvline(summary["umf_wen_yu_m_s"], color="grey", ls="-.", lw=0.8,
                  label=f"U_mf Wen-Yu = {summary['umf_wen_yu_m_s']:.3f} m/s")
    hold = summary.get("hold")
    if hold:
        ax[0].errorbar([hold["U_m_s"]], [hold["dP_mean_Pa"]], yerr=[hold["dP_std_Pa"]], fmt="D", ms=6, color="C3",
                       label=f"held at {hold['U_m_s']:.2f} m/s for {hold['to_s'] - hold['from_s']:.1f} s: "
                             f"{hold['dP_mean_Pa']:.0f} Pa (time mean, std)")
    if math.isfinite(summary["umf_measured_m_s"]):
        ax[0].axvline(summary["umf_measured_m_s"], color="C3", ls="-", lw=0.8,
                      label=f"U_mf measured = {summary['umf_measured_m_s']:.3f} m/s")
    ax[0].set_ylim(0, 1.6 * W)
    ax[0].set_xlabel("superficial velocity U [m/s]")
    ax[0].set_ylabel("bed pressure drop [Pa]")
    ax[0].legend(fontsize=7, loc="upper left")
    ax[1].plot(u, [r["dPdz_bed_Pa_m"] for r in rows], "o", ms=4, label="kiln: between the in-bed taps")
    ax[1].plot(u, [r["ergun_dPdz_Pa_m"] for r in rows], "-", label="Ergun at the measured voidage there")
    wg = (1 - pk["eps_slab"]) * (sc["rho_p"] - sc["rho_g"]) * sc["g"]
    ax[1].axhline(wg, color="k", ls=":", label="weight / volume of the settled bed")
    ax2 = ax[1].twinx()
    ax2.plot(u, [r["bed_height_m"] * 1000 for r in rows], "s", ms=3, color="C2", label="bed height")
    ax2.set_ylabel("bed height 2 (mean z - floor) [mm]", color="C2")
    ax[1].set_xlabel("superficial velocity U [m/s]")
    ax[1].set_ylabel("dP/dz [Pa/m]")
    ax[1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", type=pathlib.Path)
    ap.add_argument("run", type=pathlib.Path)
    ap.add_argument("--plot", type=pathlib.Path)
    ap.add_argument("--csv", type=pathlib.Path)
    ap.add_argument("--json", type=pathlib.Path)
    a = ap.parse_args()
    sc, rows, summary = analyse(a.scene, a.run)
    out_csv = a.csv or a.run / "dp_vs_u.csv"
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: f"{v:.6g}" for k, v in r.items()})
    with open(a.json or a.run / "bed_summary.json", "w") as f:
        json.dump(summary, f, indent=1)
    plot(sc, rows, summary, a.plot or a.run / "dp_vs_u.png")
    json.dump(summary, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
