#!/bin/bash
# kiln's DEM side by side with LIGGGHTS 3.8.0 on the shared peer bed (../shared/bench/liggghts):
# the same settled particles, the same contact inputs (Hertz, tangential history, cdt rolling
# friction, dt 2e-5 s, skin 1 mm), in one session on this machine, runs interleaved so that both
# codes see the same load. Prints the table (medians of REPS runs) and the machine load.
#
# Usage: bench/dem/liggghts_side_by_side.sh [REPS=3] [NRUN=2000]
#   KILN_BENCH  path of dem_bed_bench (default: build-dem/bench/dem/dem_bed_bench)
#   SERIES=1    also run the shared run_dem.sh series (all its configurations) afterwards
# kiln's 2-thread runs use OMP_WAIT_POLICY=passive (threads sleep at barriers instead of spinning,
# which matters on a shared 2-core machine); ACTIVE=1 adds runs with the spinning default.
# On a loaded machine compare also the CPU seconds of the 1-thread runs (whole processes: LIGGGHTS
# with its set-up, kiln with reading the bed and 100 warm-up steps).
set -e
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
REPS=${1:-3}
NRUN=${2:-2000}
bench="${KILN_BENCH:-$repo/build-dem/bench/dem/dem_bed_bench}"
[ -x "$bench" ] || { echo "build dem_bed_bench first (cmake --build build-dem --target dem_bed_bench)" >&2; exit 1; }
stage="$("$here/stage_liggghts.sh")"
runs="$stage/side_by_side"
rm -rf "$runs" && mkdir -p "$runs"
: > "$runs/index.tsv"
: > "$runs/kiln.txt"
echo "load before: $(cat /proc/loadavg)" > "$runs/load.txt"
cd "$stage"
liggghts_run() {  # np rep: the shared bench.in, invoked as the shared run_dem.sh invokes it
  local np=$1 r=$2 tag=hertz_cdt_np$1_r$2 pre=""
  if [ "$np" = 2 ]; then pre="mpirun --allow-run-as-root -np 2"; else pre="/usr/bin/time -f %M_%U_%S -o $runs/rss.$tag"; fi
  local t0=$(date +%s.%N)
  $pre liggghts -in bench.in -var model hertz -var rollopt "rolling_friction cdt" -var nrun "$NRUN" \
    -log "$runs/log.$tag" > "$runs/screen.$tag" 2>&1
  local t1=$(date +%s.%N)
  echo -e "$tag\thertz\tcdt\t$np\t$r\t$(echo "$t1 - $t0" | bc)" >> "$runs/index.tsv"
}
kiln_run() {  # threads policy
  local out
  out=$(/usr/bin/time -f %M_%U_%S -o "$runs/rss.kiln" env OMP_WAIT_POLICY=$2 "$bench" --bed bed.dump --threads "$1" \
    --steps "$NRUN" --warmup 100)
  local t
  t=$(tail -1 "$runs/rss.kiln")
  echo "policy=$2 rss_kB=${t%%_*} process_cpu_s=$(echo "$t" | awk -F_ '{print $2 + $3}') $out" >> "$runs/kiln.txt"
}
for r in $(seq 1 "$REPS"); do
  liggghts_run 1 "$r"; kiln_run 1 passive
  liggghts_run 2 "$r"; kiln_run 2 passive
  if [ "${ACTIVE:-0}" = 1 ]; then kiln_run 2 active; fi
done
echo "load after: $(cat /proc/loadavg)" >> "$runs/load.txt"
/usr/bin/python3 "$stage/summarize_dem.py" "$runs" > "$runs/liggghts_summary.tsv"
/usr/bin/python3 "$here/summarize_side_by_side.py" "$runs"
if [ "${SERIES:-0}" = 1 ]; then RUNDIR="$stage/series" REPS="$REPS" NRUN="$NRUN" "$stage/run_dem.sh"; fi
