#!/usr/bin/env bash
# Builds fuzzylite from its sources with -O3 and links the timing harness against it.
#   benches/fuzzylite/build.sh FUZZYLITE_SOURCE_DIR [OUT_DIR]
# FUZZYLITE_SOURCE_DIR is the directory holding `fl/` and `src/` (e.g. fuzzylite-6.0/fuzzylite
# from Debian's source package). OUT_DIR defaults to target/fuzzylite; the harness is
# OUT_DIR/paper_engine.
set -euo pipefail
src=${1:?usage: $0 FUZZYLITE_SOURCE_DIR [OUT_DIR]}
out=${2:-target/fuzzylite}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out/obj" && mkdir -p "$out/obj"   # no objects of an earlier source linger
find "$src/src" -name '*.cpp' ! -name main.cpp -print0 |
    xargs -0 -P "$(nproc)" -I{} sh -c \
        'g++ -O3 -DNDEBUG -std=c++11 -I"$1" -c "$2" -o "$3/obj/$(echo "$2" | tr / _).o"' \
        _ "$src" {} "$out"
g++ -O3 -std=c++11 -I"$src" -o "$out/paper_engine" "$here/paper_engine.cpp" "$out"/obj/*.o
echo "built $out/paper_engine"
