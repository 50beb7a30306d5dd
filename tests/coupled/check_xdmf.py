#!/usr/bin/python3
"""Checks an XDMF index against its HDF5 files: every referenced dataset exists with the shape and
number type the index states (a virtual dataset: every source file and dataset exists and the
selection lies inside it), every attribute has one value (or vector) per point or cell of its
grid, hyperslabs stay inside their dataset, and the times of a temporal collection increase.

Two rules of ParaView's Xdmf3 readers are checked as well:
- HDF5 file names resolve as Xdmf3 resolves them (VTK builds it with XDMF_NO_REALPATH: a name that does
  not start with '/' is appended to the .xmf path up to and including its last '/', or to the whole
  path when it has none; XdmfCoreReader::openFile and XdmfArray::populateItem), both for the path given
  here and for the index opened by its bare file name from its own folder ("run.xmf" reads
  "run.xmfrun_particles.h5");
- every time of the temporal collection has the same grid names (a name that carries the time index
  cannot be selected across the times).

Usage: check_xdmf.py FILE.xmf [--grids gas,particles] [--min-times N]
  --grids      every time of the temporal collection must hold grids of these names
Exit status 0 when the index is sound, 1 with one line per problem otherwise. Also importable:
problems(path, grids=()) returns the list of problems.
"""
import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def dims(item):
    return tuple(int(x) for x in item.get("Dimensions", "").split())


def xml_numbers(item):
    return [float(x) for x in (item.text or "").split()]


def xdmf3_resolved(xmf_path, name):
    """The HDF5 file Xdmf3 opens for `name` in an index opened by `xmf_path` (a path relative to the
    current folder, which for the bare-name case is the index's own folder)."""
    if name.startswith("/"):
        return name
    cut = xmf_path.rfind("/")
    return (xmf_path[:cut + 1] if cut >= 0 else xmf_path) + name


class Checker:
    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.errors = []
        self.files = {}

    def error(self, where, text):
        self.errors.append(f"{where}: {text}")

    def dataset(self, where, ref):
        if ":" not in ref:
            self.error(where, f"HDF reference '{ref}' is not FILE:/path")
            return None
        name, path = ref.strip().split(":", 1)
        # opened by the path given here (from the current folder), and by its bare name from its folder
        for opened_as, found in ((str(self.path), pathlib.Path(xdmf3_resolved(str(self.path), name))),
                                 (self.path.name, self.path.parent / xdmf3_resolved(self.path.name, name))):
            if not found.exists():
                self.error(where, f"'{name}' is read by ParaView's Xdmf3 readers as '{xdmf3_resolved(opened_as, name)}' "
                                  f"when the index is opened as '{opened_as}'")
                break
        file = self.path.parent / name
        if file not in self.files:
            try:
                self.files[file] = h5py.File(file, "r")
            except OSError as e:
                self.error(where, f"cannot open {file}: {e}")
                self.files[file] = None
        f = self.files[file]
        if f is None:
            return None
        if path not in f or not isinstance(f[path], h5py.Dataset):
            self.error(where, f"{name}:{path} does not exist")
            return None
        d = f[path]
        if d.is_virtual:
            self.sources(where, file, f"{name}:{path}", d)
        return d

    def sources(self, where, file, ref, d):
        """A virtual dataset reads its fill value where a source is missing: check each source."""
        for m in d.virtual_sources():
            src_file = file if m.file_name == "." else file.parent / m.file_name
            try:
                with h5py.File(src_file, "r") as g:
                    if m.dset_name not in g:
                        self.error(where, f"{ref} shows {m.file_name}:{m.dset_name}, which does not exist")
                        continue
                    shape = g[m.dset_name].shape
            except OSError:
                self.error(where, f"{ref} shows {m.file_name}:{m.dset_name}, but {src_file} cannot be opened")
                continue
            lo, hi = m.src_space.get_select_bounds()
            if len(hi) != len(shape) or any(h >= s for h, s in zip(hi, shape)):
                self.error(where, f"{ref} selects {lo}..{hi} of {m.file_name}:{m.dset_name} {shape}")

    def item_values(self, where, item):
        """Number of values an item yields (None when broken)."""
        if item.get("ItemType") == "HyperSlab":
            kids = item.findall("DataItem")
            if len(kids) != 2:
                self.error(where, "a HyperSlab needs a selection item and a data item")
                return None
            sel = np.array(xml_numbers(kids[0]), dtype=int)
            source = kids[1]
            n = self.item_values(where, source)
            if n is None:
                return None
            shape = dims(source)
            rank = len(shape)
            if sel.size != 3 * rank:
                self.error(where, f"hyperslab selection has {sel.size} numbers, not 3 x rank {rank}")
                return None
            start, stride, count = sel.reshape(3, rank)
            last = start + stride * (count - 1)
            if np.any(start < 0) or np.any(count < 1) or np.any(last >= np.array(shape)):
                self.error(where, f"hyperslab start {start.tolist()} count {count.tolist()} outside {shape}")
                return None
            if dims(item) and int(np.prod(dims(item))) != int(np.prod(count)):
                self.error(where, f"hyperslab Dimensions {dims(item)} do not match its count {count.tolist()}")
            return int(np.prod(count))
        fmt = item.get("Format", "XML")
        if fmt == "XML":
            n = len(xml_numbers(item))
            if dims(item) and n != int(np.prod(dims(item))):
                self.error(where, f"XML item has {n} numbers, Dimensions say {dims(item)}")
            return n
        if fmt != "HDF":
            self.error(where, f"unknown Format {fmt}")
            return None
        d = self.dataset(where, item.text or "")
        if d is None:
            return None
        if d.shape != dims(item):
            self.error(where, f"{item.text.strip()} has shape {d.shape}, the index says {dims(item)}")
        integer = np.issubdtype(d.dtype, np.integer)
        if (item.get("NumberType", "Float") == "Int") != integer or int(item.get("Precision", "4")) != d.dtype.itemsize:
            self.error(where, f"{item.text.strip()} is {d.dtype}, the index says {item.get('NumberType')}"
                              f"{item.get('Precision')}")
        return int(np.prod(d.shape))

    def uniform(self, where, grid):
        topo = grid.find("Topology")
        if topo is None:
            self.error(where, "no Topology")
            return
        kind = topo.get("TopologyType")
        if kind == "Polyvertex":
            points = cells = int(topo.get("NumberOfElements", "-1"))
        elif kind == "3DCoRectMesh":
            d = dims(topo)
            if len(d) != 3:
                self.error(where, f"3DCoRectMesh Dimensions {d}")
                return
            points, cells = int(np.prod(d)), int(np.prod([x - 1 for x in d]))
        else:
            self.error(where, f"unexpected topology {kind}")
            return
        geo = grid.find("Geometry")
        if geo is None:
            self.error(where, "no Geometry")
        else:
            items = geo.findall("DataItem")
            gt = geo.get("GeometryType")
            if gt == "XYZ":
                if len(items) != 1 or self.item_values(where + "/Geometry", items[0]) != 3 * points:
                    self.error(where, f"XYZ geometry does not hold 3 x {points} coordinates")
            elif gt == "ORIGIN_DXDYDZ":
                if len(items) != 2 or any(self.item_values(where + "/Geometry", i) != 3 for i in items):
                    self.error(where, "ORIGIN_DXDYDZ needs two items of 3 numbers")
            else:
                self.error(where, f"unexpected geometry {gt}")
        names = set()
        for a in grid.findall("Attribute"):
            name = a.get("Name")
            if name in names:
                self.error(where, f"attribute {name} twice")
            names.add(name)
            expected = points if a.get("Center") == "Node" else cells
            comps = 3 if a.get("AttributeType") == "Vector" else 1
            items = a.findall("DataItem")
            n = self.item_values(f"{where}/{name}", items[0]) if len(items) == 1 else None
            if n is not None and n != expected * comps:
                self.error(where, f"attribute {name} has {n} values, its grid needs {expected} x {comps}")

    def run(self, grids=(), min_times=1):
        try:
            root = ET.parse(self.path).getroot()
        except (ET.ParseError, OSError) as e:
            return [f"{self.path}: not XML: {e}"]
        top = root.find("Domain/Grid")
        if top is None or top.get("CollectionType") != "Temporal":
            return [f"{self.path}: the first grid of the domain is not a temporal collection"]
        last = None
        steps = top.findall("Grid")
        names = [(step.get("Name"), sorted(g.get("Name") or "" for g in step.findall("Grid"))) for step in steps]
        for k, n in enumerate(names):
            if n != names[0]:
                self.error(f"{self.path.name} time {k}", f"grids named {n}, at time 0 {names[0]}: a block name must "
                                                         f"not change with the time")
                break
        if len(steps) < min_times:
            self.error(str(self.path), f"{len(steps)} times, expected at least {min_times}")
        for k, step in enumerate(steps):
            where = f"{self.path.name} time {k}"
            t = step.find("Time")
            if t is None:
                self.error(where, "no Time")
                continue
            value = float(t.get("Value"))
            if last is not None and value <= last:
                self.error(where, f"time {value} does not increase (previous {last})")
            last = value
            kids = step.findall("Grid") if step.get("GridType") == "Collection" else [step]
            found = {g.get("Name") for g in kids}
            for name in grids:
                if name not in found:
                    self.error(where, f"no grid '{name}' (has {sorted(found)})")
            for g in kids:
                self.uniform(f"{where} {g.get('Name')}", g)
        for f in self.files.values():
            if f is not None:
                f.close()
        return self.errors


def problems(path, grids=(), min_times=1):
    return Checker(path).run(grids, min_times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("xmf", type=pathlib.Path)
    parser.add_argument("--grids", default="")
    parser.add_argument("--min-times", type=int, default=1)
    args = parser.parse_args()
    found = problems(args.xmf, [g for g in args.grids.split(",") if g], args.min_times)
    for p in found:
        print(p)
    if found:
        sys.exit(1)
    print(f"{args.xmf}: sound")


if __name__ == "__main__":
    main()
