#!/usr/bin/python3
"""Writes the particle centres of a settled DEM bed (a `dem` run's restart.h5) as bed CSV.

    /usr/bin/python3 cases/coke_silo/make_bed.py out/coke_silo_settle/restart.h5 cases/coke_silo/bed.csv

The coupled scenes read the CSV with [particles] positions_file (they could read restart.h5 itself;
the CSV is small enough to ship, so the coupled scenes run without settling first). Rows are in
particle-id order, positions rounded to 1 micrometre (the coupled run does not move the particles).
"""
import sys

import h5py
import numpy as np


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as f:
        p = f["particles"]
        ids = p["id"][:]
        xyz = np.stack([p["x"][:], p["y"][:], p["z"][:]], axis=1)[np.argsort(ids)]
    with open(sys.argv[2], "w", encoding="utf-8") as out:
        out.write("x_m,y_m,z_m\n")
        for x, y, z in xyz:
            out.write(f"{x:.6f},{y:.6f},{z:.6f}\n")
    top = np.sort(xyz[:, 1])[-max(1, len(xyz) // 100)] + 0.03
    print(f"{len(xyz)} particles; bed top (99th percentile of the centres + radius) {top:.3f} m; "
          f"x {xyz[:, 0].min():.3f}..{xyz[:, 0].max():.3f} m, z {xyz[:, 2].min():.3f}..{xyz[:, 2].max():.3f} m")


if __name__ == "__main__":
    main()
