#!/usr/bin/python3
"""Writes the seed corpus of the decoder fuzz target (layout in fuzz_decoder.hpp) into corpus/."""
import os
import struct
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "python"))
from kiln_bridge import CartesianBlock, CellCloud, catalogue, wire  # noqa: E402
from kiln_bridge.wire import Header, MessageType as T  # noqa: E402

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def record(*frames):
    return bytes([len(frames) - 1]) + b"".join(struct.pack("<H", len(f)) + f for f in frames)


def msg(header, payload=b""):
    header.payload_bytes = len(payload)
    return record(header.encode(), payload) if payload else record(header.encode())


def doubles(n, start=0.0):
    return np.arange(start, start + n, dtype="<f8").tobytes()


def field(window, fid, total, offset, index, count, values):
    return msg(Header(T.FIELD, window=window, dT=0.5, array=fid, total=total, offset=offset, chunk_index=index,
                      chunk_count=count), values)


seeds = {}
# Controller side (flags 3): block cells, two windows of gas fields (velocity in two chunks), GOODBYE.
s = msg(Header(T.CELLS, array=0, total=4, chunk_count=1), bytes([0, 1, 0, 0]))
for k in range(2):
    s += msg(Header(T.WINDOW, window=k, dT=0.5))
    s += field(k, 0, 4, 0, 0, 1, doubles(4, 300))
    s += field(k, 1, 12, 0, 0, 2, doubles(7)) + field(k, 1, 12, 7, 1, 2, doubles(5, 7))
    s += msg(Header(T.STATUS), wire.encode_status(2, k, 0.5))
s += msg(Header(T.GOODBYE), wire.encode_goodbye(2, "done"))
seeds["controller_block_two_windows"] = bytes([3]) + s
# Controller side, cloud cells (flags 7).
s = msg(Header(T.CELLS, array=1, total=9, chunk_count=1), doubles(9))
s += msg(Header(T.CELLS, array=2, total=3, chunk_count=1), np.full(3, 0.125, dtype="<f8").tobytes())
s += msg(Header(T.WINDOW, window=0, dT=0.5)) + field(0, 0, 3, 0, 0, 1, doubles(3)) + field(0, 1, 9, 0, 0, 1, doubles(9))
seeds["controller_cloud"] = bytes([7]) + s
# Fluid side (flags 11): windows with sources, an ABORT at the end.
s = b""
for k in range(2):
    s += msg(Header(T.WINDOW, window=k, t=0.5 * k, dT=0.5))
    s += msg(Header(T.FIELD, window=k, t=0.5 * k, dT=0.5, array=0, total=4, chunk_count=1), doubles(4))
    s += msg(Header(T.FIELD, window=k, t=0.5 * k, dT=0.5, array=1, total=12, chunk_count=3, payload_bytes=32), doubles(4))
    s += msg(Header(T.FIELD, window=k, t=0.5 * k, dT=0.5, array=1, total=12, offset=4, chunk_index=1, chunk_count=3),
             doubles(4))
    s += msg(Header(T.FIELD, window=k, t=0.5 * k, dT=0.5, array=1, total=12, offset=8, chunk_index=2, chunk_count=3),
             doubles(4))
s += msg(Header(T.ABORT), wire.encode_abort(1, "kiln-particles", 13, "diverged"))
seeds["fluid_two_windows_abort"] = bytes([11]) + s
# Faults: wrong length, out-of-order chunk, bad magic, truncated header, sequence gap (flags 1: sizes as given).
seeds["wrong_length"] = bytes([3]) + msg(Header(T.CELLS, array=0, total=3, chunk_count=1), bytes(3))
seeds["chunk_out_of_order"] = bytes([3]) + msg(Header(T.CELLS, array=0, total=4, chunk_index=1, offset=2,
                                                      chunk_count=2), bytes(2))
seeds["bad_magic"] = bytes([0]) + record(b"\x00" * 80)
seeds["truncated_header"] = bytes([2]) + record(Header(T.WINDOW, dT=1).encode()[:40])
seeds["payload_mismatch"] = bytes([1]) + record(Header(T.CELLS, total=4, chunk_count=1, payload_bytes=8).encode(), bytes(4))
seeds["sequence_gap"] = bytes([2]) + msg(Header(T.CELLS, sequence=9, array=0, total=4, chunk_count=1), bytes(4))
# Version 2, fluid side (flags 24: packed session, sequences and sizes as given): each window's WINDOW and
# fields in one packed frame, a STATUS packed alone, then a packed frame whose last record is cut short.
seq = 2
def packed(*messages):
    global seq
    out = []
    for h, p in messages:
        h.version, h.payload_bytes = 2, len(p)
        h.sequence = seq - 1 if h.type == T.STATUS else seq
        seq += h.type != T.STATUS
        out.append((h, p))
    return wire.pack(out)
s = b""
for k in range(2):
    s += record(packed((Header(T.WINDOW, window=k, t=0.5 * k, dT=0.5), b""),
                       (Header(T.FIELD, window=k, t=0.5 * k, dT=0.5, array=0, total=4, chunk_count=1), doubles(4)),
                       (Header(T.FIELD, window=k, t=0.5 * k, dT=0.5, array=1, total=12, chunk_count=1), doubles(12))))
    s += record(packed((Header(T.STATUS), wire.encode_status(2, k, 0.5))))
seeds["fluid_packed_two_windows"] = bytes([24]) + s
cut = packed((Header(T.WINDOW, window=2, t=1.0, dT=0.5), b""),
             (Header(T.FIELD, window=2, t=1.0, dT=0.5, array=0, total=4, chunk_count=1), doubles(4)))
seeds["fluid_packed_truncated"] = bytes([24]) + s + record(cut[:-8])
unflagged = bytearray(cut)
unflagged[76] = 0
seeds["fluid_packed_missing_flag"] = bytes([24]) + record(bytes(unflagged))
# Bodies on their own (flags 0): the whole input after the flags byte goes to every body decoder.
block = CartesianBlock((0, 0, 0), (0.5, 0.5, 0.5), (2, 2, 1))
seeds["hello_body"] = bytes([0]) + wire.encode_hello(
    1, 1, "toy", "0.1", "host", 42, 1 << 20, ["status", "scheme:serial"], catalogue.fields("gas_temperature"),
    catalogue.reads("heat_source") + catalogue.reads("vapour_source", required=False), block)
seeds["hello_body_cloud"] = bytes([0]) + wire.encode_hello(
    1, 3, "x", "", "", 1, 4096, [], [], [], CellCloud(np.zeros((2, 3)), np.ones(2)))
w = wire.Writer()
w.u16(1)
for t in ("kiln-particles", "0.1", "host"):
    w.str(t)
w.u32(7)
w.u32(1 << 20)
w.u8(2)
for v in (1.0, 10.0, 600.0):
    w.f64(v)
for specs in (catalogue.fields("heat_source"), catalogue.fields("gas_velocity", "gas_temperature")):
    w.u16(len(specs))
    for f in specs:
        wire.put_spec(w, f)
seeds["welcome_body"] = bytes([0]) + w.bytes()
seeds["reject_body"] = bytes([0]) + wire.encode_reject(3, "the fluid role is taken")
seeds["status_body"] = bytes([0]) + wire.encode_status(3, 12, -1.0)
seeds["goodbye_body"] = bytes([0]) + wire.encode_goodbye(5, "run complete")

os.makedirs(here, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
print(f"{len(seeds)} seeds in {here}")
