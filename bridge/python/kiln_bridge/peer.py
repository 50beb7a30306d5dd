"""The fluid role of the kiln bridge in pure Python (numpy + pyzmq).

One I/O thread owns the DEALER socket: it answers ZMTP heartbeats (libzmq), sends STATUS while the
solver computes, checks every message from the controller (sequence, state machine, array lengths)
and notices a lost controller, so a Python fluid never hangs (PROTOCOL.md section 9).

    from kiln_bridge import FluidPeer, CartesianBlock, catalogue
    with FluidPeer("ipc:///run/dir/kiln-bridge.sock", code_name="my-fluid") as bridge:
        bridge.connect(writes=catalogue.fields("gas_temperature"), reads=catalogue.reads("heat_source"),
                       cells=CartesianBlock(origin, spacing, counts))
        while (w := bridge.next_window()) is not None:
            bridge.send({"gas_temperature": T})
            src = bridge.receive()            # dict of numpy arrays, (n,) or (n, components)
            T += w.dT * src["heat_source"] / rho_cp
"""
import collections
import itertools
import math
import os
import queue
import socket
import sys
import threading
import time
from dataclasses import dataclass

import numpy as np
import zmq
from zmq.utils.monitor import recv_monitor_message

from . import catalogue, wire
from .errors import BridgeError, ErrorCode, code_text
from .wire import Header, MessageType, PeerState, Role, Scheme

_wake_ids = itertools.count()


def _resolved_endpoint(endpoint, endpoint_file, timeout_s):
    """"tcp://host:*": the port the controller got, read from its endpoint file (one line, the
    endpoint it bound), waiting up to timeout_s for the file (PROTOCOL.md section 1)."""
    if not (endpoint.startswith("tcp://") and endpoint.endswith(":*")):
        return endpoint
    if not endpoint_file:
        raise BridgeError(ErrorCode.BAD_SETTINGS, "", f"'{endpoint}': a fluid needs the port the controller got; it "
                          "reads it from the controller's endpoint file (endpoint_file=), or give the port")
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            line = open(endpoint_file).readline().strip()
        except OSError:
            line = ""
        if line.startswith("tcp://") and ":" in line[6:]:
            return endpoint[:-1] + line.rsplit(":", 1)[1]
        if time.monotonic() >= deadline:
            raise BridgeError(ErrorCode.CONNECT_TIMEOUT, "", f"'{endpoint}' has no port, and no controller wrote the "
                              f"one it got to '{endpoint_file}' within {timeout_s} s")
        time.sleep(0.05)


def _process_state(pid):
    """"gone", "stopped", "running" or "unknown" for a process of this machine (/proc/<pid>/stat)."""
    if not pid:
        return "unknown"
    try:
        stat = open(f"/proc/{pid}/stat").read()
    except OSError:
        return "gone"
    letter = stat[stat.rfind(")") + 2:stat.rfind(")") + 3]
    return "gone" if letter in ("Z", "X") else "stopped" if letter in ("T", "t") else "running"
_PACK_BELOW = 4096        # payloads below this many bytes go into packed frames (version 2)
_PACK_MAX_MESSAGES = 15   # so a packed frame stays below 64 KiB


@dataclass(frozen=True)
class Window:
    index: int
    t: float
    dT: float
    iteration: int = 0


@dataclass
class Schema:
    version: int
    scheme: Scheme
    controller_writes: list
    fluid_writes: list
    liveness: wire.Liveness


class Fields(dict):
    """Fields received in one window: name -> numpy array ((n,) or (n, components), read-only)."""

    def __init__(self, window, arrays):
        super().__init__(arrays)
        self.window = window


@dataclass(frozen=True)
class _View:
    """A record's payload in a packed frame, shaped like a received zmq.Frame (.buffer)."""
    buffer: memoryview


class _Inbound:
    """What the fluid accepts from the controller after WELCOME (mirror of wire::Inbound)."""

    def __init__(self, schema, layout):
        self.specs = schema.controller_writes
        self.layout = layout
        self.cells = layout.cells
        self.expected = 2
        self.window = None
        self.fields_done = True
        self.field = 0
        self.chunks = None
        self.parts = []
        self.arrays = {}

    def unexpected(self, h, why):
        raise BridgeError(ErrorCode.UNEXPECTED_MESSAGE, "", f"unexpected {h.type.name}: {why}")

    def accept(self, h, payload):
        if h.type == MessageType.STATUS:
            if h.sequence + 1 != self.expected:
                wire.malformed(f"STATUS after message {h.sequence} but {self.expected - 1} messages arrived")
            return ("status", wire.decode_status(payload.buffer if payload is not None else b""))
        if h.sequence != self.expected:
            wire.malformed(f"{h.type.name} with sequence number {h.sequence}, expected {self.expected} "
                           "(lost, duplicated or reordered message)")
        self.expected += 1
        body = payload.buffer if payload is not None else b""
        if h.type == MessageType.ABORT:
            return ("abort", wire.decode_abort(body))
        if h.type == MessageType.WINDOW:
            if not self.fields_done:
                self.unexpected(h, f"window {h.window} opened before the controller's fields of window "
                                   f"{self.window.index} were complete")
            if not h.dT > 0:
                self.unexpected(h, f"window {h.window} with dT = {h.dT} (must be > 0)")
            if self.window is not None and h.window != self.window.index + 1:
                self.unexpected(h, f"window {h.window} after window {self.window.index} (windows advance by one)")
            if h.iteration:
                raise BridgeError(ErrorCode.UNSUPPORTED, "", "window iterations are not part of protocol version 1")
            self.window = Window(h.window, h.t, h.dT, h.iteration)
            self.field, self.chunks, self.parts, self.arrays = 0, None, [], {}
            self.fields_done = not self.specs
            return ("window", self.window)
        if h.type == MessageType.FIELD:
            return self.accept_field(h, payload)
        if h.type == MessageType.GOODBYE:
            if not self.fields_done:
                self.unexpected(h, f"GOODBYE in the middle of the fields of window {self.window.index}")
            return ("goodbye", wire.decode_goodbye(body))
        self.unexpected(h, "not allowed after the handshake")

    def accept_field(self, h, payload):
        if self.window is None:
            self.unexpected(h, "no window is open")
        if self.fields_done:
            self.unexpected(h, f"all fields of window {self.window.index} have arrived already")
        w = self.window
        if (h.window, h.t, h.dT, h.iteration) != (w.index, w.t, w.dT, w.iteration):
            raise BridgeError(ErrorCode.BAD_ARRAY, "", f"FIELD for window {h.window} but window {w.index} is open")
        if h.array != self.field:
            raise BridgeError(ErrorCode.BAD_ARRAY, "", f"field id {h.array} where field {self.field} "
                              f"('{self.specs[self.field].name}') was due: fields come in schema order")
        spec = self.specs[self.field]
        if self.chunks is None:
            self.chunks = wire.ChunkSequence(f"field '{spec.name}' ({self.cells} cells x {spec.components})",
                                             self.cells * spec.components, 8)
        self.chunks.accept(h)
        if payload is not None:
            part = np.frombuffer(payload.buffer, dtype="<f8")
            catalogue.check_values(spec, part, h.offset, self.layout, w.index, "sent")
            self.parts.append((h.offset, part))
        if not self.chunks.complete:
            return None
        if len(self.parts) == 1:
            values = self.parts[0][1]  # a read-only view on the received frame: no copy
        else:
            values = np.empty(self.chunks.total, dtype="<f8")
            for offset, part in self.parts:
                values[offset:offset + part.size] = part
        if spec.components > 1:
            values = values.reshape(-1, spec.components)
        self.arrays[spec.name] = values
        self.chunks, self.parts = None, []
        self.field += 1
        if self.field < len(self.specs):
            return None
        self.fields_done = True
        return ("fields", Fields(self.window, self.arrays))


class FluidPeer:
    def __init__(self, endpoint, *, code_name="python-fluid", code_version="", connect_timeout_s=60.0,
                 exit_grace_s=5.0, max_frame_bytes=4 << 20, schemes=(Scheme.SERIAL, Scheme.PARALLEL),
                 heartbeat_s=1.0, peer_timeout_s=10.0, version_min=wire.PROTOCOL_VERSION_MIN,
                 version_max=wire.PROTOCOL_VERSION_MAX, curve_server_key=None, curve_public_key=None,
                 curve_secret_key=None, progress_timeout_s=120.0, endpoint_file=None):
        self.endpoint = _resolved_endpoint(endpoint, endpoint_file, connect_timeout_s)
        self.code_name, self.code_version = code_name, code_version
        self.connect_timeout_s, self.exit_grace_s = connect_timeout_s, exit_grace_s
        self.progress_timeout_s = progress_timeout_s
        self.max_frame_bytes = int(max_frame_bytes)
        self.schemes = [Scheme(s) for s in schemes]
        self.version_min, self.version_max = version_min, version_max
        self.schema = None
        self.peer = f"the controller at {endpoint}"
        self._cells = 0
        self._chunk_bytes = self.max_frame_bytes
        self._writes = []
        self._window = None
        self._sent = self._received = True
        self._connected = self._finished = False
        self._live = wire.Liveness(heartbeat_s, peer_timeout_s)
        self._curve = bool(curve_server_key)
        self._controller = (0, "")  # pid, host from WELCOME
        self._peer_max_frame = 0

        self._ctx = zmq.Context(1)
        s = self._ctx.socket(zmq.DEALER)
        s.setsockopt(zmq.LINGER, 1000)
        s.setsockopt(zmq.MAXMSGSIZE, self.max_frame_bytes + 65536)
        s.setsockopt(zmq.HEARTBEAT_IVL, int(heartbeat_s * 1000))
        s.setsockopt(zmq.HEARTBEAT_TIMEOUT, int(peer_timeout_s * 1000))
        # libzmq caps the TTL at 6553.5 s: above it no TTL (0), HEARTBEAT_TIMEOUT alone (PROTOCOL.md 1)
        ttl = int(round(peer_timeout_s * 1000))
        s.setsockopt(zmq.HEARTBEAT_TTL, ttl if ttl <= 6553500 else 0)
        if curve_server_key:
            if not (curve_public_key and curve_secret_key):
                curve_public_key, curve_secret_key = (k.decode() for k in zmq.curve_keypair())
            s.curve_serverkey = curve_server_key.encode()
            s.curve_publickey = curve_public_key.encode()
            s.curve_secretkey = curve_secret_key.encode()
        if not (endpoint.startswith("ipc://") or endpoint.startswith("tcp://")):
            raise BridgeError(ErrorCode.BAD_SETTINGS, "", f"endpoint '{endpoint}': use ipc://<path> or tcp://<host>:<port>")
        self._monitor = s.get_monitor_socket()
        s.connect(self.endpoint)
        self._sock = s
        address = f"inproc://kiln-bridge-wake-{next(_wake_ids)}"
        self._wake_in = self._ctx.socket(zmq.PAIR)
        self._wake_in.bind(address)
        self._wake_out = self._ctx.socket(zmq.PAIR)
        self._wake_out.connect(address)

        self._lock = threading.Condition()
        self._outgoing = collections.deque()
        self._unflushed = 0
        self._events = queue.Queue()
        self._failure = None
        self._failure_at = 0.0
        self._observed = False
        self._stop = False
        self._closing = False
        self._state = (PeerState.HANDSHAKING, 0, -1.0)
        self._peer_status = None
        self._peer_progress_at = time.monotonic()  # a message other than STATUS, or a STATUS that changed
        self._note = ""
        self._adopt = None
        # I/O thread only
        self._pending = collections.deque()
        self._inbound = None
        self._adopted = False
        self._answer_seen = False  # the answer to HELLO went to the solver thread
        self._hello_delivered = False  # a ZMTP handshake succeeded before adoption
        self._largest_sent = 0     # payload bytes of the largest frame sent after WELCOME
        self._held = False         # a message after it waits for the adoption
        self._held_frames = None
        self._version = 1  # negotiated: every message after WELCOME carries it
        self._seq = 0
        self._last_sent = self._last_heard = time.monotonic()
        self._thread = threading.Thread(target=self._run, name="kiln-bridge-io", daemon=True)
        self._thread.start()

    # ---- context manager -------------------------------------------------------------------------
    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        if not self._finished:
            self.abort(f"the fluid '{self.code_name}' stopped on an error: {value}" if value is not None
                       else f"the fluid '{self.code_name}' closed the bridge without finishing the run")
        self.close()
        return False

    def close(self):
        if not self._finished:
            self.abort(f"the fluid '{self.code_name}' closed the bridge without finishing the run")
        with self._lock:
            self._stop = True
        self._wake()
        self._thread.join(timeout=5)
        for s in (self._wake_out,):
            s.close(linger=0)
        self._ctx.term()

    # ---- solver-facing API -----------------------------------------------------------------------
    def connect(self, writes, reads, cells):
        """HELLO, wait for WELCOME (REJECT raises), then send the cells once."""
        if self._connected or self._finished:
            raise RuntimeError("bridge: connect() called twice")
        self._check_offer(writes, reads)
        caps = ["status"] + [f"scheme:{s.name.lower()}" for s in self.schemes]
        body = wire.encode_hello(self.version_min, self.version_max, self.code_name, self.code_version,
                                 socket.gethostname(), os.getpid(), self.max_frame_bytes, caps, list(writes),
                                 list(reads), cells)
        self._send(Header(MessageType.HELLO, version=self.version_max), body)
        event = self._next_event(time.monotonic() + self.connect_timeout_s)
        if event is None:
            self._finished = True
            note = f" ({self._note})" if self._note else ""
            raise BridgeError(ErrorCode.CONNECT_TIMEOUT, self.peer,
                              f"no answer to HELLO within {self.connect_timeout_s} s{note}; is the controller "
                              "(kiln-particles) running with this endpoint?")
        frames = event[1]
        try:
            if not 1 <= len(frames) <= 2:
                wire.malformed(f"answer to HELLO of {len(frames)} frames")
            h = wire.decode_header(frames[0].bytes, len(frames[1].bytes) if len(frames) == 2 else None,
                                   self.max_frame_bytes, self.version_min, self.version_max)
            body = frames[1].bytes if len(frames) == 2 else b""
            if h.type == MessageType.REJECT:
                code, reason, _, _ = wire.decode_reject(body)
                self._finished = True
                if not isinstance(code, ErrorCode):  # a later version's reason: no exit status of ours for it
                    raise BridgeError(ErrorCode.UNSUPPORTED, self.peer, f"rejected this fluid ({code_text(code)}): {reason}")
                raise BridgeError(code, self.peer, f"rejected this fluid: {reason}")
            if h.type != MessageType.WELCOME or h.sequence != 1:
                raise BridgeError(ErrorCode.UNEXPECTED_MESSAGE, "", f"{h.type.name} (sequence {h.sequence}) in answer to HELLO")
            welcome = wire.decode_welcome(body)
            if h.version != welcome.version:
                wire.malformed(f"WELCOME with header version {h.version} but version {welcome.version} in its body: "
                               "both carry the negotiated version")
        except BridgeError as e:
            if self._finished:
                raise
            self._fail(e.code, f"answered HELLO with a bad message: {e.cause}")
        self._check_welcome(welcome, writes, reads)
        self.peer = f"controller '{welcome.code_name}'{' ' + welcome.code_version if welcome.code_version else ''} " \
                    f"(pid {welcome.pid} on {welcome.host or '?'})"
        self.schema = Schema(welcome.version, welcome.scheme, welcome.controller_writes, welcome.fluid_writes,
                             welcome.liveness)
        self._cells = cells.cells
        self._layout = cells
        self._writes = list(writes)
        self._chunk_bytes = min(self.max_frame_bytes, welcome.max_frame_bytes) // 8 * 8
        self._controller = (welcome.pid, welcome.host)
        self._peer_max_frame = welcome.max_frame_bytes
        with self._lock:
            self._adopt = (_Inbound(self.schema, cells), welcome.liveness, welcome.version)
        self._wake()
        for array, element, data in cells.arrays():
            self._send_array(Header(MessageType.CELLS, array=array), data, element)
        self._set_state(PeerState.WAITING, 0)
        self._connected = True

    def next_window(self):
        """The next Window, or None after the controller's GOODBYE (answered here)."""
        self._require("next_window")
        if not (self._sent and self._received):
            raise RuntimeError(f"bridge: next_window() before send() and receive() of window {self._window.index}")
        self._set_state(PeerState.WAITING, self._window.index if self._window else 0)
        kind, value = self._await("next window")
        if kind == "window":
            self._window = value
            self._sent = self._received = False
            self._set_state(PeerState.COMPUTING, value.index)
            return value
        with self._lock:
            self._closing = True
        self._send(Header(MessageType.GOODBYE),
                   wire.encode_goodbye(self._window.index + 1 if self._window else 0, "fluid done"))
        self._flush(1.0)
        self._finished = True
        return None

    def send(self, fields, copy=True):
        """Sends this window's fields: name -> array of n or (n, components) values. Offered fields
        that nobody reads are skipped. copy=False sends the caller's arrays without copying: then
        they must not change until the next receive()."""
        self._require("send")
        if self._window is None or self._sent:
            raise RuntimeError("bridge: send() needs an open window and goes once per window")
        self.check()
        offered = {f.name for f in self._writes}
        unknown = set(fields) - offered
        if unknown:
            raise ValueError(f"bridge: send() with fields this fluid did not offer: {', '.join(sorted(unknown))}")
        for fid, spec in enumerate(self.schema.fluid_writes):
            if spec.name not in fields:
                raise ValueError(f"bridge: send() without the negotiated field '{spec.name}'")
            values = np.array(fields[spec.name], dtype="<f8", copy=copy, order="C").reshape(-1)
            if values.size != self._cells * spec.components:
                raise ValueError(f"bridge: field '{spec.name}' needs {self._cells * spec.components} values "
                                 f"({self._cells} cells x {spec.components}), got {values.size}")
            w = self._window
            try:  # nothing impossible leaves this process: this side's failure, named here (PROTOCOL.md 5)
                catalogue.check_values(spec, values, 0, self._layout, w.index, f"{self.code_name} computed")
            except BridgeError as e:
                self._fail(e.code, e.cause, peer="")
            self._send_array(Header(MessageType.FIELD, window=w.index, t=w.t, dT=w.dT, iteration=w.iteration,
                                    array=fid), memoryview(values).cast("B"), 8)
        self._sent = True

    def receive(self):
        """Waits (stall_timeout_s) for the controller's fields of this window."""
        self._require("receive")
        if self._window is None or self._received:
            raise RuntimeError("bridge: receive() needs an open window and goes once per window")
        self._received = True
        if not self.schema.controller_writes:
            self.check()
            return Fields(self._window, {})
        self._set_state(PeerState.WAITING, self._window.index)
        kind, value = self._await(f"fields for window {self._window.index}")
        self._set_state(PeerState.COMPUTING, self._window.index)
        if kind != "fields":
            self._fail(ErrorCode.INTERNAL, f"expected fields, got {kind}")
        return value

    def progress(self, fraction):
        """The fraction of this window done, in [0, 1]; a negative or non-finite value: not measured.
        A side that reports progress must keep it moving (progress_timeout_s, PROTOCOL.md section 9)."""
        f = float(fraction)
        with self._lock:
            self._state = (self._state[0], self._state[1], min(f, 1.0) if math.isfinite(f) and f >= 0 else -1.0)

    def check(self):
        with self._lock:
            if self._failure is not None:
                self._observed = True
                raise self._failure

    def abort(self, reason, code=ErrorCode.LOCAL_FAILURE):
        """Tells the controller this side gives up (ABORT); the peer is unusable afterwards."""
        if self._finished:
            return
        self._finished = True
        with self._lock:
            if self._failure is None:
                self._failure = BridgeError(code, self.peer, reason)
                self._failure_at = time.monotonic()
                self._observed = True
                self._outgoing.append((Header(MessageType.ABORT),
                                       wire.encode_abort(Role.FLUID, self.code_name, code, reason)))
                self._unflushed += 1
        self._wake()
        self._flush(1.0)

    # ---- helpers on the solver thread ------------------------------------------------------------
    def _require(self, call):
        if not self._connected:
            raise RuntimeError(f"bridge: {call}() before connect()")
        if self._finished:
            raise RuntimeError(f"bridge: {call}() after the session ended")

    def _check_offer(self, writes, reads):
        for group, names in (("writes", [f.name for f in writes]), ("reads", [r.field.name for r in reads])):
            if len(set(names)) != len(names):
                raise BridgeError(ErrorCode.BAD_SETTINGS, "", f"the fluid {group} a field twice: {names}")

    def _check_welcome(self, w, writes, reads):
        if not self.version_min <= w.version <= self.version_max:
            self._fail(ErrorCode.VERSION_MISMATCH, f"WELCOME chose protocol version {w.version}")
        if w.scheme not in self.schemes:
            self._fail(ErrorCode.UNSUPPORTED, f"WELCOME chose the {w.scheme.name.lower()} scheme, not offered")
        for f in w.fluid_writes:
            if f not in writes:
                self._fail(ErrorCode.SCHEMA_MISMATCH, f"the controller asks for {f.describe()}, not written here")
        read_specs = [r.field for r in reads]
        for f in w.controller_writes:
            if f not in read_specs:
                self._fail(ErrorCode.SCHEMA_MISMATCH, f"the controller would send {f.describe()}, not read here")
        for r in reads:
            if r.required and r.field not in w.controller_writes:
                self._fail(ErrorCode.MISSING_FIELD, f"the controller does not send the required {r.field.describe()}")

    def _send(self, header, payload=b""):
        with self._lock:
            self._outgoing.append((header, payload))
            self._unflushed += 1
        self._wake()

    def _send_array(self, header, data, element_bytes):
        total = len(data) // element_bytes
        per_chunk = max(1, self._chunk_bytes // element_bytes)
        count = max(1, -(-total // per_chunk))
        for i in range(count):
            first = i * per_chunk
            n = min(per_chunk, total - min(total, first))
            h = Header(header.type, window=header.window, t=header.t, dT=header.dT, iteration=header.iteration,
                       array=header.array, total=total, offset=first, chunk_index=i, chunk_count=count)
            self._send(h, data[first * element_bytes:(first + n) * element_bytes])

    def _wake(self):
        try:
            self._wake_out.send(b"", zmq.NOBLOCK)
        except zmq.Again:
            pass

    def _set_state(self, state, window):
        with self._lock:
            self._state = (state, window, -1.0)

    def _flush(self, timeout_s):
        deadline = time.monotonic() + timeout_s
        with self._lock:
            while self._unflushed and time.monotonic() < deadline:
                self._lock.wait(timeout=max(0.0, deadline - time.monotonic()))

    def _next_event(self, deadline):
        while True:
            self.check()
            try:
                event = self._events.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                self.check()
                return None
            if event[0] != "wake":
                self.check()
                return event

    def _await(self, what):
        timeout = self.schema.liveness.stall_timeout_s
        deadline = time.monotonic() + timeout
        while True:
            event = self._next_event(min(deadline, time.monotonic() + 0.25))
            if event is not None:
                return event
            if time.monotonic() >= deadline:
                break
            stuck = self._no_progress()
            if stuck:
                self._fail(ErrorCode.STALL_TIMEOUT, f"no {what}: {stuck}")
        st = self._peer_status
        note = "(no STATUS received from it)" if st is None else \
            f"(it last reported: {st[0][0].name.lower()} window {st[0][1]}, {time.monotonic() - st[1]:.1f} s ago)"
        self._fail(ErrorCode.STALL_TIMEOUT, f"no {what} within {timeout} s {note}; raise stall_timeout_s if "
                                            "its windows take longer")

    def _no_progress(self):
        """Why the peer counts as stuck (computing, measured progress unchanged for progress_timeout_s), or ""."""
        st, since = self._peer_status, time.monotonic() - self._peer_progress_at
        if st is None or st[0][0] != PeerState.COMPUTING or st[0][2] < 0 or since <= self.progress_timeout_s:
            return ""
        return (f"it has made no progress for {since:.1f} s, longer than progress_timeout_s = {self.progress_timeout_s} s "
                f"(it keeps reporting computing window {st[0][1]}, {100 * st[0][2]:.0f} % done): the peer is alive but "
                "stuck or running away")

    def _fail(self, code, cause, peer=None):
        e = BridgeError(code, self.peer if peer is None else peer, cause)
        with self._lock:
            if self._failure is None:
                self._failure = e
                self._failure_at = time.monotonic()
                self._observed = True
                self._outgoing.append((Header(MessageType.ABORT), wire.encode_abort(Role.FLUID, self.code_name, code, cause)))
                self._unflushed += 1
        self._wake()
        self._flush(1.0)
        self._finished = True
        raise e

    # ---- the I/O thread --------------------------------------------------------------------------
    def _run(self):
        try:
            self._loop()
        except Exception as e:  # a bug here must still end the session cleanly
            self._io_fail(ErrorCode.INTERNAL, f"I/O thread: {e!r}", False)
        finally:
            for s in (self._sock, self._monitor, self._wake_in):
                s.close(linger=1000 if s is self._sock else 0)

    def _loop(self):
        poller = zmq.Poller()
        poller.register(self._sock, zmq.POLLIN)
        poller.register(self._monitor, zmq.POLLIN)
        poller.register(self._wake_in, zmq.POLLIN)
        retry_at = 0.0
        while True:
            with self._lock:
                if self._stop:
                    return
                fresh = list(self._outgoing)
                self._outgoing.clear()
                adopt, self._adopt = self._adopt, None
            if adopt is not None:
                self._inbound, self._live, self._version = adopt
                self._adopted = True
                self._last_heard = time.monotonic()
                if self._held:  # what came after WELCOME now goes through the session's checks
                    self._held = False
                    poller.modify(self._sock, zmq.POLLIN)
                    self._receive()
            self._pending.extend(fresh)
            if not self._send_pending():
                retry_at = time.monotonic() + 0.002
            timeout = min(self._live.heartbeat_s, 1.0)
            if self._pending:
                timeout = max(0.0, retry_at - time.monotonic())
            events = dict(poller.poll(int(timeout * 1000) + 1))
            if self._wake_in in events:
                while True:
                    try:
                        self._wake_in.recv(zmq.NOBLOCK)
                    except zmq.Again:
                        break
            if self._sock in events:
                self._receive()
                if self._held:  # until the solver has judged the answer to HELLO
                    poller.modify(self._sock, 0)
            if self._monitor in events:
                self._monitor_events()
            self._timers()

    def _packs(self, payload):
        """Small messages after WELCOME travel in packed frames from version 2 on (section 3.4)."""
        return self._adopted and self._version >= wire.FIRST_PACKING_VERSION and len(payload) < _PACK_BELOW

    def _stamp(self, header, payload, seq):
        numbered = header.type != MessageType.STATUS
        header.sequence = seq + 1 if numbered else seq
        header.payload_bytes = len(payload)
        if self._adopted:
            header.version = self._version
        return header.sequence

    def _send_pending(self):
        while self._pending:
            run = 0
            while run < len(self._pending) and self._packs(self._pending[run][1]) and run < _PACK_MAX_MESSAGES:
                run += 1
            messages = [self._pending[i] for i in range(max(run, 1))]
            seq = self._seq
            for header, payload in messages:
                seq = self._stamp(header, payload, seq)
            try:
                if run:
                    frame = wire.pack(messages)
                    self._sock.send(frame, zmq.NOBLOCK)
                elif len(messages[0][1]):
                    self._sock.send(messages[0][0].encode(), zmq.SNDMORE | zmq.NOBLOCK)
                    self._sock.send(messages[0][1], copy=False)
                    frame = messages[0][1]
                else:
                    self._sock.send(messages[0][0].encode(), zmq.NOBLOCK)
                    frame = b""
            except zmq.Again:
                return False
            if self._adopted:
                self._largest_sent = max(self._largest_sent, len(frame))
            self._seq = seq
            self._last_sent = time.monotonic()
            for header, _ in messages:
                self._pending.popleft()
                if header.type != MessageType.STATUS:
                    with self._lock:
                        self._unflushed -= 1
                        self._lock.notify_all()
        return True

    def _receive(self):
        for _ in range(64):
            if self._held_frames is not None:
                frames, self._held_frames = self._held_frames, None
            else:
                try:
                    frames = self._sock.recv_multipart(zmq.NOBLOCK, copy=False)
                except zmq.Again:
                    return
            if not self._adopted:
                # Only the answer to HELLO goes to the solver raw; what follows it waits for the
                # adoption (WELCOME accepted), so that it is checked as the session's.
                if self._answer_seen:
                    self._held = True
                    self._held_frames = frames
                    return
                self._answer_seen = True
                self._events.put(("raw", frames))
                continue
            self._last_heard = time.monotonic()
            with self._lock:
                if self._failure is not None:
                    continue
            try:
                for header, payload in self._messages_of(frames):
                    if self._failure is not None:  # an ABORT earlier in a packed frame ended the session
                        break
                    # after WELCOME every message carries the negotiated version (PROTOCOL.md section 2)
                    h = wire.decode_header(header, len(payload.buffer) if payload is not None else None,
                                           self.max_frame_bytes, self._version, self._version)
                    if h.type != MessageType.STATUS:
                        self._peer_progress_at = time.monotonic()  # data (or any numbered message) is progress
                    self._on_event(self._inbound.accept(h, payload))
            except BridgeError as e:
                # A bad value is a well-formed message with an impossible number in it: its cause says so.
                self._io_fail(e.code, e.cause if e.code == ErrorCode.BAD_VALUE else
                              f"sent a message that breaks the protocol: {e.cause}", True)

    def _messages_of(self, frames):
        """[(header bytes, payload with .buffer or None)]: one message, or the records of a packed frame."""
        if self._version >= wire.FIRST_PACKING_VERSION and len(frames) == 1 and wire.is_packed(frames[0].buffer):
            return [(h, _View(p) if len(p) else None) for h, p in wire.unpack(frames[0].buffer)]
        if not 1 <= len(frames) <= 2:
            wire.malformed(f"message of {len(frames)} frames (a header and at most one payload)")
        return [(frames[0].bytes, frames[1] if len(frames) == 2 else None)]

    def _on_event(self, event):
        if event is None:
            return
        if event[0] == "status":
            if self._peer_status is None or self._peer_status[0] != event[1]:
                self._peer_progress_at = time.monotonic()  # its state, window or progress moved
            self._peer_status = (event[1], time.monotonic())
        elif event[0] == "abort":
            _, _, code, reason = event[1]
            self._io_fail(ErrorCode.PEER_ABORTED, f"aborted the run: {reason} [{code_text(code)}]", False)
        else:
            if event[0] == "goodbye":
                with self._lock:
                    self._closing = True
            self._events.put(event)

    def _monitor_events(self):
        while True:
            try:
                ev = recv_monitor_message(self._monitor, zmq.NOBLOCK)
            except zmq.Again:
                return
            kind = ev["event"]
            where = ev.get("endpoint", b"")
            where = where.decode(errors="replace") if isinstance(where, bytes) else str(where)
            if kind == zmq.EVENT_CONNECT_RETRIED and not self._adopted:
                self._note = f"nothing listens at {where} (connection refused; retrying)"
            elif kind == zmq.EVENT_CONNECTED:
                self._note = f"connected to {where}, but no answer to HELLO"
            elif kind == zmq.EVENT_HANDSHAKE_SUCCEEDED:
                if not self._adopted:  # the ZMTP handshake is done: libzmq writes the queued HELLO now
                    self._hello_delivered = True
                    self._note = f"connected to {where} and sent HELLO, but no answer came"
            elif kind == zmq.EVENT_HANDSHAKE_FAILED_AUTH:
                self._io_fail(ErrorCode.AUTH_FAILED, "CURVE authentication refused by the controller "
                                                     "(is this client's public key allowed?)", False)
            elif kind in (zmq.EVENT_HANDSHAKE_FAILED_PROTOCOL, zmq.EVENT_HANDSHAKE_FAILED_NO_DETAIL):
                self._on_failed_handshake(kind, ev["value"], where)
            elif kind == zmq.EVENT_DISCONNECTED and self._adopted:
                self._receive()  # an ABORT or GOODBYE that came just before the close explains it
                with self._lock:
                    closing = self._closing
                if not closing:
                    self._io_fail(*self._lost_connection(), False)
            elif kind == zmq.EVENT_DISCONNECTED and self._hello_delivered and not self._answer_seen:
                self._receive()
                if not self._answer_seen:
                    self._io_fail(ErrorCode.PEER_LOST, f"the controller at {where} took the connection and this fluid's "
                                  "HELLO, then closed it without an answer: it exited or was killed (see its log)", False)

    def _on_failed_handshake(self, kind, value, where):
        """The fluid looks for one controller: a failed handshake with it does not heal by retrying
        (libzmq does not even retry after a protocol error), so say why at once (as link_sockets.cpp)."""
        if self._adopted:
            return
        if kind == zmq.EVENT_HANDSHAKE_FAILED_PROTOCOL and value == zmq.PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH:
            self._io_fail(ErrorCode.BAD_SETTINGS, f"the controller at {where} does not use CURVE, but this fluid does "
                          "(curve_server_key)" if self._curve else f"the controller at {where} requires CURVE keys: give "
                          "curve_server_keys_file and curve_client_keys_file", False)
        elif self._curve:
            self._io_fail(ErrorCode.AUTH_FAILED, f"the controller at {where} closed the CURVE handshake: "
                          "curve_server_key is most likely not its public key (the public= line of its "
                          "curve_server_keys_file)", False)
        else:
            self._io_fail(ErrorCode.BAD_SETTINGS, f"the ZMTP handshake with {where} failed: it is not a kiln bridge, or "
                          "it requires CURVE keys (curve_server_keys_file, curve_client_keys_file)", False)

    def _lost_connection(self):
        """(code, cause) of a closed connection, as in the C++ library (link_liveness.cpp): the
        controller's process gone, stopped, or alive (then libzmq closed it: a frame too large)."""
        pid, host = self._controller
        if not (self.endpoint.startswith("ipc://") or host in (socket.gethostname(), "localhost")):
            return (ErrorCode.PEER_LOST, "the connection closed: the process exited or was killed, its host or the "
                    "network went down, or libzmq dropped a frame above the receiver's size limit (ZMQ_MAXMSGSIZE)")
        state = _process_state(pid)
        for _ in range(30):  # a killed process closes its sockets before it becomes a zombie
            if state != "running":
                break
            time.sleep(0.01)
            state = _process_state(pid)
        if state == "stopped":
            return (ErrorCode.PEER_LOST, f"the connection closed: the process (pid {pid}) is stopped (SIGSTOP or a "
                    "debugger), so its heartbeats stopped")
        if state != "running":
            return (ErrorCode.PEER_LOST, "the connection closed: the process exited or was killed")
        return (ErrorCode.FRAME_TOO_LARGE,
                f"the connection closed although its process (pid {pid}) is still running. libzmq closes a connection "
                "when one side sends a frame above the other's ZMQ_MAXMSGSIZE (kiln: max_frame_bytes + 65536): this "
                f"side accepts frames up to {self.max_frame_bytes + 65536} bytes and sent frames of up to "
                f"{self._largest_sent} bytes; the peer announced max_frame_bytes = {self._peer_max_frame}. Chunks "
                "must not exceed the smaller max_frame_bytes of the two sides (PROTOCOL.md section 3.2)")

    def _timers(self):
        now = time.monotonic()
        with self._lock:
            failure, observed, failed_at, closing = self._failure, self._observed, self._failure_at, self._closing
            state = self._state
        if failure is not None:
            if not observed and self.exit_grace_s >= 0 and now - failed_at > self.exit_grace_s:
                print(f"{failure} (the solver did not stop within {self.exit_grace_s} s; exiting)", file=sys.stderr,
                      flush=True)
                self._send_pending()
                self._sock.close(linger=1000)
                time.sleep(0.2)  # libzmq's I/O thread puts a queued ABORT on the wire meanwhile
                os._exit(failure.exit_status)
            return
        if not self._adopted or closing:
            return
        if now - self._last_heard > self._live.peer_timeout_s:
            self._io_fail(ErrorCode.PEER_LOST, f"nothing heard for {self._live.peer_timeout_s:.1f} s (no data, no "
                                               "STATUS): the process is frozen or its host or network is down", True)
            return
        if now - self._last_sent > self._live.heartbeat_s and not self._pending:
            self._pending.append((Header(MessageType.STATUS), wire.encode_status(*state)))
            self._send_pending()

    def _io_fail(self, code, cause, tell_peer):
        with self._lock:
            if self._failure is not None:
                return
            self._failure = BridgeError(code, self.peer, cause)
            self._failure_at = time.monotonic()
        if tell_peer and self._adopted:
            self._pending.append((Header(MessageType.ABORT), wire.encode_abort(Role.FLUID, self.code_name, code, cause)))
            with self._lock:
                self._unflushed += 1
        self._events.put(("wake",))
