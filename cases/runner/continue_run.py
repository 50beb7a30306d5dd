"""Continuing a stopped coupled run in its folder (kiln_run.py --continue).

A coupled run that stops (Ctrl-C, SIGTERM, a stopped fluid, [run] stop_after_windows) leaves
DIR/particles_restart.h5 (kiln-particles) and DIR/fluid_restart.h5 (kiln-fluid), each stamped with the
window index and time t it continues from. continue_point() checks that both are of the same window
boundary; trim_outputs() drops the rows and snapshots the continued run will write again:
  - rows every window (ledger.csv, balance.csv, probes.csv) after t;
  - rows at output times (summary.csv, zones.csv, particles.h5, fields.h5) after the last regular
    output time of each side's restart file, which drops the extra row a stop between output times
    writes, so that the continued run's files read as those of an uninterrupted run.
"""
PARTICLES_RESTART = "particles_restart.h5"
FLUID_RESTART = "fluid_restart.h5"
WINDOW_FILES = {"particles": ("ledger.csv",), "fluid": ("balance.csv", "probes.csv")}
OUTPUT_FILES = {"particles": ("summary.csv", "zones.csv"), "fluid": ()}


class CannotContinue(Exception):
    """Why a folder cannot be continued (one line)."""


def stamp(path):
    """(window, time_s, regular_output_s) of a restart file."""
    import h5py  # here, not at the top: every ./kiln check imports this module, few continue a run
    if not path.exists():
        raise CannotContinue(f"no {path.name} in {path.parent}: only a coupled run that stopped (Ctrl-C, or "
                             f"[run] restart_interval_s) can be continued")
    try:
        with h5py.File(path, "r") as f:
            return int(f.attrs["window"]), float(f.attrs["time_s"]), float(f.attrs["regular_output_s"])
    except (OSError, KeyError) as e:
        raise CannotContinue(f"{path} is not a restart file ({e})") from e


def continue_point(out):
    """The window both sides continue from: {'particles': stamp, 'fluid': stamp}; raises CannotContinue
    when the two files are not of the same window boundary."""
    p, f = stamp(out / PARTICLES_RESTART), stamp(out / FLUID_RESTART)
    if p[0] != f[0] or abs(p[1] - f[1]) > 1e-9 * max(1.0, abs(p[1])):
        raise CannotContinue(f"{PARTICLES_RESTART} continues window {p[0]} at t = {p[1]:.9g} s but {FLUID_RESTART} "
                             f"window {f[0]} at t = {f[1]:.9g} s: they were not written at the same window boundary")
    return {"particles": p, "fluid": f}


def _later(t, limit):
    return t > limit + 1e-9 * max(1.0, abs(limit))


def trim_csv(path, limit):
    """Drops the rows of a CSV file whose time_s is after `limit` (and a last line cut short)."""
    if not path.exists():
        return
    lines = path.read_text().splitlines(keepends=True)
    if not lines:
        return
    header = lines[0].strip().split(",")
    col, width = header.index("time_s"), len(header)
    kept = [lines[0]]
    for line in lines[1:]:
        fields = line.strip().split(",")
        if not line.endswith("\n") or len(fields) != width or _later(float(fields[col]), limit):
            continue
        kept.append(line)
    path.write_text("".join(kept))


def trim_particles_h5(path, limit):
    """particles.h5: snapshot groups (moving particles) or rows of the series (fixed ones) after `limit`."""
    import h5py
    if not path.exists():
        return
    with h5py.File(path, "r+") as f:
        if "snapshots" in f:
            for name in list(f["snapshots"]):
                if _later(float(f["snapshots"][name].attrs["time_s"]), limit):
                    del f["snapshots"][name]
        if "time_s" in f:
            keep = sum(1 for t in f["time_s"][:, 0] if not _later(float(t), limit))
            tables = [f["time_s"], f["gas_temperature_and_vapour"]] + (list(f["series"].values()) if "series" in f else [])
            for table in tables:
                table.resize(keep, axis=0)


def trim_fields_h5(path, limit):
    import h5py
    if not path.exists():
        return
    with h5py.File(path, "r+") as f:
        for name in [n for n in f if n.startswith("step_")]:
            if _later(float(f[name].attrs["time_s"]), limit):
                del f[name]


def trim_outputs(out, point):
    for side, (_, t, regular) in point.items():
        for name in WINDOW_FILES[side]:
            trim_csv(out / name, t)
        for name in OUTPUT_FILES[side]:
            trim_csv(out / name, regular)
    trim_particles_h5(out / "particles.h5", point["particles"][2])
    trim_fields_h5(out / "fields.h5", point["fluid"][2])


def restart_args(out, side):
    return ["--continue-from", str(out / (PARTICLES_RESTART if side == "particles" else FLUID_RESTART))]
