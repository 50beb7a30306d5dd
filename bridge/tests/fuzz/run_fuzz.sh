#!/usr/bin/env bash
# Builds the bridge decoder fuzz target with clang 14 + libFuzzer (AddressSanitizer, UBSan) and runs
# a bounded campaign on a scratch copy of the checked-in corpus (which stays unchanged).
#
#   bridge/tests/fuzz/run_fuzz.sh            # 1e6 inputs
#   bridge/tests/fuzz/run_fuzz.sh 20000      # a quick run
# Needs clang-14 and libclang-rt-14-dev (Debian). Exit status non-zero on any crash or report.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
runs="${1:-1000000}"
out="${KILN_FUZZ_DIR:-$root/build-fuzz}"
cxx="$(command -v clang++-14 || command -v clang++)"
mkdir -p "$out"
sources=("$root"/bridge/src/message/{error,fields,cells,wire,header,packed,bodies,inbound}.cpp
         "$root"/bridge/src/session/data.cpp "$here/fuzz_decoder.cpp" "$here/decoder_fuzz.cpp")
if [ ! -x "$out/bridge_decoder_fuzz" ] || [ -n "$(find "${sources[@]}" "$root/bridge/include" "$root/bridge/src/message" -newer "$out/bridge_decoder_fuzz" 2>/dev/null | head -1)" ]; then
  echo "run_fuzz: building $out/bridge_decoder_fuzz with $cxx" >&2
  "$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$root/bridge/include" -I"$root/bridge/src" -I"$root/bridge/tests" -I"$root/common/include" \
    "${sources[@]}" -lfmt -o "$out/bridge_decoder_fuzz"
fi
work="$out/corpus"
rm -rf "$work" && mkdir -p "$work" && cp "$here"/corpus/* "$work"/
echo "run_fuzz: $runs inputs" >&2
"$out/bridge_decoder_fuzz" -runs="$runs" -max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$out/" "$work"
