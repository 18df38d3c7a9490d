#!/usr/bin/env bash
# fuzzylite 6.0 (Debian's libfuzzylite) against fuzzy-core, in one run on one machine: every
# example engine of Debian's fuzzylite (testdata/fuzzylite-debian) and, with --random N, the first
# N random engines of testdata/random-fll, each on its own points, as its file defines it.
# Prints a Markdown table: time per evaluation (the fastest of R runs over every point, on both
# sides), the ratio, and the largest difference between the two tools' outputs over every point
# (the same numbers, or not). fuzzy-core runs with fuzzylite 6.0's semantics (`--semantics
# fuzzylite6`), single (`evaluate`) and batch (`evaluate_batch`).
# With --instructions, it counts instead the instructions per evaluation of both sides under
# valgrind's callgrind (the difference between 3 runs and 1 over every point: what the machine's
# other load cannot move), fuzzy-core's batch against fuzzylite.
#   apt-get install -y g++ libfuzzylite-dev     # once (and valgrind for --instructions)
#   benches/fuzzylite/compare.sh [--runs R] [--random N] [--instructions]
set -euo pipefail
cd "$(dirname "$0")/../.."
# 100 runs by default: a shared machine's slow spells (tens of milliseconds) can slow a whole run of
# 30 of a small engine by 2x.
runs=100
random=0
instructions=0
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --random) random=${2:?--random needs a number}; shift 2 ;;
    --instructions) instructions=1; shift ;;
    *) echo "usage: $0 [--runs R] [--random N] [--instructions]" >&2; exit 2 ;;
  esac
done
if [ ! -e /usr/include/fl/Headers.h ]; then
  echo "$0: fuzzylite's headers are missing: apt-get install -y g++ libfuzzylite-dev" >&2
  exit 1
fi
out=target/fuzzylite
mkdir -p "$out"
g++ -O2 -std=c++11 -o "$out/bench_engine" benches/fuzzylite/bench_engine.cpp -lfuzzylite
cargo build --release -q -p fuzzy-cli
fuzzy=target/release/fuzzy
machine=$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)
echo "Machine: ${machine:-unknown}, $(nproc) CPUs; fuzzylite $(dpkg-query -W -f='${Version}' libfuzzylite6.0 2>/dev/null || echo 6.0) (Debian); $(rustc --version); $(date -u +%Y-%m-%d)"
echo
engines=(testdata/fuzzylite-debian/*.fll)
randoms=(testdata/random-fll/e*.fll)
engines+=("${randoms[@]:0:$random}")
# An engine's name and its points (its .fld, else its .csv), into `name` and `points`.
locate() {
  local stem=${1%.fll}
  if [ -e "$stem.fld" ]; then points=$stem.fld; else points=$stem.csv; fi
  name=$(basename "$stem")
}
if [ "$instructions" = 1 ]; then
  command -v valgrind >/dev/null || { echo "$0: --instructions needs valgrind" >&2; exit 1; }
  # Instructions a command runs (callgrind's total).
  count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null |
    sed -n 's/.*I *refs: *//p' | tr -d ,; }
  echo "| engine | fuzzylite 6.0 | fuzzy-core batch | ratio |"
  echo "|---|---|---|---|"
  for fll in "${engines[@]}"; do
    locate "$fll"
    n=$(($(grep -c . "$points") - 1))
    per_eval() { # the command with --runs-like last argument 1 and 3
      local one three; one=$("$@" 1) && three=$("$@" 3) && echo $(((three - one) / (2 * n)))
    }
    fl() { count "$out/bench_engine" "$fll" "$points" "$1" /dev/null; }
    us() { count "$fuzzy" bench "$fll" --semantics fuzzylite6 --input "$points" --batch --runs "$1"; }
    a=$(per_eval fl) || a=
    b=$(per_eval us) || b=
    if [ -n "$a" ] && [ -n "$b" ] && [ "$b" -gt 0 ]; then
      echo "| $name | $a | $b | $(python3 -c "print(f'{$a / $b:.1f}x')") |"
    else
      echo "| $name | ${a:-refused} | ${b:-refused} | |"
    fi
  done
  exit 0
fi
echo "| engine | fuzzylite 6.0 | fuzzy-core | ratio | fuzzy-core batch | ratio | largest difference |"
echo "|---|---|---|---|---|---|---|"
for fll in "${engines[@]}"; do
  locate "$fll"
  theirs=$("$out/bench_engine" "$fll" "$points" "$runs" "$out/$name.theirs.csv" 2>/dev/null) || {
    echo "| $name | fuzzylite refused it | | | | | |"; continue; }
  single=$("$fuzzy" bench "$fll" --semantics fuzzylite6 --input "$points" --runs "$runs" 2>/dev/null) || {
    echo "| $name | | fuzzy-core refused it | | | | |"; continue; }
  batch=$("$fuzzy" bench "$fll" --semantics fuzzylite6 --input "$points" --runs "$runs" --batch 2>/dev/null) || batch='{}'
  "$fuzzy" eval "$fll" --semantics fuzzylite6 --input "$points" --output-format csv > "$out/$name.ours.csv" 2>/dev/null || true
  python3 - "$theirs" "$single" "$batch" "$out/$name.theirs.csv" "$out/$name.ours.csv" "$name" <<'PY'
import json, math, sys
theirs, single, batch = (json.loads(a) for a in sys.argv[1:4])
outs = [l.strip().split(",") for l in open(sys.argv[4]) if l.strip()]
rows = [l.strip().split(",") for l in open(sys.argv[5]) if l.strip()]
ours = [r[-len(outs[0]):] for r in rows[1:]] if outs else []
worst = 0.0
same = len(ours) == len(outs)
for a, b in zip(outs, ours):
    for x, y in zip(a, b):
        x, y = float(x), float(y)
        if math.isnan(x) and math.isnan(y):
            continue
        if math.isnan(x) != math.isnan(y) or (math.isinf(x) or math.isinf(y)) and x != y:
            same = False
            continue
        worst = max(worst, abs(x - y))
# The fastest of the runs on both sides: the least disturbed by the rest of the machine.
fl, us = theirs["ns_per_eval_min"], single["ns_per_eval_min"]
ub = batch.get("ns_per_eval_min")
fmt = lambda ns: f"{ns / 1000:.2f} us" if ns >= 1000 else f"{ns:.0f} ns"
diff = f"{worst:.1e}" if same else f"{worst:.1e}, NaN/inf differ"
cols = [sys.argv[6], fmt(fl), fmt(us), f"{fl / us:.1f}x",
        fmt(ub) if ub else "-", f"{fl / ub:.1f}x" if ub else "-", diff]
print("| " + " | ".join(cols) + " |")
PY
done
