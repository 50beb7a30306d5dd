#!/bin/bash
# Time per particle-step of kiln's DEM from 2,000 to 200,000 particles: the settled peer bed cut or
# tiled along x (same depth, same density; see dem_bed_bench --scale), 1 thread (THREADS=2 for two),
# 2,000 warm-up steps for the cut beds. Prints one line per size.
# Usage: bench/dem/scaling.sh   (KILN_BENCH as for liggghts_side_by_side.sh)
set -e
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
bench="${KILN_BENCH:-$repo/build-dem/bench/dem/dem_bed_bench}"
stage="$("$here/stage_liggghts.sh")"
echo "load before: $(cat /proc/loadavg)"
for scale in 0.1111 0.3333 1 3 11; do
  # about 2e7 particle-steps per size (and at least 100 steps)
  n=$(/usr/bin/python3 -c "print(max(100, int(2e7 / (18000 * $scale))))")
  warm=$(/usr/bin/python3 -c "print(2000 if $scale < 1 else 50)")  # only cut beds need to relax
  OMP_WAIT_POLICY=passive "$bench" --bed "$stage/bed.dump" --threads "${THREADS:-1}" --steps "$n" --warmup "$warm" --scale "$scale" \
    | sed "s/ ke_J.*//"
done
echo "load after: $(cat /proc/loadavg)"
