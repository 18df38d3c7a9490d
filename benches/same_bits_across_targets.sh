#!/usr/bin/env bash
# The same numbers, bit for bit, whatever the target features: builds `fuzzy` for the default
# x86-64 target and with `-C target-cpu=native` (AVX2, FMA where the machine has them), then
# evaluates every example engine of Debian's fuzzylite (3 formats x 3 semantics), the random
# engines of testdata/random-fll (fuzzylite 7's and 6.0's semantics) and the paper engine under
# four defuzzifiers with both, and compares the outputs (CSV, 17 significant digits) byte for byte.
#   benches/same_bits_across_targets.sh
set -euo pipefail
cd "$(dirname "$0")/.."
native=target/native
cargo build --release -q -p fuzzy-cli
RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=$native cargo build --release -q -p fuzzy-cli
a=target/release/fuzzy
b=$native/release/fuzzy
total=0
differ=0
refused=0
work=$native/same_bits
mkdir -p "$work"
same() { # engine, points, options...: both builds' outputs and exit codes compared
  local f=$1 pts=$2 ra=0 rb=0; shift 2
  total=$((total + 1))
  "$a" eval "$f" --input "$pts" --output-format csv "$@" > "$work/a" 2>&1 || ra=$?
  "$b" eval "$f" --input "$pts" --output-format csv "$@" > "$work/b" 2>&1 || rb=$?
  if [ "$ra" != "$rb" ] || ! cmp -s "$work/a" "$work/b"; then
    differ=$((differ + 1)); echo "differs: $f $*"
  elif [ "$ra" != 0 ]; then
    # Refused by both at the same point with the same message (e.g. no rule fired, no default).
    refused=$((refused + 1))
  fi
  last=$ra
}
for f in testdata/fuzzylite-debian/*.fll testdata/fuzzylite-debian/*.fis testdata/fuzzylite-debian/*.fcl; do
  for s in fuzzylite6 fuzzylite exact; do same "$f" "${f%.*}.fld" --semantics "$s"; done
done
for f in testdata/random-fll/e*.fll; do
  for s in fuzzylite fuzzylite6; do same "$f" "${f%.fll}.csv" --semantics "$s"; done
done
points=$native/paper_points.csv
python3 -c "
import random
random.seed(1)
print('E,EC')
for _ in range(1000): print(f'{random.uniform(-6, 6)!r},{random.uniform(-6, 6)!r}')" > "$points"
for d in centroid centroid-midpoint:100 centroid-trapezoid:101 bisector; do
  same fuzzy-core/testdata/paper-engine/paper.fll "$points" --defuzzifier "$d"
  [ "$last" = 0 ] || { echo "the paper engine was refused ($d)"; exit 1; }
done
echo "$differ of $total evaluations differ between the default target and target-cpu=native" \
  "($refused of them stop at a refused point in both, with the same message and the rows before it)"
# A broken command (a flag renamed, a file missing) would be refused everywhere alike.
[ "$differ" = 0 ] && [ $((refused * 10)) -lt "$total" ]
