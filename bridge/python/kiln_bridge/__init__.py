"""kiln_bridge: the fluid role of the kiln coupling protocol (bridge/PROTOCOL.md) in pure Python.

Needs numpy and pyzmq only. See peer.py for a usage sketch and bridge/tests/peers/toy_fluid.py for
a complete fluid.
"""
from . import catalogue
from .cells import CartesianBlock, CellCloud
from .errors import BridgeError, ErrorCode
from .peer import Fields, FluidPeer, Schema, Window
from .wire import PROTOCOL_VERSION_MAX, PROTOCOL_VERSION_MIN, FieldRead, FieldSpec, Scheme

__all__ = ["catalogue", "CartesianBlock", "CellCloud", "BridgeError", "ErrorCode", "Fields", "FluidPeer", "Schema",
           "Window", "FieldRead", "FieldSpec", "Scheme", "PROTOCOL_VERSION_MIN", "PROTOCOL_VERSION_MAX"]
