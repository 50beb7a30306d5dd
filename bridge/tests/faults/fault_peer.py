#!/usr/bin/python3
"""A misbehaving peer for the fault tests: speaks the wire protocol by hand (pyzmq + kiln_bridge.wire)
and breaks it in one chosen way. Exits 0 when the side under test answered as PROTOCOL.md says
(REJECT or ABORT with the expected code), 1 otherwise, so a test checks both ends.

As a fluid (connects):   fault_peer.py fluid ENDPOINT MODE [--block ...] [--bad FIELD=VALUE]
  wrong-version missing-field garbage-hello duplicate            -> expects REJECT
  hello-version-77 (header version 77, body 1..1), hello-iteration-3 -> expects REJECT (malformed)
  field-version-2: a version-1 session, then FIELD in version 2   -> expects ABORT (version mismatch)
  cells-with-window: CELLS with window = 5 (a field it does not use) -> expects ABORT (malformed)
  Every REJECT must carry the controller's highest version in its header (PROTOCOL.md section 2).
  wrong-length truncated-header truncated-payload oversized-frame
  garbage sequence-gap                                            -> expects ABORT (after WINDOW 0)
  silent status-only                                              -> expects ABORT (peer lost / stall)
  runaway: after WINDOW 0 only STATUS "computing window 0, 25 % done", never more
                                                                  -> expects ABORT (stall: no progress)
  bad-value: a correct fluid writing every gas field of the catalogue, until window
    --bad-window (1), where --bad FIELD=VALUE (e.g. gas_temperature=nan) is sent in cell --bad-cell (4) -> expects ABORT (bad value)
  huge-frame: an 8 MiB FIELD in one frame after WINDOW 0: above every receiver's ZMQ_MAXMSGSIZE,
    libzmq drops the connection (no answer can come; exits 0 once sent)
As a controller (binds):  fault_peer.py controller ENDPOINT MODE [--bad FIELD=VALUE]
  garbage-welcome wrong-length silent                             -> expects ABORT from the fluid
  bad-value: a correct controller that welcomes whatever the fluid offers, until window
    --bad-window (1), where --bad FIELD=VALUE (e.g. heat_source=nan) is sent in cell --bad-cell (4)   -> expects ABORT (bad value)
  heat-runaway: sources of 1e12 W/m3 heat everywhere              -> expects ABORT (local failure)
  stuck: after the fluid's fields of window 0 only STATUS "computing window 0, 50 % done"
                                                                  -> expects ABORT (stall: no progress)
  small-maxmsgsize: ZMQ_MAXMSGSIZE 1000 bytes but max_frame_bytes 4 MiB in WELCOME, so libzmq drops
    the fluid's cells frame (exits 0 after 3 s)
  exit-after-hello: takes the HELLO and exits without an answer (exits 0)
"""
import argparse
import math
import os
import socket
import sys
import time

import numpy as np
import zmq

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "python"))
from kiln_bridge import CartesianBlock, catalogue, wire  # noqa: E402
from kiln_bridge.errors import ErrorCode  # noqa: E402
from kiln_bridge.wire import Header, MessageType  # noqa: E402

NX, NY, NZ = 16, 12, 10
CELLS = NX * NY * NZ
EXPECT = {
    "wrong-version": (MessageType.REJECT, ErrorCode.VERSION_MISMATCH),
    "missing-field": (MessageType.REJECT, ErrorCode.MISSING_FIELD),
    "garbage-hello": (MessageType.REJECT, ErrorCode.MALFORMED_MESSAGE),
    "duplicate": (MessageType.REJECT, ErrorCode.DUPLICATE_ROLE),
    "wrong-length": (MessageType.ABORT, ErrorCode.BAD_ARRAY),
    "truncated-header": (MessageType.ABORT, ErrorCode.MALFORMED_MESSAGE),
    "truncated-payload": (MessageType.ABORT, ErrorCode.MALFORMED_MESSAGE),
    "oversized-frame": (MessageType.ABORT, ErrorCode.FRAME_TOO_LARGE),
    "garbage": (MessageType.ABORT, ErrorCode.MALFORMED_MESSAGE),
    "sequence-gap": (MessageType.ABORT, ErrorCode.MALFORMED_MESSAGE),
    "silent": (MessageType.ABORT, ErrorCode.PEER_LOST),
    "status-only": (MessageType.ABORT, ErrorCode.STALL_TIMEOUT),
    "garbage-welcome": (MessageType.ABORT, ErrorCode.MALFORMED_MESSAGE),
    "runaway": (MessageType.ABORT, ErrorCode.STALL_TIMEOUT),
    "hello-version-77": (MessageType.REJECT, ErrorCode.MALFORMED_MESSAGE),
    "hello-iteration-3": (MessageType.REJECT, ErrorCode.MALFORMED_MESSAGE),
    "field-version-2": (MessageType.ABORT, ErrorCode.VERSION_MISMATCH),
    "cells-with-window": (MessageType.ABORT, ErrorCode.MALFORMED_MESSAGE),
    "stuck": (MessageType.ABORT, ErrorCode.STALL_TIMEOUT),
    "bad-value": (MessageType.ABORT, ErrorCode.BAD_VALUE),
    "heat-runaway": (MessageType.ABORT, ErrorCode.LOCAL_FAILURE),
}
BAD_CELL = 4
# Values of a plausible gas (and of no sources) for the modes that act as a correct peer.
GOOD = {"gas_velocity": (0.5, 0.0, 0.0), "gas_pressure_gradient": (0.0, 0.0, 0.0), "gas_temperature": 373.15,
        "vapour_mass_fraction": 0.006, "gas_density": 0.946, "gas_viscosity": 2.2e-5, "gas_pressure": 101325.0}


class Raw:
    """One socket, numbered messages, decoded answers."""

    def __init__(self, kind, endpoint, maxmsgsize=-1):
        self.ctx = zmq.Context()
        self.sock = self.ctx.socket(zmq.DEALER if kind == "fluid" else zmq.ROUTER)
        self.sock.setsockopt(zmq.LINGER, 1000)
        self.sock.setsockopt(zmq.MAXMSGSIZE, maxmsgsize)
        (self.sock.connect if kind == "fluid" else self.sock.bind)(endpoint)
        self.seq = 0
        self.rid = None

    def send(self, header, payload=b"", numbered=True):
        if numbered:
            self.seq += 1
        header.sequence = self.seq if header.sequence == 0 else header.sequence
        if header.payload_bytes == 0:
            header.payload_bytes = len(payload)
        self.frames([header.encode()] + ([payload] if len(payload) else []))

    def frames(self, frames):
        self.sock.send_multipart(([self.rid] if self.rid else []) + list(frames))

    def recv(self, timeout_s, skip_status=True):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if not self.sock.poll(int(max(0.0, deadline - time.monotonic()) * 1000) + 1):
                continue
            frames = self.sock.recv_multipart()
            if self.rid is None and self.sock.type == zmq.ROUTER:
                self.rid = frames[0]
            if self.sock.type == zmq.ROUTER:
                frames = frames[1:]
            h = wire.decode_header(frames[0], len(frames[1]) if len(frames) > 1 else None, 1 << 30, 0, 0xFFFF)
            if skip_status and h.type == MessageType.STATUS:
                continue
            return h, (frames[1] if len(frames) > 1 else b"")
        return None, b""


def block(spec=None):
    """The toy block, or "ox,oy,oz,sx,sy,sz,nx,ny,nz" (no solid cells)."""
    if spec:
        v = [float(x) for x in spec.split(",")]
        return CartesianBlock(v[0:3], v[3:6], [int(n) for n in v[6:9]])
    i = np.arange(CELLS)
    return CartesianBlock((0, 0, 0), (0.5, 0.25, 0.125), (NX, NY, NZ), (i % 11 == 0).astype(np.uint8))


def hello(reads_extra=(), versions=(1, 1), cells=None, writes=None, reads=None):
    if reads is None:
        reads = catalogue.reads("heat_source") + catalogue.reads("solid_volume_fraction", required=False)
        reads += catalogue.reads(*reads_extra)
    writes = catalogue.fields("gas_temperature", "gas_velocity") if writes is None else writes
    return wire.encode_hello(versions[0], versions[1], "fault-peer", "", socket.gethostname(), os.getpid(), 1 << 22,
                             ["status", "scheme:serial", "scheme:parallel"], writes, reads,
                             block() if cells is None else cells)


def report(kind, code, reason, mode):
    want_kind, want_code = EXPECT[mode]
    ok = kind == want_kind and code == want_code
    print(f"fault_peer {mode}: got {kind.name if kind else 'nothing'} {getattr(code, 'name', code or '')}: {reason}")
    return 0 if ok else 1


def parse_bad(args):
    """--bad gas_temperature=nan --bad-cell 4 -> ("gas_temperature", nan, 4)."""
    name, _, value = args.bad.partition("=")
    return name, float(value), args.bad_cell


def field_values(spec, cells, value, bad=None):
    """One window's array of `spec`: `value` everywhere (a number or a vector), and bad = (name, v, cell)
    in the first component of that cell when it names this field."""
    v = np.asarray(value, dtype="<f8").reshape(-1)
    a = np.tile(v if v.size == spec.components else np.repeat(v, spec.components), cells)
    if bad is not None and bad[0] == spec.name:
        a[bad[2] * spec.components] = bad[1]
    return a


def send_field(raw, h, fid, values):
    raw.send(Header(MessageType.FIELD, window=h.window, t=h.t, dT=h.dT, array=fid, total=values.size, chunk_count=1),
             values.tobytes())


def answer(raw, mode, timeout_s=8.0):
    """Waits for REJECT or ABORT and reports it."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        h, body = raw.recv(deadline - time.monotonic())
        if h is None:
            break
        if h.type == MessageType.REJECT:
            code, reason, _, vmax = wire.decode_reject(body)
            if h.version != vmax or h.version != wire.PROTOCOL_VERSION_MAX:
                return report(None, None, f"REJECT with header version {h.version}, body max {vmax}: the header "
                              "must carry the rejecting side's highest version", mode)
            return report(MessageType.REJECT, code, reason, mode)
        if h.type == MessageType.ABORT:
            _, _, code, reason = wire.decode_abort(body)
            return report(MessageType.ABORT, code, reason, mode)
    return report(None, None, "no REJECT or ABORT", mode)


def as_fluid(endpoint, mode, args):
    if mode == "bad-value":
        return correct_fluid(endpoint, args)
    raw = Raw("fluid", endpoint)
    if mode == "garbage-hello":
        raw.frames([os.urandom(80), os.urandom(64)])
        return answer(raw, mode)
    if mode == "wrong-version":
        raw.send(Header(MessageType.HELLO, version=9), hello(versions=(7, 9)))
        return answer(raw, mode)
    if mode == "missing-field":
        raw.send(Header(MessageType.HELLO), hello(reads_extra=("drag_coefficient",)))
        return answer(raw, mode)
    if mode == "hello-version-77":
        raw.send(Header(MessageType.HELLO, version=77), hello())
        return answer(raw, mode)
    if mode == "hello-iteration-3":
        raw.send(Header(MessageType.HELLO, iteration=3), hello())
        return answer(raw, mode)
    raw.send(Header(MessageType.HELLO), hello())
    if mode == "duplicate":
        return answer(raw, mode)
    h, body = raw.recv(8.0)
    if h is None or h.type != MessageType.WELCOME:
        return report(None, None, f"no WELCOME ({h})", mode)
    welcome = wire.decode_welcome(body)
    raw.send(Header(MessageType.CELLS, array=0, total=CELLS, chunk_count=1, window=5 if mode == "cells-with-window" else 0),
             bytes(block().solid))
    if mode == "cells-with-window":
        return answer(raw, mode)
    h, _ = raw.recv(8.0)
    if h is None or h.type != MessageType.WINDOW:
        return report(None, None, f"no WINDOW ({h})", mode)
    field = dict(type=MessageType.FIELD, window=h.window, t=h.t, dT=h.dT, array=0, chunk_count=1)
    values = np.arange(CELLS, dtype="<f8").tobytes()
    if mode == "wrong-length":
        raw.send(Header(total=CELLS - 1, **field), values[:-8])
    elif mode == "truncated-header":
        raw.frames([Header(total=CELLS, **field).encode()[:40], values])
    elif mode == "truncated-payload":
        raw.send(Header(total=CELLS, payload_bytes=len(values), **field), values[:-8])
    elif mode == "oversized-frame":
        big = bytes(welcome.max_frame_bytes + 8)
        raw.send(Header(total=len(big) // 8, **field), big)
    elif mode == "garbage":
        raw.frames([os.urandom(80)])
    elif mode == "field-version-2":
        raw.send(Header(version=2, total=CELLS, **field), values)
    elif mode == "sequence-gap":
        raw.seq += 1
        raw.send(Header(total=CELLS, **field), values)
    elif mode == "silent":
        pass  # stay connected, send nothing, not even STATUS
    elif mode == "huge-frame":
        big = np.zeros((8 << 20) // 8, dtype="<f8").tobytes()
        raw.send(Header(total=len(big) // 8, **field), big)
        time.sleep(2.0)  # libzmq hands the frame over; the receiver then drops the connection
        print("fault_peer huge-frame: sent an 8 MiB FIELD in one frame")
        return 0
    elif mode == "runaway":
        return status_forever(raw, h.window, 0.25, mode)
    elif mode == "status-only":
        # progress -1 (not measured): only the stall timeout can end this
        return status_forever(raw, h.window, -1.0, mode)
    return answer(raw, mode, 10.0)


def status_forever(raw, window, progress, mode, timeout_s=15.0):
    """STATUS "computing `window`" with a progress that never moves, until the peer ABORTs."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        raw.send(Header(MessageType.STATUS, sequence=raw.seq), wire.encode_status(2, window, progress), numbered=False)
        a, body = raw.recv(0.2)
        if a is not None and a.type == MessageType.ABORT:
            _, _, code, reason = wire.decode_abort(body)
            return report(MessageType.ABORT, code, reason, mode)
    return report(None, None, "no ABORT", mode)


def correct_fluid(endpoint, args):
    """A fluid that writes every gas field of the catalogue with plausible values and reads every source,
    until window 1, where it sends args.bad; then it waits for the controller's ABORT."""
    cells = block(args.block)
    writes = [catalogue.field(n) for n in GOOD]
    reads = catalogue.reads(*[n for n, e in catalogue.CATALOGUE.items() if e[2] == "particles_to_fluid"], required=False)
    raw = Raw("fluid", endpoint)
    raw.send(Header(MessageType.HELLO), hello(cells=cells, writes=writes, reads=reads))
    h, body = raw.recv(10.0)
    if h is None or h.type != MessageType.WELCOME:
        return report(None, None, f"no WELCOME ({h})", "bad-value")
    welcome = wire.decode_welcome(body)
    raw.send(Header(MessageType.CELLS, array=0, total=cells.cells, chunk_count=1), bytes(cells.solid))
    bad = parse_bad(args)
    while True:
        h, body = raw.recv(20.0)
        if h is None or h.type in (MessageType.ABORT, MessageType.GOODBYE):
            break
        if h.type != MessageType.WINDOW:
            continue  # the controller's fields: nothing to check here
        for fid, spec in enumerate(welcome.fluid_writes):
            send_field(raw, h, fid, field_values(spec, cells.cells, GOOD[spec.name], bad if h.window == args.bad_window else None))
    if h is not None and h.type == MessageType.ABORT:
        _, _, code, reason = wire.decode_abort(body)
        return report(MessageType.ABORT, code, reason, "bad-value")
    if h is not None and h.type == MessageType.GOODBYE:  # the controller took the bad value and finished
        raw.send(Header(MessageType.GOODBYE), wire.encode_goodbye(h.window, "fault peer done"))
        time.sleep(0.5)
        return report(None, None, "the controller took the bad value and said GOODBYE", "bad-value")
    return report(None, None, f"no ABORT ({h})", "bad-value")


def as_controller(endpoint, mode, args):
    raw = Raw("controller", endpoint, 1000 if mode == "small-maxmsgsize" else -1)
    h, body = raw.recv(10.0)
    if h is None or h.type != MessageType.HELLO:
        return report(None, None, f"no HELLO ({h})", mode)
    if mode == "garbage-welcome":
        raw.frames([os.urandom(80)])
        return answer(raw, mode)
    if mode == "exit-after-hello":
        print("fault_peer exit-after-hello: got HELLO, leaving without an answer")
        return 0  # the socket closes with the process
    if mode == "small-maxmsgsize":
        _, writes, reads = decode_hello(body)
        raw.send(Header(MessageType.WELCOME), welcome([r.field for r in reads], writes, 4 << 20))
        time.sleep(3.0)  # the fluid's cells (1920 bytes > 1000) make libzmq drop the connection
        print("fault_peer small-maxmsgsize: sent WELCOME, ZMQ_MAXMSGSIZE 1000 bytes")
        return 0
    if mode in ("bad-value", "heat-runaway", "stuck"):
        return correct_controller(raw, decode_hello(body), mode, args)
    w = wire.Writer()
    w.u16(1)
    for s in ("fault-controller", "", "localhost"):
        w.str(s)
    w.u32(os.getpid())
    w.u32(1 << 22)
    w.u8(1)
    for v in (0.2, 2.0, 4.0):
        w.f64(v)
    for specs in (catalogue.fields("heat_source", "solid_volume_fraction"),
                  catalogue.fields("gas_temperature", "gas_velocity")):
        w.u16(len(specs))
        for f in specs:
            wire.put_spec(w, f)
    raw.send(Header(MessageType.WELCOME), w.bytes())
    h, _ = raw.recv(8.0)  # the cells
    if mode == "silent":
        return silent_controller(raw)
    raw.send(Header(MessageType.WINDOW, window=0, t=0.0, dT=0.5))
    h, _ = raw.recv(8.0)  # gas_temperature
    values = np.zeros(CELLS - 1, dtype="<f8").tobytes()
    raw.send(Header(MessageType.FIELD, window=0, t=0.0, dT=0.5, array=0, total=CELLS - 1, chunk_count=1), values)
    return answer(raw, "wrong-length" if mode == "wrong-length" else mode)


def decode_hello(body):
    """(cells, writes, reads) of a HELLO: what a controller needs to welcome it."""
    r = wire.Reader(body, "HELLO")
    r.u16(), r.u16(), r.u8(), r.str(), r.str(), r.str(), r.u32(), r.u32()
    [r.str() for _ in range(r.count(2))]
    writes = wire.get_specs(r)
    reads = []
    for _ in range(r.count(wire.MIN_SPEC_BYTES + 1)):
        reads.append(wire.FieldRead(wire.get_spec(r), r.u8() == 1))
    kind, cells = r.u8(), r.u64()
    return cells, writes, reads


def welcome(controller_writes, fluid_writes, max_frame=1 << 22):
    w = wire.Writer()
    w.u16(1)
    for s in ("fault-controller", "", socket.gethostname()):
        w.str(s)
    w.u32(os.getpid())
    w.u32(max_frame)
    w.u8(1)  # serial
    for v in (0.2, 2.0, 4.0):
        w.f64(v)
    for specs in (controller_writes, fluid_writes):
        w.u16(len(specs))
        for f in specs:
            wire.put_spec(w, f)
    return w.bytes()


def correct_controller(raw, hello_fields, mode, args):
    """Welcomes every field the fluid offers and reads, then runs windows of 0.05 s: zero sources
    except args.bad in window 1 (bad-value) or 1e12 W/m3 heat (heat-runaway)."""
    cells, writes, reads = hello_fields
    sources = [r.field for r in reads]
    raw.send(Header(MessageType.WELCOME), welcome(sources, writes))
    bad = parse_bad(args) if mode == "bad-value" else None
    while True:  # the cells first (PROTOCOL.md section 7)
        h, body = raw.recv(10.0)
        if h is None or h.type == MessageType.ABORT:
            return answer_of(h, body, mode)
        if h.type == MessageType.CELLS and h.chunk_index + 1 == h.chunk_count:
            break
    for k in range(1000):
        raw.send(Header(MessageType.WINDOW, window=k, t=0.05 * k, dT=0.05))
        got = 0
        while got < len(writes):  # the fluid's fields
            h, body = raw.recv(10.0)
            if h is None or h.type == MessageType.ABORT:
                return answer_of(h, body, mode)
            got += h.type == MessageType.FIELD and h.chunk_index + 1 == h.chunk_count
        if mode == "stuck":
            return status_forever(raw, k, 0.5, mode)
        for fid, spec in enumerate(sources):
            value = 1e12 if (mode == "heat-runaway" and spec.name == "heat_source") else 0.0
            a = field_values(spec, cells, value, bad if k == args.bad_window else None)
            send_field(raw, Header(MessageType.FIELD, window=k, t=0.05 * k, dT=0.05), fid, a)
    return report(None, None, "no ABORT in 1000 windows", mode)


def answer_of(h, body, mode):
    if h is not None and h.type == MessageType.ABORT:
        _, _, code, reason = wire.decode_abort(body)
        return report(MessageType.ABORT, code, reason, mode)
    return report(None, None, f"no ABORT ({h})", mode)


def silent_controller(raw):
    # Send nothing at all: the fluid must give up (peer lost) after the WELCOME's peer_timeout_s.
    h, body = raw.recv(10.0)
    if h is not None and h.type == MessageType.ABORT:
        _, _, code, reason = wire.decode_abort(body)
        return report(MessageType.ABORT, code, reason, "silent")
    return report(None, None, "no ABORT", "silent")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("role", choices=("fluid", "controller"))
    ap.add_argument("endpoint")
    ap.add_argument("mode")
    ap.add_argument("--block", help="ox,oy,oz,sx,sy,sz,nx,ny,nz (default: the toy block)")
    ap.add_argument("--bad", default="gas_temperature=nan", help="FIELD=VALUE sent in cell 4 (bad-value)")
    ap.add_argument("--bad-window", type=int, default=1, help="the window of --bad")
    ap.add_argument("--bad-cell", type=int, default=BAD_CELL, help="the cell of --bad")
    a = ap.parse_args()
    sys.exit(as_fluid(a.endpoint, a.mode, a) if a.role == "fluid" else as_controller(a.endpoint, a.mode, a))
