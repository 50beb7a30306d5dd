"""The metrics of kiln study (docs/study.md, "Metrics"): what a run's outputs say, set against the
reference run's, on the reference's output times.

Curves (time series) are compared on the reference's times within the time both runs cover: the
run's curve is interpolated linearly there; L-inf is the largest absolute difference, L2 the
root-mean-square difference over time (trapezoidal, divided by the time covered).
"""
import csv
import math
import pathlib

import numpy as np

T_REF_K = 298.15  # the fluid's enthalpy reference (docs/fluid.md, "Equations")
L_REF_J_PER_KG = 2441.7e3  # latent heat of water at 298.15 K: the energy the vapour in the gas keeps

# Errors against the reference (the deciding metrics), in the order the table shows them.
ERRORS = ("moisture_mean_linf", "moisture_mean_l2", "moisture_std_linf", "moisture_std_l2",
          "temperature_mean_linf", "temperature_mean_l2", "temperature_std_linf", "temperature_std_l2",
          "time_to_moisture", "zone_moisture_linf", "zone_moisture_l2",
          "outlet_temperature_linf", "outlet_temperature_l2", "outlet_humidity_linf", "outlet_humidity_l2",
          "books")
# The runs' own values, shown beside the errors.
VALUES = ("time_to_moisture_s", "moisture_end", "temperature_end_K")
# The deciding metric when none is named: the first of these that the runs have.
DEFAULT_ORDER = ("moisture_mean_linf", "temperature_mean_linf", "outlet_temperature_linf", "books")
UNITS = {"moisture_mean_linf": "kg/kg", "moisture_mean_l2": "kg/kg", "moisture_std_linf": "kg/kg",
         "moisture_std_l2": "kg/kg", "temperature_mean_linf": "K", "temperature_mean_l2": "K",
         "temperature_std_linf": "K", "temperature_std_l2": "K", "time_to_moisture": "s",
         "zone_moisture_linf": "kg/kg", "zone_moisture_l2": "kg/kg", "outlet_temperature_linf": "K",
         "outlet_temperature_l2": "K", "outlet_humidity_linf": "kg/kg", "outlet_humidity_l2": "kg/kg",
         "books": "relative", "time_to_moisture_s": "s", "moisture_end": "kg/kg", "temperature_end_K": "K"}

SUMMARY_CURVES = {"moisture_mean": "moisture_wb_mean", "moisture_std": "moisture_wb_std",
                  "temperature_mean": "T_mean_K", "temperature_std": "T_std_K"}


def read_columns(path):
    """{column: float array} of a CSV file with a header; None when there is no such file."""
    path = pathlib.Path(path)
    if not path.exists():
        return None
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    out = {}
    for key in rows[0]:
        try:
            out[key] = np.array([float(r[key]) for r in rows])
        except (TypeError, ValueError):
            out[key] = [r[key] for r in rows]
    return out


def has_drying(scene):
    drying = scene.get("drying", {})
    return isinstance(drying, dict) and drying.get("model", "none") != "none"


class Series:
    """What the metrics read from one run folder."""

    def __init__(self):
        self.curves = {}  # name -> (t, y)
        self.zones = {}  # zone -> (t, moisture)
        self.outlet = None  # (t, cumulative mass out, energy out, vapour out)
        self.books = None
        self.cp = 1006.0

    @classmethod
    def read(cls, run_dir, scene):
        s = cls()
        summary = read_columns(run_dir / "summary.csv")
        drying = has_drying(scene)
        if summary is not None:
            for name, column in SUMMARY_CURVES.items():
                if column in summary and (drying or not name.startswith("moisture")):
                    s.curves[name] = (summary["time_s"], summary[column])
        zones = read_columns(run_dir / "zones.csv")
        if zones is not None and drying:
            names = zones["zone"]
            for zone in dict.fromkeys(names):
                pick = np.array([z == zone for z in names])
                s.zones[zone] = (zones["time_s"][pick], zones["moisture_wb_mean"][pick])
        balance = read_columns(run_dir / "balance.csv")
        if balance is not None and "mass_out_kg" in balance:
            s.outlet = (balance["time_s"], balance["mass_out_kg"], balance["energy_out_J"], balance["vapour_out_kg"])
            gas = scene.get("fluid", {}).get("gas", {})
            s.cp = float(gas.get("heat_capacity_J_kgK", 1006.0)) if isinstance(gas, dict) else 1006.0
        s.books = books_closure(run_dir)
        return s


def books_closure(run_dir):
    """The worst relative residual of the water and energy books: a coupled run's ledger_summary.csv
    (the runner's check across both processes), else the particles' ledger.csv at its last row,
    each residual relative to the sum of the magnitudes of its book's terms."""
    summary = read_columns(run_dir / "ledger_summary.csv")
    if summary is not None:
        rel = [abs(r) for q, r in zip(summary["quantity"], summary["relative"]) if q in ("water", "energy")]
        return max(rel) if rel else None
    ledger = read_columns(run_dir / "ledger.csv")
    if ledger is None:
        return None
    books = (("energy_residual_J", ("particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J",
                                    "vapour_enthalpy_J")),
             ("water_residual_kg", ("water_lost_kg", "vapour_released_kg")))
    worst = 0.0
    for residual, terms in books:
        if residual not in ledger:
            continue
        scale = sum(abs(ledger[t][-1]) for t in terms if t in ledger)
        if scale > 0:
            worst = max(worst, abs(ledger[residual][-1]) / scale)
    return worst


def curve_errors(t_ref, y_ref, t, y):
    """(L-inf, L2) of y(t) against y_ref(t_ref) on the reference's times both runs cover."""
    end = min(t_ref[-1], t[-1])
    keep = t_ref <= end * (1 + 1e-12)
    tr, yr = t_ref[keep], y_ref[keep]
    if len(tr) == 0:
        return math.inf, math.inf
    d = np.interp(tr, t, y) - yr
    if not np.all(np.isfinite(d)):
        return math.inf, math.inf
    linf = float(np.max(np.abs(d)))
    span = tr[-1] - tr[0]
    l2 = float(math.sqrt(np.trapz(d * d, tr) / span)) if span > 0 else linf
    return linf, l2


def time_to_reach(t, x, target):
    """The first time the curve x(t) falls to `target` (linear between outputs); None if it never does."""
    below = np.nonzero(x <= target)[0]
    if len(below) == 0:
        return None
    i = below[0]
    if i == 0:
        return float(t[0])
    return float(np.interp(target, [x[i], x[i - 1]], [t[i], t[i - 1]]))


def outlet_curves(outlet, times, cp):
    """Mean gas outlet temperature and vapour mass fraction over each interval of `times`, from the
    fluid's cumulative outflow books: Y = dV/dM, T = T_ref + (dE/dM - Y L_ref) / c_p (the gas energy
    is the mixture enthalpy c_p (T - T_ref) + Y L_ref). Intervals with no outflow are left out."""
    t, m, e, v = outlet
    dm, de, dv = (np.diff(np.interp(times, t, q)) for q in (m, e, v))
    ok = dm > 0
    y = np.where(ok, dv / np.where(ok, dm, 1.0), np.nan)
    temperature = T_REF_K + (np.where(ok, de / np.where(ok, dm, 1.0), np.nan) - y * L_REF_J_PER_KG) / cp
    return times[1:], temperature, y, ok


def compute(run_dir, scene, ref, moisture_target):
    """{metric: value} of one run against the reference's Series."""
    run = Series.read(run_dir, scene)
    out = {}
    for name, (t_ref, y_ref) in ref.curves.items():
        if name in run.curves:
            out[f"{name}_linf"], out[f"{name}_l2"] = curve_errors(t_ref, y_ref, *run.curves[name])
    if "moisture_mean" in run.curves:
        t, x = run.curves["moisture_mean"]
        out["moisture_end"] = float(x[-1])
        if moisture_target is not None and "moisture_mean" in ref.curves:
            mine, theirs = time_to_reach(t, x, moisture_target), time_to_reach(*ref.curves["moisture_mean"],
                                                                                moisture_target)
            out["time_to_moisture_s"] = mine if mine is not None else math.inf
            if theirs is not None:
                out["time_to_moisture"] = abs(mine - theirs) if mine is not None else math.inf
    if "temperature_mean" in run.curves:
        out["temperature_end_K"] = float(run.curves["temperature_mean"][1][-1])
    if ref.zones and run.zones:
        errors = [curve_errors(*ref.zones[z], *run.zones[z]) for z in ref.zones if z in run.zones]
        out["zone_moisture_linf"] = max(e[0] for e in errors)
        out["zone_moisture_l2"] = max(e[1] for e in errors)
    if ref.outlet is not None and run.outlet is not None and "temperature_mean" in ref.curves:
        times = ref.curves["temperature_mean"][0]
        times = times[times <= min(ref.outlet[0][-1], run.outlet[0][-1]) * (1 + 1e-12)]
        if len(times) > 1:
            tr, temp_ref, y_ref, ok_ref = outlet_curves(ref.outlet, times, ref.cp)
            _, temp, y, ok = outlet_curves(run.outlet, times, run.cp)
            both = ok & ok_ref
            if both.any():
                out["outlet_temperature_linf"], out["outlet_temperature_l2"] = curve_errors(
                    tr[both], temp_ref[both], tr[both], temp[both])
                out["outlet_humidity_linf"], out["outlet_humidity_l2"] = curve_errors(
                    tr[both], y_ref[both], tr[both], y[both])
    if run.books is not None:
        out["books"] = run.books
    return out
