#!/usr/bin/python3
"""DIR/run.xmf: one XDMF index that shows the gas and the particles of a coupled run together.

Usage: run_xdmf.py RUN_DIR       (the runner calls it after every coupled run, also a failed one)

ParaView opens DIR/run.xmf directly, with any of its three XDMF readers ("XDMF Reader", "Xdmf3
Reader S/T"). It is a temporal collection; each output time is a spatial collection of two grids:
  gas        the fluid's Cartesian block (fields.h5 /step_NNNNNN: cell data, 3DCoRectMesh)
  particles  a polyvertex point cloud with every per-particle attribute (particles.h5), either
             DEM snapshots (/snapshots/NNNNNN/position_m ...) or, for fixed particles, the time
             series /series/<name>[time, particle] at the fixed positions /particles/position_m.
DIR/run_particles.h5 holds no data of its own beyond the vertex numbers 0..n-1: it has HDF5
virtual datasets that show row k of each /series/<name> as a plain array, and the vertex list of a
polyvertex of n points. Both are needed because the Xdmf3 readers skip XDMF HyperSlab items and
build no cells for a polyvertex without an explicit vertex list (measured with ParaView 5.11).
Every time holds grids named "gas" and "particles" in a collection of the same name at every time
(no time index in a block name), so that a reader can select either by name. HDF5 files are named by
their absolute paths: ParaView's Xdmf3 readers (VTK builds Xdmf3 with XDMF_NO_REALPATH) resolve a
relative name by appending it to the .xmf path up to its last '/', which for an index opened by a bare
relative name ("run.xmf") gives "run.xmfrun_particles.h5" (XdmfCoreReader::openFile; the XDMF2 reader
and an absolute or "DIR/run.xmf" path are fine). After moving a run folder, write its index again
(run_xdmf.py DIR). The virtual datasets in run_particles.h5 name their source files relative to it,
which HDF5 resolves from the folder of run_particles.h5.
The output times are the union of both sides' times; at each one every grid shows its latest
frame at or before that time (its own time is in the grid's Information "time_s"), so a fluid that
writes less often than the particles still appears in every frame.

Why the runner writes it, not a solver: it is the one place that sees both processes' files (the
fluid knows nothing of particles.h5 and the particles nothing of fields.h5, by design), and it
writes the index from the shapes h5py reads back from the files, so the index always matches the
data that was actually written, even after a run that was stopped or failed half-way.
"""
import argparse
import bisect
import pathlib
import sys
from xml.sax.saxutils import quoteattr

import h5py
import numpy as np

TIME_TOL = 1e-9


def number_type(dtype):
    kind = "Int" if np.issubdtype(dtype, np.integer) else "Float"
    return kind, dtype.itemsize


def data_item(file_name, path, shape, dtype):
    kind, precision = number_type(dtype)
    dims = " ".join(str(s) for s in shape)
    return (f'<DataItem Dimensions="{dims}" NumberType="{kind}" Precision="{precision}" '
            f'Format="HDF">{file_name}:{path}</DataItem>')


class Views:
    """DIR/run_particles.h5: the vertex lists and the rows of the particle series as plain datasets
    (virtual datasets into particles.h5, and into its own /vertices)."""

    NAME = "run_particles.h5"

    def __init__(self, run_dir):
        self.final = run_dir / self.NAME
        self.file_name = str(self.final.resolve())  # as run.xmf names it
        self.tmp = run_dir / (self.NAME + ".tmp")
        self.file = h5py.File(self.tmp, "w")
        self.lists = set()
        self.max_n = 0

    def vertices(self, n):
        """Path of the vertex list 0..n-1 (its data is written by close())."""
        self.max_n = max(self.max_n, n)
        self.lists.add(n)
        return f"/polyvertex/{n}"

    def row(self, source_file, path, shape, dtype, k):
        """Path of a dataset that shows row k of source_file:path [times, n]."""
        target = f"/rows/{k:06d}{path}"
        if target not in self.file:
            layout = h5py.VirtualLayout(shape=(shape[1],), dtype=dtype)
            layout[:] = h5py.VirtualSource(source_file, path, shape=shape)[k, :]
            self.file.create_virtual_dataset(target, layout, fillvalue=np.nan)
        return target

    def abandon(self):
        """After a failure (a full disk): no half-written run_particles.h5.tmp stays behind."""
        try:
            self.file.close()
        except (OSError, RuntimeError):
            pass
        self.tmp.unlink(missing_ok=True)

    def close(self):
        self.file["vertices"] = np.arange(self.max_n, dtype=np.int64)
        for n in sorted(self.lists):
            layout = h5py.VirtualLayout(shape=(n,), dtype=np.int64)
            layout[:] = h5py.VirtualSource(".", "/vertices", shape=(self.max_n,))[:n]
            self.file.create_virtual_dataset(f"/polyvertex/{n}", layout, fillvalue=-1)
        self.file.close()
        self.tmp.replace(self.final)


def polyvertex(views, n):
    item = data_item(views.file_name, views.vertices(n), (n,), np.dtype(np.int64))
    return f' <Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1">{item}</Topology>'


def attribute(name, center, vector, item):
    kind = "Vector" if vector else "Scalar"
    return f'<Attribute Name={quoteattr(name)} AttributeType="{kind}" Center="{center}">{item}</Attribute>'


SPATIAL_NAME = "gas and particles"  # every time's collection: the same name at every time


class GasFrames:
    """The fluid's snapshots in fields.h5."""

    def __init__(self, path):
        self.file = str(path.resolve())
        self.frames = []  # (time_s, group, [(name, shape, dtype)])
        with h5py.File(path, "r") as f:
            g = f["grid"]
            self.origin = np.asarray(g["origin_m"][()], dtype=float)
            self.spacing = np.asarray(g["spacing_m"][()], dtype=float)
            self.counts = [int(c) for c in g["counts"][()]]
            self.solid = ("solid", g["solid"].shape, g["solid"].dtype) if "solid" in g else None
            for name in sorted(k for k in f.keys() if k.startswith("step_")):
                grp = f[name]
                if "time_s" not in grp.attrs:
                    continue
                fields = [(k, d.shape, d.dtype) for k, d in grp.items() if isinstance(d, h5py.Dataset)]
                self.frames.append((float(grp.attrs["time_s"]), name, fields))
        self.frames.sort(key=lambda fr: fr[0])

    def times(self):
        return [fr[0] for fr in self.frames]

    def grid(self, k, indent, views):
        t, group, fields = self.frames[k]
        nx, ny, nz = self.counts
        cells = (nz, ny, nx)
        o, s = self.origin, self.spacing
        lines = [f'<Grid Name="gas" GridType="Uniform">',
                 f' <Information Name="time_s" Value="{t:.12g}"/>',
                 f' <Topology TopologyType="3DCoRectMesh" Dimensions="{nz + 1} {ny + 1} {nx + 1}"/>',
                 ' <Geometry GeometryType="ORIGIN_DXDYDZ">',
                 f'  <DataItem Dimensions="3" Format="XML">{o[2]:.12g} {o[1]:.12g} {o[0]:.12g}</DataItem>',
                 f'  <DataItem Dimensions="3" Format="XML">{s[2]:.12g} {s[1]:.12g} {s[0]:.12g}</DataItem>',
                 ' </Geometry>']
        items = [(name, f"/{group}/{name}", shape, dtype) for name, shape, dtype in fields]
        if self.solid:
            items.append(("solid", "/grid/solid", self.solid[1], self.solid[2]))
        for name, path, shape, dtype in items:
            if tuple(shape[:3]) != cells or len(shape) not in (3, 4) or (len(shape) == 4 and shape[3] != 3):
                continue  # not a cell field of this block
            lines.append(" " + attribute(name, "Cell", len(shape) == 4, data_item(self.file, path, shape, dtype)))
        lines.append("</Grid>")
        return [indent + line for line in lines]


class ParticleFrames:
    """The particles in particles.h5: DEM snapshots or the time series of fixed particles."""

    def __init__(self, path):
        self.file = str(path.resolve())
        self.vds_name = path.name  # run_particles.h5's virtual datasets name it relative to themselves
        self.frames = []  # (time_s, key)
        self.problem = ""
        with h5py.File(path, "r") as f:
            if "snapshots" in f:
                self.kind = "snapshots"
                self.groups = {}
                for name, grp in f["snapshots"].items():
                    if "position_m" not in grp or "time_s" not in grp.attrs:
                        continue
                    fields = [(k, d.shape, d.dtype) for k, d in grp.items() if isinstance(d, h5py.Dataset)]
                    self.groups[name] = fields
                    self.frames.append((float(grp.attrs["time_s"]), name))
            else:
                self.kind = "series"
                if "time_s" not in f:
                    self.problem = "particles.h5 has neither /snapshots nor /time_s"
                    return
                times = np.asarray(f["time_s"][()], dtype=float).reshape(-1)
                p = f.get("particles")
                if p is None or "position_m" not in p:
                    self.problem = "particles.h5 has no /particles/position_m (fixed particles' positions)"
                    return
                self.position = p["position_m"].shape, p["position_m"].dtype
                n = self.position[0][0]
                self.static = [(k, d.shape, d.dtype) for k, d in p.items()
                               if isinstance(d, h5py.Dataset) and k != "position_m" and d.shape == (n,)]
                series = f.get("series")
                self.series = []
                if series is not None:
                    self.series = [(k, d.shape, d.dtype) for k, d in series.items()
                                   if isinstance(d, h5py.Dataset) and len(d.shape) == 2 and d.shape[1] == n]
                # a row exists only when every series has it (a stopped run may stop between appends)
                rows = min([len(times)] + [s[1][0] for s in self.series])
                self.frames = [(float(times[r]), r) for r in range(rows)]
        self.frames.sort(key=lambda fr: fr[0])

    def times(self):
        return [fr[0] for fr in self.frames]

    def grid(self, k, indent, views):
        t, key = self.frames[k]
        lines = ['<Grid Name="particles" GridType="Uniform">', f' <Information Name="time_s" Value="{t:.12g}"/>']
        if self.kind == "snapshots":
            fields = self.groups[key]
            shape = dict((name, s) for name, s, _ in fields)["position_m"]
            n = shape[0]
            base = f"/snapshots/{key}/"
            lines.append(polyvertex(views, n))
            for name, s, dtype in fields:
                if name == "position_m":
                    lines.append(f' <Geometry GeometryType="XYZ">{data_item(self.file, base + name, s, dtype)}</Geometry>')
            for name, s, dtype in fields:
                if name == "position_m" or s[:1] != (n,) or len(s) > 2 or (len(s) == 2 and s[1] != 3):
                    continue
                lines.append(" " + attribute(name, "Node", len(s) == 2, data_item(self.file, base + name, s, dtype)))
        else:
            shape, dtype = self.position
            n = shape[0]
            lines.append(polyvertex(views, n))
            lines.append(f' <Geometry GeometryType="XYZ">'
                         f'{data_item(self.file, "/particles/position_m", shape, dtype)}</Geometry>')
            for name, s, dt in self.static:
                lines.append(" " + attribute(name, "Node", False, data_item(self.file, f"/particles/{name}", s, dt)))
            for name, s, dt in self.series:
                row = views.row(self.vds_name, f"/series/{name}", s, dt, key)
                lines.append(" " + attribute(name, "Node", False, data_item(views.file_name, row, (n,), dt)))
        lines.append("</Grid>")
        return [indent + line for line in lines]


def merged_times(*lists):
    out = []
    for t in sorted(t for lst in lists for t in lst):
        if not out or t > out[-1] + TIME_TOL * max(1.0, abs(t)):
            out.append(t)
    return out


def latest(times, t):
    """Index of the last time <= t (within the tolerance), or None."""
    k = bisect.bisect_right(times, t + TIME_TOL * max(1.0, abs(t))) - 1
    return k if k >= 0 else None


def write(run_dir):
    """Writes run_dir/run.xmf; returns (path, frames, notes). Raises FileNotFoundError when neither side wrote."""
    run_dir = pathlib.Path(run_dir)
    sources, notes = [], []
    for name, cls in (("fields.h5", GasFrames), ("particles.h5", ParticleFrames)):
        path = run_dir / name
        if not path.exists():
            notes.append(f"no {name}")
            continue
        try:
            src = cls(path)
        except (OSError, KeyError) as e:
            notes.append(f"{name} unreadable ({e})")
            continue
        if getattr(src, "problem", ""):
            notes.append(src.problem)
            continue
        sources.append(src)
    if not sources:
        raise FileNotFoundError(f"{run_dir}: nothing to index ({'; '.join(notes)})")
    source_times = [src.times() for src in sources]
    times = merged_times(*source_times)
    body = []
    views = Views(run_dir)
    try:
        for k, t in enumerate(times):
            body.append(f'   <Grid Name="{SPATIAL_NAME}" GridType="Collection" CollectionType="Spatial">')
            body.append(f'    <Time Value="{t:.12g}"/>')
            for src, st in zip(sources, source_times):
                j = latest(st, t)
                if j is not None:
                    body.extend(src.grid(j, "    ", views))
            body.append("   </Grid>")
        views.close()
    except BaseException:
        views.abandon()
        raise
    text = "\n".join(['<?xml version="1.0" ?>', '<Xdmf Version="3.0">', ' <Domain>',
                      '  <Grid Name="run" GridType="Collection" CollectionType="Temporal">', *body,
                      '  </Grid>', ' </Domain>', '</Xdmf>', ''])
    out = run_dir / "run.xmf"
    tmp = out.with_suffix(".xmf.tmp")
    try:
        tmp.write_text(text, encoding="utf-8")
    except OSError:
        tmp.unlink(missing_ok=True)
        raise
    tmp.replace(out)
    return out, len(times), notes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path)
    args = parser.parse_args()
    try:
        path, frames, notes = write(args.run_dir)
    except FileNotFoundError as e:
        sys.exit(f"run_xdmf: {e}")
    print(f"{path}: {frames} output times" + (f" ({'; '.join(notes)})" if notes else ""))


if __name__ == "__main__":
    main()
