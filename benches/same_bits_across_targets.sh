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
same() { # engine, points, options...: both builds' outputs compared
  local f=$1 pts=$2; shift 2
  total=$((total + 1))
  if ! cmp -s <("$a" eval "$f" --input "$pts" --output-format csv "$@" 2>&1) \
              <("$b" eval "$f" --input "$pts" --output-format csv "$@" 2>&1); then
    differ=$((differ + 1)); echo "differs: $f $*"
  fi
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
done
echo "$differ of $total evaluations differ between the default target and target-cpu=native"
[ "$differ" = 0 ]
