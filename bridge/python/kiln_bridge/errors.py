"""The bridge's one error type, with the codes of PROTOCOL.md section 8."""
from enum import IntEnum


class ErrorCode(IntEnum):
    NONE = 0
    VERSION_MISMATCH = 1
    MISSING_FIELD = 2
    DUPLICATE_ROLE = 3
    SCHEMA_MISMATCH = 4
    MALFORMED_MESSAGE = 5
    BAD_ARRAY = 6
    FRAME_TOO_LARGE = 7
    UNEXPECTED_MESSAGE = 8
    PEER_LOST = 9
    STALL_TIMEOUT = 10
    CONNECT_TIMEOUT = 11
    PEER_ABORTED = 12
    LOCAL_FAILURE = 13
    BAD_CELLS = 14
    UNSUPPORTED = 15
    BAD_SETTINGS = 16
    TRACE_MISMATCH = 17
    INTERNAL = 18
    AUTH_FAILED = 19
    BAD_VALUE = 20

    @classmethod
    def from_wire(cls, value):
        """The code, or the plain number of a code a later version added (PROTOCOL.md section 8)."""
        try:
            return cls(value)
        except ValueError:
            return int(value)

    def text(self):
        return self.name.lower().replace("_", " ")


def code_text(code):
    """"bad value" for a known code, "code 42" for one a later version added."""
    return code.text() if isinstance(code, ErrorCode) else f"code {code}"


class BridgeError(RuntimeError):
    """A bridge failure naming the peer and the cause. exit_status is 64 + code, as in C++."""

    def __init__(self, code, peer, cause):
        self.code = ErrorCode(code)
        self.peer = peer
        self.cause = cause
        where = f"{peer}: " if peer else ""
        super().__init__(f"bridge: {where}{cause} [{self.code.text()}]")

    @property
    def exit_status(self):
        return 64 + int(self.code)
