"""Byte layouts of the kiln bridge protocol, versions 1 and 2 (bridge/PROTOCOL.md sections 3 and 4).

Pure Python (struct + numpy). Every decoder checks sizes and counts before it allocates or copies
and raises BridgeError(ErrorCode.MALFORMED_MESSAGE, ...) on anything that does not fit.
"""
import math
import struct
from dataclasses import dataclass, field, replace
from enum import IntEnum

from .errors import BridgeError, ErrorCode

MAGIC = 0x424E4C4B  # bytes "KLNB"
HEADER = struct.Struct("<IHHQQIIddQQIIII")
HEADER_BYTES = HEADER.size  # 80
MAX_STRING_BYTES = 4096
PROTOCOL_VERSION_MIN = 1
PROTOCOL_VERSION_MAX = 2
FLAG_PACKED = 0x1  # a record of a packed frame (version 2, PROTOCOL.md section 3.4)
FIRST_PACKING_VERSION = 2


class MessageType(IntEnum):
    HELLO = 1
    WELCOME = 2
    REJECT = 3
    CELLS = 4
    WINDOW = 5
    FIELD = 6
    STATUS = 7
    ABORT = 8
    GOODBYE = 9
    VERDICT = 10  # reserved for the implicit scheme


class Role(IntEnum):
    CONTROLLER = 1
    FLUID = 2


class Scheme(IntEnum):
    SERIAL = 1
    PARALLEL = 2


class PeerState(IntEnum):
    HANDSHAKING = 1
    COMPUTING = 2
    WAITING = 3
    FINISHING = 4


@dataclass
class Header:
    type: int
    version: int = 1
    sequence: int = 0
    window: int = 0
    iteration: int = 0
    array: int = 0
    t: float = 0.0
    dT: float = 0.0
    total: int = 0
    offset: int = 0
    chunk_index: int = 0
    chunk_count: int = 0
    payload_bytes: int = 0
    flags: int = 0

    def encode(self):
        return HEADER.pack(MAGIC, self.version, self.type, self.sequence, self.window, self.iteration, self.array,
                           self.t, self.dT, self.total, self.offset, self.chunk_index, self.chunk_count,
                           self.payload_bytes, self.flags)


def malformed(what):
    raise BridgeError(ErrorCode.MALFORMED_MESSAGE, "", what)


def peek_prefix(frame):
    """(version, type) from the frozen first 8 bytes, or None."""
    if len(frame) < 8:
        return None
    magic, version, mtype = struct.unpack_from("<IHH", frame, 0)
    return (version, mtype) if magic == MAGIC else None


def decode_header(frame, payload_size, max_frame_bytes, version_min=1, version_max=1):
    """Checks a header frame against its payload frame (size or None); returns a Header."""
    if len(frame) < 8:
        malformed(f"truncated header: {len(frame)} bytes, a header has {HEADER_BYTES}")
    magic, version, mtype = struct.unpack_from("<IHH", frame, 0)
    if magic != MAGIC:
        malformed(f"bad magic 0x{magic:08x} (expected 0x{MAGIC:08x}, \"KLNB\"): not a kiln bridge message")
    if mtype != MessageType.REJECT and not version_min <= version <= version_max:
        raise BridgeError(ErrorCode.VERSION_MISMATCH, "",
                          f"message in protocol version {version}, this side speaks {version_min}..{version_max}")
    if len(frame) != HEADER_BYTES:
        malformed(f"{'truncated' if len(frame) < HEADER_BYTES else 'oversized'} header: {len(frame)} bytes, "
                  f"a version-1 header has {HEADER_BYTES}")
    if not 1 <= mtype <= 10:
        malformed(f"unknown message type {mtype}")
    fields = HEADER.unpack(frame)
    h = Header(type=MessageType(mtype), version=version, sequence=fields[3], window=fields[4], iteration=fields[5],
               array=fields[6], t=fields[7], dT=fields[8], total=fields[9], offset=fields[10], chunk_index=fields[11],
               chunk_count=fields[12], payload_bytes=fields[13], flags=fields[14])
    name = h.type.name
    if h.type == MessageType.VERDICT:
        raise BridgeError(ErrorCode.UNSUPPORTED, "", "VERDICT (implicit scheme) is reserved and not part of protocol version 1")
    if h.flags:  # PACKED arrives here cleared (unpack); in any other place it is an error
        malformed(f"{name} with flags 0x{h.flags:x}: the only flag, PACKED (0x1), belongs to the records of a "
                  "packed frame in protocol version 2 and later")
    if not (math.isfinite(h.t) and math.isfinite(h.dT)):
        malformed(f"{name} with non-finite t = {h.t} or dT = {h.dT}")
    check_unused_fields(h)
    if h.payload_bytes > max_frame_bytes:
        raise BridgeError(ErrorCode.FRAME_TOO_LARGE, "",
                          f"{name} announces a payload of {h.payload_bytes} bytes, above the limit of {max_frame_bytes} bytes")
    if payload_size is None:
        if h.payload_bytes:
            malformed(f"truncated message: {name} announces {h.payload_bytes} payload bytes but has no payload frame")
    elif payload_size > max_frame_bytes:
        raise BridgeError(ErrorCode.FRAME_TOO_LARGE, "",
                          f"oversized frame: {name} payload of {payload_size} bytes, above the limit of {max_frame_bytes} bytes")
    elif payload_size != h.payload_bytes:
        malformed(f"{name} {'truncated' if payload_size < h.payload_bytes else 'oversized'} frame: header announces "
                  f"{h.payload_bytes} payload bytes, frame has {payload_size}")
    return h


# Which header fields a type uses (PROTOCOL.md section 3.1): (window, t, dT, iteration), (array), (chunks).
_USES = {MessageType.WINDOW: (True, False, False), MessageType.FIELD: (True, True, True),
         MessageType.CELLS: (False, True, True)}


def check_unused_fields(h):
    """The fields a type does not use must be 0 (REJECT, frozen across versions, excepted); a non-zero
    iteration is unsupported where a type carries it (reserved), malformed elsewhere."""
    if h.type == MessageType.REJECT:
        return
    window, array, chunks = _USES.get(h.type, (False, False, False))
    if h.iteration:
        raise BridgeError(ErrorCode.UNSUPPORTED if window else ErrorCode.MALFORMED_MESSAGE, "",
                          f"{h.type.name} with iteration {h.iteration}: the iteration field is reserved for the "
                          "implicit scheme and 0 in protocol versions 1 and 2")
    extra = [n for n, used, v in (("window", window, h.window), ("t", window, h.t), ("dT", window, h.dT),
                                  ("array", array, h.array), ("total", chunks, h.total), ("offset", chunks, h.offset),
                                  ("chunk_index", chunks, h.chunk_index), ("chunk_count", chunks, h.chunk_count))
             if not used and v != 0]
    if extra:
        malformed(f"{h.type.name} with non-zero header fields it does not use ({', '.join(extra)}): they must be 0")


def packed_record_bytes(payload_bytes):
    """Bytes one record takes in a packed frame: header, payload, zero padding to a multiple of 8."""
    return (HEADER_BYTES + payload_bytes + 7) // 8 * 8


def is_packed(frame):
    return len(frame) >= HEADER_BYTES and struct.unpack_from("<I", frame, 76)[0] & FLAG_PACKED != 0


def pack(messages):
    """One packed frame (bytes) from [(Header, payload bytes-like)]: headers complete (sequence,
    version, payload_bytes); PACKED is set here."""
    out = bytearray(sum(packed_record_bytes(len(p)) for _, p in messages))
    at = 0
    for h, p in messages:
        out[at:at + HEADER_BYTES] = replace(h, flags=h.flags | FLAG_PACKED).encode()
        out[at + HEADER_BYTES:at + HEADER_BYTES + len(p)] = p
        at += packed_record_bytes(len(p))
    return bytes(out)


def unpack(frame):
    """[(header bytes with PACKED cleared, payload memoryview)] of a packed frame, after checking its
    record structure (the headers' other fields are checked by decode_header)."""
    view = memoryview(frame)
    out, at, i = [], 0, 0
    while at < len(view):
        rest = len(view) - at
        if rest < HEADER_BYTES:
            malformed(f"packed frame: record {i} at byte {at} has {rest} bytes, less than a header")
        magic, = struct.unpack_from("<I", view, at)
        payload_bytes, flags = struct.unpack_from("<II", view, at + 72)
        if magic != MAGIC:
            malformed(f"packed frame: record {i} at byte {at} has a bad magic")
        if not flags & FLAG_PACKED:
            malformed(f"packed frame: record {i} at byte {at} lacks the PACKED flag")
        if packed_record_bytes(payload_bytes) > rest:
            malformed(f"packed frame: record {i} announces {payload_bytes} payload bytes, the frame has "
                      f"{rest - HEADER_BYTES} left")
        header = bytearray(view[at:at + HEADER_BYTES])
        struct.pack_into("<I", header, 76, flags & ~FLAG_PACKED)
        out.append((bytes(header), view[at + HEADER_BYTES:at + HEADER_BYTES + payload_bytes]))
        at += packed_record_bytes(payload_bytes)
        i += 1
    if not out:
        malformed("packed frame: empty frame")
    return out


class Writer:
    def __init__(self):
        self.parts = []

    def u8(self, v): self.parts.append(struct.pack("<B", v))
    def u16(self, v): self.parts.append(struct.pack("<H", v))
    def u32(self, v): self.parts.append(struct.pack("<I", v))
    def u64(self, v): self.parts.append(struct.pack("<Q", v))
    def f64(self, v): self.parts.append(struct.pack("<d", v))

    def str(self, s):
        b = s.encode("utf-8")[:MAX_STRING_BYTES]
        self.u16(len(b))
        self.parts.append(b)

    def bytes(self):
        return b"".join(self.parts)


class Reader:
    def __init__(self, data, what):
        self.data = memoryview(data).cast("B")
        self.pos = 0
        self.what = what

    def fail(self, problem):
        malformed(f"{self.what} body: {problem} (at byte {self.pos} of {len(self.data)})")

    def _get(self, fmt, n):
        if len(self.data) - self.pos < n:
            self.fail("body ends early")
        (v,) = struct.unpack_from(fmt, self.data, self.pos)
        self.pos += n
        return v

    def u8(self): return self._get("<B", 1)
    def u16(self): return self._get("<H", 2)
    def u32(self): return self._get("<I", 4)
    def u64(self): return self._get("<Q", 8)
    def f64(self): return self._get("<d", 8)

    def str(self):
        n = self.u16()
        if n > MAX_STRING_BYTES:
            self.fail(f"string of {n} bytes exceeds {MAX_STRING_BYTES}")
        if n > len(self.data) - self.pos:
            self.fail(f"string of {n} bytes but {len(self.data) - self.pos} left")
        s = bytes(self.data[self.pos:self.pos + n]).decode("utf-8", errors="replace")
        self.pos += n
        return s

    def count(self, min_item_bytes):
        n = self.u16()
        if n * max(min_item_bytes, 1) > len(self.data) - self.pos:
            self.fail(f"count {n} of items of at least {min_item_bytes} bytes but {len(self.data) - self.pos} bytes left")
        return n

    def finish(self):
        if self.pos != len(self.data):
            self.fail(f"{len(self.data) - self.pos} trailing bytes")


@dataclass(frozen=True)
class FieldSpec:
    """One exchanged array: `components` float64 values per cell (vectors interleaved), SI unit text."""
    name: str
    components: int = 1
    unit: str = ""
    location: int = 1  # 1 = cell, 2 = particle (reserved)

    def describe(self):
        return f"{self.name} [{self.components} x {self.unit or '-'}, {'cell' if self.location == 1 else 'particle'}]"


@dataclass(frozen=True)
class FieldRead:
    field: FieldSpec
    required: bool = True


MIN_SPEC_BYTES = 7


def put_spec(w, f):
    w.str(f.name)
    w.u8(f.location)
    w.u16(f.components)
    w.str(f.unit)


def get_spec(r):
    name = r.str()
    loc = r.u8()
    if loc not in (1, 2):
        r.fail(f"field '{name}' has location {loc} (1 = cell, 2 = particle)")
    comps = r.u16()
    unit = r.str()
    if not name:
        r.fail("field with an empty name")
    if comps == 0:
        r.fail(f"field '{name}' with 0 components")
    return FieldSpec(name, comps, unit, loc)


def get_specs(r):
    return [get_spec(r) for _ in range(r.count(MIN_SPEC_BYTES))]


def encode_hello(version_min, version_max, code_name, code_version, host, pid, max_frame_bytes, capabilities,
                 writes, reads, cells):
    w = Writer()
    w.u16(version_min)
    w.u16(version_max)
    w.u8(Role.FLUID)
    w.str(code_name)
    w.str(code_version)
    w.str(host)
    w.u32(pid)
    w.u32(max_frame_bytes)
    w.u16(len(capabilities))
    for c in capabilities:
        w.str(c)
    w.u16(len(writes))
    for f in writes:
        put_spec(w, f)
    w.u16(len(reads))
    for r in reads:
        put_spec(w, r.field)
        w.u8(1 if r.required else 0)
    cells.put_summary(w)
    return w.bytes()


@dataclass
class Liveness:
    heartbeat_s: float = 1.0
    peer_timeout_s: float = 10.0
    stall_timeout_s: float = 600.0


@dataclass
class Welcome:
    version: int
    code_name: str
    code_version: str
    host: str
    pid: int
    max_frame_bytes: int
    scheme: Scheme
    liveness: Liveness
    controller_writes: list = field(default_factory=list)
    fluid_writes: list = field(default_factory=list)


def decode_welcome(body):
    r = Reader(body, "WELCOME")
    version = r.u16()
    code_name, code_version, host = r.str(), r.str(), r.str()
    pid, max_frame = r.u32(), r.u32()
    scheme = r.u8()
    if scheme not in (1, 2):
        r.fail(f"scheme {scheme} (1 = serial, 2 = parallel)")
    live = []
    for name in ("heartbeat_s", "peer_timeout_s", "stall_timeout_s"):
        v = r.f64()
        if not (math.isfinite(v) and v > 0):
            r.fail(f"{name} = {v} (must be finite and > 0)")
        live.append(v)
    cw = get_specs(r)
    fw = get_specs(r)
    r.finish()
    if max_frame < 4096:
        r.fail(f"max_frame_bytes = {max_frame} (at least 4096)")
    return Welcome(version, code_name, code_version, host, pid, max_frame, Scheme(scheme), Liveness(*live), cw, fw)


def encode_reject(code, reason, version_min=PROTOCOL_VERSION_MIN, version_max=PROTOCOL_VERSION_MAX):
    w = Writer()
    w.u16(int(code))
    w.str(reason)
    w.u16(version_min)
    w.u16(version_max)
    return w.bytes()


def decode_reject(body):
    r = Reader(body, "REJECT")
    code = r.u16()
    reason = r.str()
    vmin, vmax = r.u16(), r.u16()
    return ErrorCode.from_wire(code), reason, vmin, vmax


def encode_abort(origin_role, origin_code, code, reason):
    w = Writer()
    w.u8(int(origin_role))
    w.str(origin_code)
    w.u16(int(code))
    w.str(reason)
    return w.bytes()


def decode_abort(body):
    r = Reader(body, "ABORT")
    role = r.u8()
    if role not in (1, 2):
        r.fail(f"role {role} (1 = controller, 2 = fluid)")
    origin = r.str()
    code = r.u16()
    reason = r.str()
    r.finish()
    return Role(role), origin, ErrorCode.from_wire(code), reason


def encode_status(state, window, progress=-1.0):
    w = Writer()
    w.u8(int(state))
    w.u64(window)
    w.f64(progress)
    return w.bytes()


def decode_status(body):
    r = Reader(body, "STATUS")
    state = r.u8()
    if not 1 <= state <= 4:
        r.fail(f"state {state} (1..4)")
    window = r.u64()
    progress = r.f64()
    r.finish()
    if not (progress == -1.0 or 0.0 <= progress <= 1.0):
        r.fail(f"progress {progress} (in [0, 1] or -1)")
    return PeerState(state), window, progress


def encode_goodbye(windows, note=""):
    w = Writer()
    w.u64(windows)
    w.str(note)
    return w.bytes()


def decode_goodbye(body):
    r = Reader(body, "GOODBYE")
    windows = r.u64()
    note = r.str()
    r.finish()
    return windows, note


class ChunkSequence:
    """Checks one array arriving in chunks (PROTOCOL.md section 3.2) before anything is copied."""

    def __init__(self, name, total, element_bytes):
        self.name, self.total, self.element_bytes = name, total, element_bytes
        self.next_offset = 0
        self.next_index = 0
        self.count = 0
        self.complete = False

    def bad(self, what):
        raise BridgeError(ErrorCode.BAD_ARRAY, "", f"{self.name}: {what}")

    def accept(self, h):
        if self.complete:
            self.bad(f"chunk {h.chunk_index} after the last chunk")
        if h.total != self.total:
            self.bad(f"wrong array length: {h.total} values announced, the schema expects {self.total}")
        if self.next_index == 0:
            if h.chunk_count == 0 or h.chunk_count > max(self.total, 1):
                self.bad(f"chunk count {h.chunk_count} for {self.total} values")
            self.count = h.chunk_count
        elif h.chunk_count != self.count:
            self.bad(f"chunk count changed from {self.count} to {h.chunk_count}")
        if h.chunk_index != self.next_index:
            self.bad(f"chunk {h.chunk_index} where chunk {self.next_index} was due (chunks come in order)")
        if h.offset != self.next_offset:
            self.bad(f"chunk {h.chunk_index} starts at value {h.offset}, expected {self.next_offset}")
        if h.payload_bytes % self.element_bytes:
            self.bad(f"chunk of {h.payload_bytes} bytes is not a whole number of {self.element_bytes}-byte values")
        n = h.payload_bytes // self.element_bytes
        if n == 0 and self.total:
            self.bad(f"empty chunk {h.chunk_index}")
        if n > self.total - self.next_offset:
            self.bad(f"chunk {h.chunk_index} ends at value {self.next_offset + n}, beyond the array's {self.total} values")
        self.next_offset += n
        self.next_index += 1
        last = self.next_index == self.count
        if last and self.next_offset != self.total:
            self.bad(f"wrong array length: the last chunk ends at value {self.next_offset} of {self.total}")
        if not last and self.next_offset == self.total:
            self.bad(f"all {self.total} values arrived after chunk {self.next_index} of {self.count}")
        self.complete = last
        return n
