#!/usr/bin/python3
"""plug_flow.py: a 1-D plug-flow gas model of a pipe or column, attached as the fluid of a kiln
coupled run through the kiln bridge (bridge/PROTOCOL.md) with the pure-Python client. It is the
template for adapters of other fluid codes: read the scene, announce cells, then per window send the
gas, receive the particle sources, advance.

    plug_flow.py SCENE.toml --out DIR [--threads N] [--check] [--log-level L]

Reads [fluid.plug_flow] (the model, README.md), [coupling] (scheme, endpoint, timeouts; the same
keys kiln-fluid reads) and [run] (mode = "coupled", end_time_s). Writes DIR/balance.csv (one row per
window, the columns of kiln-fluid's coupled balance.csv) and DIR/axial_profiles.csv. Exit status:
0 done, 2 scene error, 3 the model cannot go on, 130 stopped (Ctrl-C, SIGTERM), 64 + code on a
bridge failure (one line naming the controller and the cause).
"""
import argparse
import csv
import math
import os
import pathlib
import signal
import sys
import time
import tomllib

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1] / "bridge" / "python"))
from kiln_bridge import BridgeError, CartesianBlock, CellCloud, FluidPeer, Scheme, catalogue  # noqa: E402
from plug_flow_model import (BALANCE_COLUMNS, PlugFlow, PlugFlowError, Settings, balance_row,  # noqa: E402
                             ideal_gas_density)

VERSION = "0.1.0"
GAS_FIELDS = ("gas_velocity", "gas_pressure_gradient", "gas_temperature", "vapour_mass_fraction", "gas_density",
              "gas_viscosity", "gas_pressure")
SOURCES = ("drag_coefficient", "drag_momentum_explicit", "heat_source", "vapour_source", "vapour_enthalpy_source")
STOPPED = 130


class SceneError(Exception):
    pass


def log(level, message):
    print(f"[{time.strftime('%H:%M:%S')}] [plug-flow] [{level}] {message}", file=sys.stderr, flush=True)


# ---- scene ----------------------------------------------------------------------------------------
class Table:
    """One scene table: typed reads, and a check that every key present was read."""

    def __init__(self, scene, name, data):
        self.scene, self.name, self.data, self.read = scene, name, data if isinstance(data, dict) else {}, set()

    def fail(self, key, what):
        raise SceneError(f"{self.scene}: [{self.name}] {key}: {what}")

    def has(self, key):
        self.read.add(key)
        return key in self.data

    def number(self, key, default=None, low=None, high=None, low_open=False):
        self.read.add(key)
        if key not in self.data:
            if default is None:
                self.fail(key, "missing (a number is required)")
            return default
        v = self.data[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(key, f"{v!r} is not a finite number")
        if low is not None and (v < low or (low_open and v == low)) or high is not None and v > high:
            self.fail(key, f"{v} is outside {'(' if low_open else '['}{low}, {high if high is not None else 'inf'}]")
        return float(v)

    def string(self, key, default, allowed=None):
        self.read.add(key)
        v = self.data.get(key, default)
        if not isinstance(v, str) or (allowed and v not in allowed):
            self.fail(key, f"{v!r}: expected {' or '.join(allowed) if allowed else 'a string'}")
        return v

    def vector(self, key, default):
        self.read.add(key)
        v = self.data.get(key, default)
        if not (isinstance(v, list) and len(v) == 3 and all(isinstance(x, (int, float)) for x in v)):
            self.fail(key, f"{v!r}: expected three numbers [x, y, z]")
        return [float(x) for x in v]

    def sub(self, key):
        self.read.add(key)
        return Table(self.scene, f"{self.name}.{key}", self.data.get(key, {}))

    def done(self, *subtables):
        unknown = sorted(set(self.data) - self.read)
        if unknown:
            self.fail(unknown[0], f"unknown key; [{self.name}] takes {', '.join(sorted(self.read))}")
        for t in subtables:
            t.done()


AXES = {"x": 0, "y": 1, "z": 2}


class Config:
    """Everything plug_flow.py takes from the scene."""

    def __init__(self, path, out):
        try:
            with open(path, "rb") as f:
                data = tomllib.load(f)
        except (OSError, tomllib.TOMLDecodeError) as e:
            raise SceneError(f"{path}: {e}") from None
        name = str(path)
        run = Table(name, "run", data.get("run"))
        if run.string("mode", "") != "coupled":
            run.fail("mode", 'plug_flow.py is the fluid of coupled runs: set mode = "coupled"')
        self.end_time_s = run.number("end_time_s", low=0, low_open=True)
        run.number("window_s", 1.0)  # the controller's: it opens the windows
        run.number("output_interval_s", 1.0)
        run.done()
        fluid = Table(name, "fluid", data.get("fluid"))
        pf, inlet, initial = fluid.sub("plug_flow"), None, None
        if not pf.data:
            fluid.fail("plug_flow", "missing: plug_flow.py reads its model from [fluid.plug_flow] (README.md)")
        inlet, initial = pf.sub("inlet"), pf.sub("initial")
        self.geometry(pf)
        p = pf.number("pressure_Pa", 101325.0, low=0, low_open=True)
        T_in = inlet.number("temperature_K", low=0, low_open=True)
        Y_in = inlet.number("vapour_mass_fraction", 0.0, low=0, high=1)
        self.settings = Settings(
            cells=int(pf.number("cells", low=1)), length_m=self.length_m, area_m2=self.area_m2, perimeter_m=self.perimeter_m,
            inlet_velocity_m_s=inlet.number("superficial_velocity_m_s", low=0, low_open=True),
            inlet_temperature_K=T_in, inlet_vapour_mass_fraction=Y_in,
            density_kg_m3=pf.number("density_kg_m3", ideal_gas_density(T_in, Y_in, p), low=0, low_open=True),
            heat_capacity_J_kgK=pf.number("heat_capacity_J_kgK", 1006.0, low=0, low_open=True), pressure_Pa=p,
            initial_temperature_K=initial.number("temperature_K", T_in, low=0, low_open=True),
            initial_vapour_mass_fraction=initial.number("vapour_mass_fraction", Y_in, low=0, high=1),
            wall_temperature_K=pf.number("wall_temperature_K", 293.15, low=0, low_open=True),
            wall_heat_transfer_W_m2K=pf.number("wall_heat_transfer_W_m2K", 0.0, low=0),
            courant=pf.number("courant", 0.9, low=0, high=1, low_open=True))
        if pf.number("cells") != int(pf.number("cells")):
            pf.fail("cells", "must be a whole number")
        self.output_interval_s = pf.number("output_interval_s", self.end_time_s / 10, low=0, low_open=True)
        pf.done(inlet, initial)
        fluid.done()
        self.coupling(Table(name, "coupling", data.get("coupling")), pathlib.Path(path).parent, out)

    def geometry(self, pf):
        axis = pf.string("axis", "+z", [s + a for s in ("", "+", "-") for a in AXES])
        self.axis = AXES[axis[-1]]
        self.sign = -1.0 if axis.startswith("-") else 1.0
        self.inlet_centre = np.array(pf.vector("inlet_centre_m", [0.0, 0.0, 0.0]))
        self.length_m = pf.number("length_m", low=0, low_open=True)
        if pf.has("diameter_m"):
            if pf.has("width_m") or pf.has("depth_m"):
                pf.fail("diameter_m", "give either diameter_m (a pipe) or width_m and depth_m (a rectangular column)")
            d = pf.number("diameter_m", low=0, low_open=True)
            self.area_m2, self.perimeter_m, self.width = math.pi * d * d / 4, math.pi * d, None
        else:
            w = pf.number("width_m", low=0, low_open=True)
            depth = pf.number("depth_m", low=0, low_open=True)
            self.area_m2, self.perimeter_m, self.width = w * depth, 2 * (w + depth), (w, depth)

    def coupling(self, t, scene_dir, out):
        """The [coupling] keys as bridge/src/scene/scene_settings.cpp reads them (same defaults)."""
        scheme = t.string("scheme", "serial", ["serial", "parallel"])
        self.scheme = Scheme.PARALLEL if scheme == "parallel" else Scheme.SERIAL
        self.endpoint = t.string("endpoint", f"ipc://{pathlib.Path(out) / 'kiln-bridge.sock'}")
        if not self.endpoint.startswith(("ipc://", "tcp://")):
            t.fail("endpoint", "must start with ipc:// or tcp://")
        self.connect_timeout_s = t.number("connect_timeout_s", 60.0, low=0.1, high=86400)
        self.heartbeat_s = t.number("heartbeat_s", 1.0, low=0.01, high=600)
        self.peer_timeout_s = t.number("peer_timeout_s", 10.0, low=0.05, high=86400)
        if self.peer_timeout_s <= self.heartbeat_s:
            t.fail("peer_timeout_s", f"must be longer than heartbeat_s ({self.heartbeat_s} s)")
        t.number("stall_timeout_s", 600.0, low=0.1, high=1e7)  # the controller's value comes in WELCOME
        t.has("allow_remote")  # the controller's bind
        t.has("fluid")         # the runner's: which fluid code to start
        if t.has("record_trace") and t.data["record_trace"]:
            log("warn", "[coupling] record_trace: the Python client records no trace (the controller's trace has every message)")
        self.curve = {}
        if t.has("curve_server_keys_file"):
            server = read_keys(t, scene_dir, "curve_server_keys_file")
            if not t.has("curve_client_keys_file"):
                t.fail("curve_server_keys_file", "is set: the fluid needs its own key pair in curve_client_keys_file")
            client = read_keys(t, scene_dir, "curve_client_keys_file")
            if "secret" not in client:
                t.fail("curve_client_keys_file", "has no 'secret=' line")
            self.curve = {"curve_server_key": server["public"], "curve_public_key": client["public"],
                          "curve_secret_key": client["secret"]}
        t.done()


def read_keys(t, scene_dir, key):
    path = pathlib.Path(t.string(key, ""))
    path = path if path.is_absolute() else scene_dir / path
    try:
        pairs = dict(line.strip().split("=", 1) for line in path.read_text().splitlines() if "=" in line)
    except OSError:
        t.fail(key, f"cannot read the CURVE key file '{path}'")
    if len(pairs.get("public", "")) != 40:
        t.fail(key, f"'{path}' needs a 40-character 'public=' line")
    return pairs


# ---- cells ----------------------------------------------------------------------------------------
class Cells:
    """The cells as the bridge announces them, and the map between bridge order and flow order."""

    def __init__(self, cfg):
        n, L = cfg.settings.cells, cfg.length_m
        dz = L / n
        self.direction = np.zeros(3)
        self.direction[cfg.axis] = cfg.sign
        self.s = (np.arange(n) + 0.5) * dz  # distance of the cell centres from the inlet
        self.centres = cfg.inlet_centre[None, :] + self.s[:, None] * self.direction[None, :]
        if cfg.width is None:  # a pipe: a cloud of centroids on the axis, flow order
            self.layout = CellCloud(self.centres, np.full(n, cfg.area_m2 * dz))  # cell volumes, m3
            self.order = np.arange(n)
        else:  # a rectangular column: a block of n cells along the axis, one across
            others = [a for a in range(3) if a != cfg.axis]
            spacing, counts, origin = [0.0] * 3, [1] * 3, list(cfg.inlet_centre)
            spacing[cfg.axis], counts[cfg.axis] = dz, n
            origin[cfg.axis] = cfg.inlet_centre[cfg.axis] - (L if cfg.sign < 0 else 0.0)
            for a, w in zip(others, cfg.width):
                spacing[a], origin[a] = w, cfg.inlet_centre[a] - 0.5 * w
            self.layout = CartesianBlock(origin, spacing, counts)
            self.order = np.arange(n) if cfg.sign > 0 else np.arange(n)[::-1]  # block index of each flow cell

    def to_bridge(self, flow_values):
        """Flow-order values (n or n x 3) to bridge cell order."""
        out = np.empty_like(flow_values)
        out[self.order] = flow_values
        return out

    def from_bridge(self, values):
        return np.asarray(values)[self.order]


def gas_fields(model, cells):
    d = cells.direction[None, :]
    n = model.s.cells
    flow = {"gas_velocity": model.velocity()[:, None] * d, "gas_pressure_gradient": model.dpds[:, None] * d,
            "gas_temperature": model.T, "vapour_mass_fraction": model.Y,
            "gas_density": np.full(n, model.s.density_kg_m3), "gas_viscosity": model.viscosity(),
            "gas_pressure": model.pressure()}
    return {k: cells.to_bridge(v) for k, v in flow.items()}


def sources_in_flow_order(src, cells):
    def get(name):
        return cells.from_bridge(src[name]) if name in src else None
    f = get("drag_momentum_explicit")
    return {"phi": get("solid_volume_fraction"), "beta": get("drag_coefficient"),
            "f_axial": None if f is None else f @ cells.direction, "q": get("heat_source"), "S_v": get("vapour_source"),
            "q_v": get("vapour_enthalpy_source")}


# ---- outputs --------------------------------------------------------------------------------------
class Outputs:
    def __init__(self, out, cells, interval_s):
        self.cells, self.interval, self.next, self.last = cells, interval_s, 0.0, -1.0
        self.balance_file = open(out / "balance.csv", "w", newline="")
        self.balance = csv.writer(self.balance_file)
        self.balance.writerow(BALANCE_COLUMNS)
        self.profile_file = open(out / "axial_profiles.csv", "w", newline="")
        self.profiles = csv.writer(self.profile_file)
        self.profiles.writerow(["time_s", "cell", "s_m", "x_m", "y_m", "z_m", "gas_volume_fraction", "u_m_s", "T_K",
                                "Y", "p_Pa"])

    def initial(self, model):
        self.row(model, 0.0, 0)
        self.next = self.interval

    def row(self, model, window_s, steps):
        self.balance.writerow([repr(float(v)) for v in balance_row(model, window_s, steps)])
        self.balance_file.flush()
        if model.time >= self.next * (1 - 1e-12):
            self.profile(model)
            while self.next <= model.time * (1 + 1e-12):
                self.next += self.interval

    def profile(self, model):
        u, p = model.velocity(), model.pressure()
        for i in range(model.s.cells):
            x = self.cells.centres[i]
            self.profiles.writerow([f"{model.time:.9g}", i, f"{self.cells.s[i]:.9g}", f"{x[0]:.9g}", f"{x[1]:.9g}",
                                    f"{x[2]:.9g}", f"{model.eps[i]:.9g}", f"{u[i]:.9g}", f"{model.T[i]:.9g}",
                                    f"{model.Y[i]:.9g}", f"{p[i]:.9g}"])
        self.profile_file.flush()
        self.last = model.time

    def finish(self, model):
        if self.last < model.time:
            self.profile(model)
        self.balance_file.close()
        self.profile_file.close()


# ---- the run --------------------------------------------------------------------------------------
stop_signals = 0


def on_stop(signum, frame):
    global stop_signals
    stop_signals += 1
    if stop_signals > 1:
        os._exit(STOPPED)  # a second Ctrl-C: now


def run(args):
    out = pathlib.Path(args.out)
    cfg = Config(args.scene, out)
    model = PlugFlow(cfg.settings)
    cells = Cells(cfg)
    reads = catalogue.reads("solid_volume_fraction") + catalogue.reads(*SOURCES, required=False)
    s = cfg.settings
    log("info", f"plug flow: {s.cells} cells over {s.length_m:g} m, area {s.area_m2:.4g} m2, inlet {s.inlet_velocity_m_s:g} m/s "
                f"at {s.inlet_temperature_K:g} K, Y {s.inlet_vapour_mass_fraction:g}, density {s.density_kg_m3:.4g} kg/m3; "
                f"cells as a {'cloud' if isinstance(cells.layout, CellCloud) else 'block'}; endpoint {cfg.endpoint}, "
                f"{cfg.scheme.name.lower()} scheme")
    if args.check:
        log("info", f"scene {args.scene} is valid for plug_flow.py (not connecting)")
        return 0
    out.mkdir(parents=True, exist_ok=True)
    signal.signal(signal.SIGINT, on_stop)
    signal.signal(signal.SIGTERM, on_stop)
    outputs = Outputs(out, cells, cfg.output_interval_s)
    stopped = False
    started, shown = time.monotonic(), time.monotonic()
    with FluidPeer(cfg.endpoint, code_name="plug-flow", code_version=VERSION, connect_timeout_s=cfg.connect_timeout_s,
                   heartbeat_s=cfg.heartbeat_s, peer_timeout_s=cfg.peer_timeout_s, schemes=(cfg.scheme,),
                   **cfg.curve) as bridge:
        bridge.connect(catalogue.fields(*GAS_FIELDS), reads, cells.layout)
        log("info", f"attached to {bridge.peer}; particles -> fluid "
                    f"[{', '.join(f.name for f in bridge.schema.controller_writes)}], fluid -> particles "
                    f"[{', '.join(f.name for f in bridge.schema.fluid_writes)}]")
        while (w := bridge.next_window()) is not None:
            if stop_signals:
                stopped = True
                bridge.abort(f"plug_flow.py was stopped (Ctrl-C or SIGTERM) after {model.windows} windows at "
                             f"t = {model.time:.6g} s")
                break
            if abs(w.t - model.time) > 1e-9 * max(1.0, abs(w.t)):
                raise PlugFlowError(f"the controller opened window {w.index} at t = {w.t:.9g} s, but the plug flow is at "
                                    f"t = {model.time:.9g} s (it starts at 0 and follows the windows without gaps)")
            bridge.send(gas_fields(model, cells))
            src = sources_in_flow_order(bridge.receive(), cells)
            if model.windows == 0:  # the particles are there at t = 0: the first solid fraction is the initial one
                model.set_initial_solid_fraction(src["phi"])
                outputs.initial(model)
            steps = model.advance(w.dT, **src)
            outputs.row(model, w.dT, steps)
            if time.monotonic() - shown > 5.0:
                shown = time.monotonic()
                rate = model.windows / (shown - started)
                left = (cfg.end_time_s - model.time) / max(model.time, 1e-300) * (shown - started)
                log("info", f"t = {model.time:.6g} s of {cfg.end_time_s:g} s ({100 * model.time / cfg.end_time_s:.0f} %), "
                            f"{model.windows} windows, {rate:.3g} windows/s, about {left:.0f} s left")
    outputs.finish(model)
    log("info", f"{'stopped after' if stopped else 'done:'} {model.windows} windows to t = {model.time:.6g} s; books close "
                f"to {model.worst_relative_imbalance():.2e} relative; outlet T {model.T[-1]:.6g} K, Y {model.Y[-1]:.6g}; "
                f"results in {out}")
    return STOPPED if stopped or stop_signals else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene", type=pathlib.Path)
    ap.add_argument("--out", "-o", default="out", help="output folder; also the folder of the default bridge socket")
    ap.add_argument("--threads", "-t", type=int, default=0, help="accepted for the runner; the model is serial")
    ap.add_argument("--check", action="store_true", help="validate the scene, do not connect")
    ap.add_argument("--log-level", default="info", choices=["trace", "debug", "info", "warn", "error"])
    args = ap.parse_args()
    try:
        return run(args)
    except SceneError as e:
        log("error", str(e))
        return 2
    except PlugFlowError as e:
        log("error", str(e))
        return 3
    except BridgeError as e:
        log("error", str(e))  # "bridge: <peer>: <cause> [code]", one line
        return e.exit_status


if __name__ == "__main__":
    sys.exit(main())
