#!/usr/bin/python3
"""A misbehaving peer for the fault tests: speaks the wire protocol by hand (pyzmq + kiln_bridge.wire)
and breaks it in one chosen way. Exits 0 when the side under test answered as PROTOCOL.md says
(REJECT or ABORT with the expected code), 1 otherwise, so a test checks both ends.

As a fluid (connects):   fault_peer.py fluid ENDPOINT MODE
  wrong-version missing-field garbage-hello duplicate            -> expects REJECT
  wrong-length truncated-header truncated-payload oversized-frame
  garbage sequence-gap                                            -> expects ABORT (after WINDOW 0)
  silent status-only                                              -> expects ABORT (peer lost / stall)
As a controller (binds):  fault_peer.py controller ENDPOINT MODE
  garbage-welcome wrong-length silent                             -> expects ABORT from the fluid
"""
import os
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
}


class Raw:
    """One socket, numbered messages, decoded answers."""

    def __init__(self, kind, endpoint):
        self.ctx = zmq.Context()
        self.sock = self.ctx.socket(zmq.DEALER if kind == "fluid" else zmq.ROUTER)
        self.sock.setsockopt(zmq.LINGER, 1000)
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


def block():
    i = np.arange(CELLS)
    return CartesianBlock((0, 0, 0), (0.5, 0.25, 0.125), (NX, NY, NZ), (i % 11 == 0).astype(np.uint8))


def hello(reads_extra=(), versions=(1, 1)):
    reads = catalogue.reads("heat_source") + catalogue.reads("solid_volume_fraction", required=False)
    reads += catalogue.reads(*reads_extra)
    return wire.encode_hello(versions[0], versions[1], "fault-peer", "", "localhost", os.getpid(), 1 << 22,
                             ["status", "scheme:serial", "scheme:parallel"],
                             catalogue.fields("gas_temperature", "gas_velocity"), reads, block())


def report(kind, code, reason, mode):
    want_kind, want_code = EXPECT[mode]
    ok = kind == want_kind and code == want_code
    print(f"fault_peer {mode}: got {kind.name if kind else 'nothing'} {code.name if code else ''}: {reason}")
    return 0 if ok else 1


def answer(raw, mode, timeout_s=8.0):
    """Waits for REJECT or ABORT and reports it."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        h, body = raw.recv(deadline - time.monotonic())
        if h is None:
            break
        if h.type == MessageType.REJECT:
            code, reason, _, _ = wire.decode_reject(body)
            return report(MessageType.REJECT, code, reason, mode)
        if h.type == MessageType.ABORT:
            _, _, code, reason = wire.decode_abort(body)
            return report(MessageType.ABORT, code, reason, mode)
    return report(None, None, "no REJECT or ABORT", mode)


def as_fluid(endpoint, mode):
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
    raw.send(Header(MessageType.HELLO), hello())
    if mode == "duplicate":
        return answer(raw, mode)
    h, body = raw.recv(8.0)
    if h is None or h.type != MessageType.WELCOME:
        return report(None, None, f"no WELCOME ({h})", mode)
    welcome = wire.decode_welcome(body)
    raw.send(Header(MessageType.CELLS, array=0, total=CELLS, chunk_count=1), bytes(block().solid))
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
    elif mode == "sequence-gap":
        raw.seq += 1
        raw.send(Header(total=CELLS, **field), values)
    elif mode == "silent":
        pass  # stay connected, send nothing, not even STATUS
    elif mode == "status-only":
        deadline = time.monotonic() + 8.0
        while time.monotonic() < deadline:
            raw.send(Header(MessageType.STATUS, sequence=raw.seq), wire.encode_status(2, h.window, 0.5), numbered=False)
            a, body = raw.recv(0.2)
            if a is not None and a.type == MessageType.ABORT:
                _, _, code, reason = wire.decode_abort(body)
                return report(MessageType.ABORT, code, reason, mode)
        return report(None, None, "no ABORT", mode)
    return answer(raw, mode, 10.0)


def as_controller(endpoint, mode):
    raw = Raw("controller", endpoint)
    h, body = raw.recv(10.0)
    if h is None or h.type != MessageType.HELLO:
        return report(None, None, f"no HELLO ({h})", mode)
    if mode == "garbage-welcome":
        raw.frames([os.urandom(80)])
        return answer(raw, mode)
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


def silent_controller(raw):
    # Send nothing at all: the fluid must give up (peer lost) after the WELCOME's peer_timeout_s.
    h, body = raw.recv(10.0)
    if h is not None and h.type == MessageType.ABORT:
        _, _, code, reason = wire.decode_abort(body)
        return report(MessageType.ABORT, code, reason, "silent")
    return report(None, None, "no ABORT", "silent")


if __name__ == "__main__":
    role, endpoint, mode = sys.argv[1:4]
    sys.exit(as_fluid(endpoint, mode) if role == "fluid" else as_controller(endpoint, mode))
