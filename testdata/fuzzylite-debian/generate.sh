#!/usr/bin/env bash
# Copies the 18 example engines of Debian's fuzzylite 6.0 (package `fuzzylite`) in their three
# formats, and has fuzzylite 6.0 itself evaluate each file on its dataset's inputs:
# NAME.fll.fld, NAME.fis.fld, NAME.fcl.fld (9 decimals, as fuzzylite's own .fld files).
# Run from this folder after `apt-get install fuzzylite`; the output is the same from run to run.
set -euo pipefail
src=/usr/share/doc/fuzzylite/examples
for fld in $(cd "$src" && find . -path ./original -prune -o -name '*.fld' -print | sort); do
  stem=${fld#./}; stem=${stem%.fld}; name=${stem//\//_}
  cp "$src/$stem.fld" "$name.fld"
  for fmt in fll fis fcl; do
    cp "$src/$stem.$fmt" "$name.$fmt"
    fuzzylite -i "$name.$fmt" -if $fmt -of fld -d "$name.fld" -o "$name.$fmt.fld" -decimals 9 > /dev/null 2>&1 || true
    [ -s "$name.$fmt.fld" ] || { echo "fuzzylite could not evaluate $name.$fmt" >&2; rm -f "$name.$fmt.fld"; }
  done
done
