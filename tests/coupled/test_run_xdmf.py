#!/usr/bin/python3
"""run.xmf (cases/runner/run_xdmf.py) on small HDF5 files written here in the solvers' layouts
(docs/fluid.md fields.h5; particles.h5 as a time series of fixed particles and as DEM snapshots),
checked with check_xdmf.py, which must also catch a broken index. When ParaView's pvpython is
installed, ParaView itself reads the index and must see the values written here.
Run: /usr/bin/python3 -m unittest -v test_run_xdmf   (from tests/coupled/)
"""
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "cases" / "runner"))
sys.path.insert(0, str(HERE))
import check_xdmf  # noqa: E402
import run_xdmf  # noqa: E402

NX, NY, NZ = 4, 3, 2


def write_fields(d, times):
    with h5py.File(d / "fields.h5", "w") as f:
        g = f.create_group("grid")
        g["origin_m"] = [0.0, 0.0, 0.0]
        g["spacing_m"] = [0.01, 0.02, 0.03]
        g["counts"] = np.array([NX, NY, NZ], dtype=np.int64)
        g["solid"] = np.zeros((NZ, NY, NX))
        for k, t in enumerate(times):
            s = f.create_group(f"step_{k:06d}")
            s.attrs["time_s"] = t
            s["gas_temperature"] = np.full((NZ, NY, NX), 300.0 + t)
            s["gas_velocity"] = np.zeros((NZ, NY, NX, 3))


def write_series(d, times, n=3):
    with h5py.File(d / "particles.h5", "w") as f:
        f["time_s"] = np.array(times, dtype=float).reshape(-1, 1)
        p = f.create_group("particles")
        p["position_m"] = np.arange(3 * n, dtype=float).reshape(n, 3) * 1e-3
        p["initial_diameter_m"] = np.full(n, 3e-3)
        s = f.create_group("series")
        s["temperature_K"] = np.array([[290.0 + 10 * k + i for i in range(n)] for k in range(len(times))])
        s["moisture_kg"] = np.ones((len(times), n))


def write_snapshots(d, times_counts):
    with h5py.File(d / "particles.h5", "w") as f:
        s = f.create_group("snapshots")
        for k, (t, n) in enumerate(times_counts):
            g = s.create_group(f"{k:06d}")
            g.attrs["time_s"] = t
            g["position_m"] = np.zeros((n, 3))
            g["velocity_m_per_s"] = np.zeros((n, 3))
            g["temperature_K"] = np.full(n, 300.0 + t)
            g["id"] = np.arange(n, dtype=np.int64)


class RunXdmf(unittest.TestCase):
    def setUp(self):
        self.dir = pathlib.Path(tempfile.mkdtemp())

    def tearDown(self):
        shutil.rmtree(self.dir)

    def frames(self):
        root = ET.parse(self.dir / "run.xmf").getroot()
        return root.findall("Domain/Grid/Grid")

    def test_series_and_gas_share_every_time(self):
        write_fields(self.dir, [0.0, 10.0])
        write_series(self.dir, [0.0, 5.0, 10.0])
        path, n, notes = run_xdmf.write(self.dir)
        self.assertEqual((n, notes), (3, []))
        self.assertEqual(check_xdmf.problems(path, ["gas", "particles"]), [])
        frames = self.frames()
        self.assertEqual([float(f.find("Time").get("Value")) for f in frames], [0.0, 5.0, 10.0])
        # at t = 5 the gas is its latest snapshot (t = 0) and the particles their second row
        gas, particles = frames[1].findall("Grid")
        self.assertIn("/step_000000/", ET.tostring(gas, encoding="unicode"))
        file, path = particles.find("Attribute[@Name='temperature_K']/DataItem").text.split(":")
        with h5py.File(self.dir / file, "r") as f:
            self.assertEqual(f[path][()].tolist(), [300.0, 301.0, 302.0])

    def test_blocks_are_named_gas_and_particles_at_every_time(self):
        write_fields(self.dir, [0.0, 10.0])
        write_series(self.dir, [0.0, 5.0, 10.0])
        run_xdmf.write(self.dir)
        frames = self.frames()
        self.assertEqual(len({f.get("Name") for f in frames}), 1, [f.get("Name") for f in frames])
        for f in frames:
            self.assertEqual([g.get("Name") for g in f.findall("Grid")], ["gas", "particles"])

    def test_opened_by_a_relative_name_every_file_resolves_as_xdmf3_reads_it(self):
        """ParaView's Xdmf3 readers append a relative HDF5 name to 'run.xmf' itself when the index is
        opened as 'run.xmf' from its folder; the checker applies that rule (and fails on main's index)."""
        write_fields(self.dir, [0.0])
        write_series(self.dir, [0.0, 5.0])
        run_xdmf.write(self.dir)
        self.assertEqual(check_xdmf.xdmf3_resolved("run.xmf", "run_particles.h5"), "run.xmfrun_particles.h5")
        self.assertEqual(check_xdmf.xdmf3_resolved("runs/x/run.xmf", "fields.h5"), "runs/x/fields.h5")
        here = os.getcwd()
        os.chdir(self.dir)
        try:
            self.assertEqual(check_xdmf.problems(pathlib.Path("run.xmf"), ["gas", "particles"]), [])
        finally:
            os.chdir(here)

    def test_snapshots_with_changing_counts(self):
        write_fields(self.dir, [0.0, 1.0])
        write_snapshots(self.dir, [(0.0, 0), (0.5, 4), (1.0, 7)])
        path, n, _ = run_xdmf.write(self.dir)
        self.assertEqual(n, 3)
        self.assertEqual(check_xdmf.problems(path, ["gas", "particles"]), [])

    def test_gas_only_when_the_particles_wrote_nothing(self):
        write_fields(self.dir, [0.0, 1.0])
        path, n, notes = run_xdmf.write(self.dir)
        self.assertEqual(n, 2)
        self.assertIn("no particles.h5", notes)
        self.assertEqual(check_xdmf.problems(path, ["gas"]), [])

    def broken(self, series_times, damage, expected):
        """Index good files, damage them (or the index), and expect the checker to say `expected`."""
        write_fields(self.dir, [0.0])
        write_series(self.dir, series_times)
        path, _, _ = run_xdmf.write(self.dir)
        damage(path)
        found = check_xdmf.problems(path)
        self.assertTrue(any(expected in p for p in found), found)

    def edit_h5(self, name, edit):
        def damage(_):
            with h5py.File(self.dir / name, "a") as f:
                edit(f)
        return damage

    def test_checker_catches_a_view_of_a_missing_dataset(self):
        self.broken([0.0, 5.0], self.edit_h5("particles.h5", lambda f: f.__delitem__("series/moisture_kg")),
                    "particles.h5:/series/moisture_kg, which does not exist")

    def test_checker_catches_a_wrong_shape(self):
        def reshape(f):
            del f["step_000000/gas_temperature"]
            f["step_000000/gas_temperature"] = np.zeros((NZ, NY, NX + 1))
        self.broken([0.0], self.edit_h5("fields.h5", reshape), "has shape (2, 3, 5)")

    def test_checker_catches_a_missing_static_dataset(self):
        self.broken([0.0, 5.0], self.edit_h5("particles.h5", lambda f: f.__delitem__("particles/initial_diameter_m")),
                    "/particles/initial_diameter_m does not exist")

    def test_checker_catches_a_wrong_attribute_length(self):
        self.broken([0.0], lambda path: path.write_text(path.read_text().replace('NumberOfElements="3"',
                                                                                 'NumberOfElements="4"')),
                    "its grid needs 4 x 1")

    @unittest.skipUnless(shutil.which("pvpython"), "ParaView's pvpython is not installed")
    def test_paraview_reads_gas_and_particles(self):
        write_fields(self.dir, [0.0, 10.0])
        write_series(self.dir, [0.0, 5.0, 10.0])
        path, _, _ = run_xdmf.write(self.dir)
        script = self.dir / "read.py"
        script.write_text(textwrap.dedent(f"""
            from paraview.simple import Xdmf3ReaderS, XDMFReader, UpdatePipeline
            from paraview import servermanager as sm
            for name, make in (("xdmf2", lambda f: XDMFReader(FileNames=[f])),
                               ("xdmf3", lambda f: Xdmf3ReaderS(FileName=[f]))):
                r = make({str(path)!r})
                print(name, "times", list(r.TimestepValues))
                UpdatePipeline(time=5.0, proxy=r)
                data = sm.Fetch(r)
                it = data.NewIterator()
                it.InitTraversal()
                while not it.IsDoneWithTraversal():
                    b = it.GetCurrentDataObject()
                    t = b.GetPointData().GetArray("temperature_K")
                    g = b.GetCellData().GetArray("gas_temperature")
                    if t is not None:
                        print(name, "particles", b.GetNumberOfPoints(), "points", b.GetNumberOfCells(), "cells T",
                              [t.GetValue(i) for i in range(t.GetNumberOfTuples())])
                    if g is not None:
                        print(name, "gas", b.GetNumberOfCells(), "cells Tg", g.GetValue(0))
                    it.GoToNextItem()
            """))
        out = subprocess.run(["pvpython", "--force-offscreen-rendering", str(script)], capture_output=True, text=True,
                             timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        for reader in ("xdmf2", "xdmf3"):
            self.assertIn(f"{reader} times [0.0, 5.0, 10.0]", out.stdout)
            # row 1 of the series at t = 5, one vertex cell per particle; the gas of its t = 0 snapshot
            self.assertIn(f"{reader} particles 3 points 3 cells T [300.0, 301.0, 302.0]", out.stdout)
            self.assertIn(f"{reader} gas {NX * NY * NZ} cells Tg 300.0", out.stdout)


if __name__ == "__main__":
    unittest.main()
