#!/bin/bash
# Stages the shared LIGGGHTS peer benchmark (../shared/bench/liggghts) in a scratch folder by symbolic
# links (the shared inputs and scripts are used as they are, never copied or edited), installs
# LIGGGHTS 3.8.0 from Debian when it is missing, settles the bed once (settle.in -> bed.restart) and
# dumps the settled bed as text (dump_bed.in, ours) so that kiln starts from the very same particles.
# Usage: bench/dem/stage_liggghts.sh [STAGE_DIR]   (default build-dem/bench-liggghts)
set -e
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
shared="${KILN_SHARED:-$repo/../shared}/bench/liggghts"
stage="${1:-$repo/build-dem/bench-liggghts}"
if ! command -v liggghts > /dev/null; then
  apt-get install -y liggghts
fi
mkdir -p "$stage"
for f in README.md bench.in common_materials.in run_dem.sh settle.in summarize_dem.py; do
  ln -sf "$shared/$f" "$stage/$f"
done
ln -sf "$here/dump_bed.in" "$stage/dump_bed.in"
cd "$stage"
if [ ! -f bed.restart ]; then
  echo "settling the LIGGGHTS bed (50,000 steps, one rank) in $stage" >&2
  liggghts -in settle.in -log log.settle > screen.settle
fi
if [ ! -f bed.dump ]; then
  liggghts -in dump_bed.in -log log.dump > screen.dump
fi
echo "$stage"
