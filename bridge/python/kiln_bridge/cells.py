"""The fluid's cells as announced once at the handshake (PROTOCOL.md section 6)."""
import math

import numpy as np

from .errors import BridgeError, ErrorCode


def _bad(what):
    raise BridgeError(ErrorCode.BAD_CELLS, "", what)


class CartesianBlock:
    """counts[0] x counts[1] x counts[2] cells, x fastest: cell (i, j, k) has index i + nx (j + ny k)."""

    def __init__(self, origin, spacing, counts, solid=None):
        self.origin = [float(v) for v in origin]
        self.spacing = [float(v) for v in spacing]
        self.counts = [int(v) for v in counts]
        n = self.counts[0] * self.counts[1] * self.counts[2]
        self.solid = np.zeros(n, dtype=np.uint8) if solid is None else np.ascontiguousarray(solid, dtype=np.uint8)
        if any(c < 1 for c in self.counts):
            _bad(f"block counts {self.counts} (each >= 1)")
        if any(not (math.isfinite(s) and s > 0) for s in self.spacing) or not all(map(math.isfinite, self.origin)):
            _bad(f"block spacing {self.spacing} (finite, > 0) and origin {self.origin} (finite)")
        if self.solid.size != n or (self.solid > 1).any():
            _bad(f"solid mask needs {n} values of 0 or 1")

    @property
    def cells(self):
        return self.solid.size

    def describe(self, cell):
        nx, ny = self.counts[0], self.counts[1]
        return f"cell {cell} (i = {cell % nx}, j = {cell // nx % ny}, k = {cell // (nx * ny)})"

    def put_summary(self, w):
        w.u8(1)
        w.u64(self.cells)
        for v in self.origin + self.spacing:
            w.f64(v)
        for c in self.counts:
            w.u64(c)

    def arrays(self):
        """(array id, element bytes, bytes) sent as CELLS after WELCOME."""
        return [(0, 1, memoryview(self.solid).cast("B"))]


class CellCloud:
    """Any other mesh: centroids (n x 3, m) and volumes (n, m3)."""

    def __init__(self, centroids, volumes):
        self.centroids = np.ascontiguousarray(centroids, dtype="<f8").reshape(-1)
        self.volumes = np.ascontiguousarray(volumes, dtype="<f8").reshape(-1)
        if self.volumes.size == 0 or self.centroids.size != 3 * self.volumes.size:
            _bad(f"{self.centroids.size} centroid values for {self.volumes.size} cells (3 per cell, at least 1 cell)")
        if not np.isfinite(self.centroids).all() or not (np.isfinite(self.volumes) & (self.volumes > 0)).all():
            _bad("centroids must be finite and volumes finite and > 0")

    @property
    def cells(self):
        return self.volumes.size

    def describe(self, cell):
        return f"cell {cell}"

    def put_summary(self, w):
        w.u8(2)
        w.u64(self.cells)

    def arrays(self):
        return [(1, 8, memoryview(self.centroids).cast("B")), (2, 8, memoryview(self.volumes).cast("B"))]
