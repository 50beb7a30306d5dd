#!/usr/bin/python3
"""The conservation ledger of a coupled run across both processes: DIR/ledger_summary.csv.

Usage: coupled_ledger.py RUN_DIR [--fluid-dir DIR] [--tolerance 1e-8]
       (the runner calls it at the end of every coupled run; --fluid-dir when the fluid wrote to
       another folder, e.g. on another machine)

Each process keeps its own books, cumulative since t = 0, one row per window:
  particles  ledger.csv   what the particles hold and exchanged, and what the cells received of it
                          (rebuilt from the values sent: heat_to_gas_sent_J, vapour_sent_kg, ...)
  fluid      balance.csv  what the gas holds (stored), what crossed its boundaries (in, out, wall),
                          its sources, and what it received from the particles (heat_received_J, ...)
This script sets the two side by side at the last time both reached and checks, for water and for
energy, every link of the chain particles -> bridge -> gas -> boundaries:

  water   particles' books    water_lost_kg                 = vapour_released_kg
          particles -> gas    vapour_sent_kg                = vapour_received_kg
          gas source          vapour_source_kg              = vapour_received_kg - vapour_in_solid_cells_kg
          gas books           stored change + out - in      = vapour_source_kg
          whole system        water lost by the particles   = gas stored change + net outflow + in transit + into solid cells
  energy  particles' books    particle_enthalpy_change_J    = heat_from_gas_J + external_heat_J - vapour_enthalpy_J
          particles -> gas    heat_to_gas_sent_J            = heat_received_J
                              vapour_enthalpy_sent_J        = vapour_enthalpy_received_J
          gas source          energy_source_J               = heat_received_J + vapour_enthalpy_received_J - heat_in_solid_cells_J
          gas books           stored change + out - in - wall = energy_source_J
          whole system        particle enthalpy change + gas stored change
                                                            = gas in - out + wall + external heat - in transit - into solid cells
"In transit" is what the particles exchanged in windows whose sources the fluid has not applied yet
(parallel scheme: the last window's, sent with the next WINDOW); it is zero in the serial scheme.
The energies are enthalpies relative to 298.15 K on both sides. Each check is relative to the
largest magnitude of its terms, of the holdings whose difference it contains (the gas stored, and
the particles' own book scale, energy_book_scale_J and water_book_scale_kg of ledger.csv: what they
hold and moved, whose last bits a tiny window's exchange may not exceed); the sums are exact to the
last bit (math.fsum). All must close to the tolerance (1e-8 by default, issue 6). Gas mass is
reported (its closure follows the pressure solver's tolerance) but not enforced.

Exit status: 0 all close, 3 a term leaks (the message names it; the same status as a particle
side whose own books leak), 4 the books are missing or cannot be matched.
"""
import argparse
import csv
import math
import pathlib
import sys

TOLERANCE = 1e-8
EXIT_LEAK, EXIT_MISSING = 3, 4


class LedgerError(Exception):
    pass


def read_rows(path):
    try:
        with open(path, newline="") as f:
            raw = list(csv.DictReader(f))
        if raw and (None in raw[-1].values() or "" in raw[-1].values()):
            raw.pop()  # the last line of a killed process may be cut short
        rows = [{k: float(v) for k, v in row.items()} for row in raw]
    except OSError as e:
        raise LedgerError(f"{path}: {e.strerror}") from e
    except (ValueError, TypeError) as e:
        raise LedgerError(f"{path}: not a numeric CSV ({e})") from e
    if not rows:
        raise LedgerError(f"{path}: no rows")
    return rows


def same_time(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def last_common(particles, fluid):
    """The last particle row and the fluid row of the same time (and the fluid's row at t = 0)."""
    times = [r["time_s"] for r in fluid]
    for p in reversed(particles):
        for f in reversed(fluid):
            if same_time(p["time_s"], f["time_s"]):
                return p, f
            if f["time_s"] < p["time_s"]:
                break
    raise LedgerError(f"no common time: particles at {particles[-1]['time_s']:.9g} s, fluid at "
                      f"{', '.join(f'{t:.9g}' for t in times[-3:])} s")


REQUIRED_PARTICLE = ("time_s", "particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J", "vapour_enthalpy_J",
                     "water_lost_kg", "vapour_released_kg", "heat_to_gas_sent_J", "vapour_sent_kg",
                     "vapour_enthalpy_sent_J")
REQUIRED_FLUID = ("time_s", "energy_in_J", "energy_out_J", "energy_wall_J", "energy_source_J", "energy_stored_J",
                  "vapour_in_kg", "vapour_out_kg", "vapour_source_kg", "vapour_stored_kg", "heat_received_J",
                  "vapour_received_kg", "vapour_enthalpy_received_J", "heat_in_solid_cells_J",
                  "vapour_in_solid_cells_kg", "mass_in_kg", "mass_out_kg", "mass_source_kg", "mass_stored_kg")


def check_columns(rows, required, path):
    missing = [c for c in required if c not in rows[0]]
    if missing:
        raise LedgerError(f"{path}: missing columns {', '.join(missing)} (not the coupled-run format)")


def checks(p, f, f0):
    """[(quantity, link, lhs_label, lhs, rhs_label, rhs, enforced, [terms for the scale])]."""
    dS_v = f["vapour_stored_kg"] - f0["vapour_stored_kg"]
    dS_e = f["energy_stored_J"] - f0["energy_stored_J"]
    dS_m = f["mass_stored_kg"] - f0["mass_stored_kg"]
    # A stored change is the difference of two holdings: its round-off scales with the holdings
    # (a gas at a constant 350 K holds a large enthalpy relative to 298.15 K whose change is 0).
    held_v = (f["vapour_stored_kg"], f0["vapour_stored_kg"])
    held_e = (f["energy_stored_J"], f0["energy_stored_J"])
    # The particles' books are differences of their holdings too: their scale (what they hold and
    # moved, summed particle by particle on the particle side; absent in older ledgers).
    book_w = [p["water_book_scale_kg"]] if "water_book_scale_kg" in p else []
    book_e = [p["energy_book_scale_J"]] if "energy_book_scale_J" in p else []
    transit_v = p["vapour_released_kg"] - p["vapour_sent_kg"]
    transit_q = -p["heat_from_gas_J"] - p["heat_to_gas_sent_J"]
    transit_h = p["vapour_enthalpy_J"] - p["vapour_enthalpy_sent_J"]
    total = math.fsum
    out = [
        ("water", "particles' books", "water_lost_kg", p["water_lost_kg"], "vapour_released_kg",
         p["vapour_released_kg"], True, book_w),
        ("water", "particles -> gas", "vapour_sent_kg", p["vapour_sent_kg"], "vapour_received_kg",
         f["vapour_received_kg"], True, []),
        ("water", "gas source", "vapour_source_kg", f["vapour_source_kg"],
         "vapour_received_kg - vapour_in_solid_cells_kg", f["vapour_received_kg"] - f["vapour_in_solid_cells_kg"],
         True, [f["vapour_received_kg"], f["vapour_in_solid_cells_kg"]]),
        ("water", "gas books", "vapour stored change + out - in", total([dS_v, f["vapour_out_kg"], -f["vapour_in_kg"]]),
         "vapour_source_kg", f["vapour_source_kg"], True, [dS_v, f["vapour_out_kg"], f["vapour_in_kg"], *held_v]),
        ("water", "whole system", "water lost by the particles", p["water_lost_kg"],
         "gas stored change + net outflow + in transit + into solid cells",
         total([dS_v, f["vapour_out_kg"], -f["vapour_in_kg"], transit_v, f["vapour_in_solid_cells_kg"]]), True,
         [dS_v, f["vapour_out_kg"], f["vapour_in_kg"], transit_v, *held_v, *book_w]),
        ("energy", "particles' books", "particle_enthalpy_change_J", p["particle_enthalpy_change_J"],
         "heat_from_gas_J + external_heat_J - vapour_enthalpy_J",
         total([p["heat_from_gas_J"], p["external_heat_J"], -p["vapour_enthalpy_J"]]), True,
         [p["heat_from_gas_J"], p["external_heat_J"], p["vapour_enthalpy_J"], *book_e]),
        ("energy", "particles -> gas (heat)", "heat_to_gas_sent_J", p["heat_to_gas_sent_J"], "heat_received_J",
         f["heat_received_J"], True, []),
        ("energy", "particles -> gas (vapour enthalpy)", "vapour_enthalpy_sent_J", p["vapour_enthalpy_sent_J"],
         "vapour_enthalpy_received_J", f["vapour_enthalpy_received_J"], True, []),
        ("energy", "gas source", "energy_source_J", f["energy_source_J"],
         "heat_received_J + vapour_enthalpy_received_J - heat_in_solid_cells_J",
         total([f["heat_received_J"], f["vapour_enthalpy_received_J"], -f["heat_in_solid_cells_J"]]), True,
         [f["heat_received_J"], f["vapour_enthalpy_received_J"], f["heat_in_solid_cells_J"]]),
        ("energy", "gas books", "energy stored change + out - in - wall",
         total([dS_e, f["energy_out_J"], -f["energy_in_J"], -f["energy_wall_J"]]), "energy_source_J",
         f["energy_source_J"], True, [dS_e, f["energy_out_J"], f["energy_in_J"], f["energy_wall_J"], *held_e]),
        ("energy", "whole system", "particle enthalpy change + gas stored change", p["particle_enthalpy_change_J"] + dS_e,
         "gas in - out + wall + external heat - in transit - into solid cells",
         total([f["energy_in_J"], -f["energy_out_J"], f["energy_wall_J"], p["external_heat_J"], -transit_q, -transit_h,
                -f["heat_in_solid_cells_J"]]), True,
         [p["particle_enthalpy_change_J"], dS_e, f["energy_in_J"], f["energy_out_J"], f["energy_wall_J"],
          p["external_heat_J"], transit_q, transit_h, *held_e, *book_e]),
        ("mass", "gas books (pressure-solver tolerance; not enforced)", "mass stored change + out - in",
         total([dS_m, f["mass_out_kg"], -f["mass_in_kg"]]), "mass_source_kg", f["mass_source_kg"], False,
         [dS_m, f["mass_out_kg"], f["mass_in_kg"], f["mass_stored_kg"], f0["mass_stored_kg"]]),
    ]
    return out, {"vapour_kg": transit_v, "heat_J": transit_q, "vapour_enthalpy_J": transit_h}


COLUMNS = ("quantity", "link", "time_s", "lhs", "lhs_value", "rhs", "rhs_value", "residual", "scale", "relative",
           "tolerance", "status")


def evaluate(particle_dir, fluid_dir=None, tolerance=TOLERANCE):
    """Returns (rows for ledger_summary.csv, in-transit terms). Raises LedgerError."""
    fluid_dir = fluid_dir or particle_dir
    ppath, fpath = pathlib.Path(particle_dir) / "ledger.csv", pathlib.Path(fluid_dir) / "balance.csv"
    particles, fluid = read_rows(ppath), read_rows(fpath)
    check_columns(particles, REQUIRED_PARTICLE, ppath)
    check_columns(fluid, REQUIRED_FLUID, fpath)
    f0 = fluid[0]
    if not same_time(f0["time_s"], 0.0):
        raise LedgerError(f"{fpath}: the first row is not t = 0 (the gas content at the start is needed)")
    p, f = last_common(particles, fluid)
    found, transit = checks(p, f, f0)
    rows = []
    for quantity, link, lhs_label, lhs, rhs_label, rhs, enforced, terms in found:
        scale = max([abs(lhs), abs(rhs)] + [abs(x) for x in terms])
        rel = abs(lhs - rhs) / scale if scale > 0 else 0.0
        status = ("ok" if rel <= tolerance else "LEAK") if enforced else "info"
        rows.append({"quantity": quantity, "link": link, "time_s": p["time_s"], "lhs": lhs_label, "lhs_value": lhs,
                     "rhs": rhs_label, "rhs_value": rhs, "residual": lhs - rhs, "scale": scale, "relative": rel,
                     "tolerance": tolerance if enforced else "", "status": status})
    return rows, transit


def write_summary(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.17g}" if isinstance(v, float) else v) for k, v in r.items()})


def verdict(rows):
    """(one-line summary, leak message or "")."""
    worst = {}
    for r in rows:
        if r["status"] != "info":
            worst[r["quantity"]] = max(worst.get(r["quantity"], 0.0), r["relative"])
    summary = ", ".join(f"{q} closes to {v:.1e}" for q, v in worst.items())
    leaks = [r for r in rows if r["status"] == "LEAK"]
    message = "; ".join(f"{r['quantity']} leaks at {r['link']}: {r['lhs']} = {r['lhs_value']:.12g} but {r['rhs']} = "
                        f"{r['rhs_value']:.12g} (relative {r['relative']:.2e} > {r['tolerance']:.0e}, t = "
                        f"{r['time_s']:.6g} s)" for r in leaks)
    return summary, message


def run(particle_dir, fluid_dir=None, tolerance=TOLERANCE, out=None):
    """Checks and writes ledger_summary.csv; returns (exit status, one-line message)."""
    try:
        rows, _ = evaluate(particle_dir, fluid_dir, tolerance)
    except LedgerError as e:
        return EXIT_MISSING, f"cross-process ledger not checked: {e}"
    path = pathlib.Path(out) if out else pathlib.Path(particle_dir) / "ledger_summary.csv"
    write_summary(rows, path)
    summary, leak = verdict(rows)
    if leak:
        return EXIT_LEAK, f"{leak} ({path})"
    return 0, f"ledger at t = {rows[0]['time_s']:.6g} s: {summary} relative across both processes ({path.name})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path, help="the particle side's run folder (ledger.csv)")
    parser.add_argument("--fluid-dir", type=pathlib.Path, help="the fluid's folder (balance.csv); default RUN_DIR")
    parser.add_argument("--tolerance", type=float, default=TOLERANCE)
    parser.add_argument("--out", type=pathlib.Path, help="summary file (default RUN_DIR/ledger_summary.csv)")
    args = parser.parse_args()
    code, message = run(args.run_dir, args.fluid_dir, args.tolerance, args.out)
    print(("coupled_ledger: error: " if code else "coupled_ledger: ") + message, file=sys.stderr if code else sys.stdout)
    sys.exit(code)


if __name__ == "__main__":
    main()
