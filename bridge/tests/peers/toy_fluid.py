#!/usr/bin/python3
"""The fluid side of the toy exchange (bridge/tests/peers/toy_exchange.hpp) with the pure-Python
client. Exits 0 when every received source matched the closed form, 64 + code on a bridge failure.

    PYTHONPATH=bridge/python toy_fluid.py --endpoint ipc:///tmp/x/bridge.sock --result T.bin
"""
import argparse
import sys

import numpy as np

from kiln_bridge import PROTOCOL_VERSION_MAX, PROTOCOL_VERSION_MIN, BridgeError, CartesianBlock, FluidPeer, catalogue

NX, NY, NZ = 16, 12, 10
CELLS = NX * NY * NZ


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--endpoint", required=True)
    ap.add_argument("--result")
    ap.add_argument("--max-frame", type=int, default=4 << 20)
    ap.add_argument("--connect-timeout", type=float, default=20.0)
    ap.add_argument("--exit-grace", type=float, default=5.0)
    ap.add_argument("--version", type=int, nargs=2, default=(PROTOCOL_VERSION_MIN, PROTOCOL_VERSION_MAX),
                    help="offer this protocol version range")
    ap.add_argument("--require", action="append", default=[], help="also require this catalogue field")
    ap.add_argument("--stall-in-window", type=int, default=-1, help="stop calling the bridge in this window")
    ap.add_argument("--nan-in-window", type=int, default=-1, help="send a NaN temperature in cell 7 in this window")
    ap.add_argument("--progress-timeout", type=float, default=120.0)
    ap.add_argument("--endpoint-file", help="with a tcp port *: read the controller's endpoint here")
    args = ap.parse_args()

    i = np.arange(CELLS)
    solid = (i % 11 == 0).astype(np.uint8)
    cells = CartesianBlock((0, 0, 0), (0.5, 0.25, 0.125), (NX, NY, NZ), solid)
    writes = catalogue.fields("gas_temperature", "gas_velocity", "gas_pressure")
    reads = catalogue.reads("heat_source") + catalogue.reads("solid_volume_fraction", "vapour_source", required=False)
    reads += catalogue.reads(*args.require)
    try:
        with FluidPeer(args.endpoint, code_name="toy-fluid-py", max_frame_bytes=args.max_frame,
                       connect_timeout_s=args.connect_timeout, exit_grace_s=args.exit_grace,
                       version_min=args.version[0], version_max=args.version[1],
                       progress_timeout_s=args.progress_timeout, endpoint_file=args.endpoint_file) as bridge:
            bridge.connect(writes, reads, cells)
            lag = 1 if bridge.schema.scheme == 2 else 0
            T = 300.0 + i.astype(np.float64)
            while (w := bridge.next_window()) is not None:
                k = w.index
                u = np.stack([i.astype(np.float64), -0.5 * i, np.full(CELLS, float(k))], axis=1)
                sent_T = T.copy()
                if k == args.nan_in_window:
                    sent_T[7] = np.nan
                bridge.send({"gas_temperature": sent_T, "gas_velocity": u, "gas_pressure": np.full(CELLS, 101325.0)})
                if k == args.stall_in_window:
                    import time
                    time.sleep(3600)
                src = bridge.receive()
                q_expect = 2.0 * (i % 5) + (k - lag)
                if not (np.array_equal(src["heat_source"], q_expect)
                        and np.array_equal(src["solid_volume_fraction"], (i % 8) / 8.0)):
                    bad = int(np.argmax(src["heat_source"] != q_expect))
                    msg = f"window {k} cell {bad}: q = {src['heat_source'][bad]!r}, expected {q_expect[bad]!r}"
                    print(f"toy_fluid.py: {msg}", file=sys.stderr)
                    bridge.abort(f"toy_fluid.py: received sources differ from the closed form: {msg}")
                    return 1
                T = T + 0.5 * src["heat_source"]
        if args.result:
            T.astype("<f8").tofile(args.result)
        print("toy_fluid.py: finished, all sources exact")
        return 0
    except BridgeError as e:
        print(e, file=sys.stderr)
        return e.exit_status


if __name__ == "__main__":
    sys.exit(main())
