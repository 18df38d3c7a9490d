"""Migration guide: a pyfuzzylite engine, evaluated by pyfuzzylite and by fuzzycore.

    pip install . pyfuzzylite
    python python/examples/pyfuzzylite_engine.py [ENGINE.fll]

The same .fll file is read by both (default: Debian's fuzzylite example `mamdani/SimpleDimmer`
from testdata/, else the paper engine). What a pyfuzzylite user changes:
- `fl.FllImporter().from_file(path)` becomes `fuzzycore.Engine.load(path, ...)`;
- `engine.input_variable(i).value = array; engine.process(); engine.output_variable(o).value`
  becomes `engine.evaluate(x)` with `x` of shape (n, inputs), returning (n, outputs).
- pyfuzzylite 8 integrates by the midpoint rule, as fuzzylite does, but fires every rule, where
  fuzzylite 6 and 7 ignore activations below 1e-6: `firing_threshold=0.0` gives pyfuzzylite 8's
  numbers (to about 1e-15), the default fuzzylite 7's.
"""

import pathlib
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() not in (HERE, HERE.parent)]
import fuzzycore  # noqa: E402
import fuzzylite as fl  # noqa: E402

ROOT = HERE.parents[1]
DEFAULT = ROOT / "testdata" / "fuzzylite-debian" / "mamdani_SimpleDimmer.fll"
if not DEFAULT.exists():
    DEFAULT = ROOT / "fuzzy-core" / "testdata" / "paper-engine" / "paper.fll"


def main():
    path = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT
    theirs = fl.FllImporter().from_file(str(path))
    ours = fuzzycore.Engine.load(path, firing_threshold=0.0)
    ranges = ours.input_ranges
    rng = np.random.default_rng(1)
    x = np.column_stack([rng.uniform(lo, hi, 10_000) for lo, hi in ranges])
    t = time.perf_counter()
    for i, v in enumerate(theirs.input_variables):
        v.value = x[:, i]
    theirs.process()
    fl_out = np.column_stack([np.asarray(v.value, dtype=float) for v in theirs.output_variables])
    t_fl = time.perf_counter() - t
    t = time.perf_counter()
    our_out = ours.evaluate(x)
    t_ours = time.perf_counter() - t
    both_nan = np.isnan(fl_out) & np.isnan(our_out)
    diff = np.where(both_nan, 0.0, np.abs(fl_out - our_out))
    print(f"{path.name}: {len(x)} points, inputs {ours.input_names}, outputs {ours.output_names}")
    print(f"largest difference from pyfuzzylite {fl.__version__}: {np.nanmax(diff):.1e}")
    print(f"pyfuzzylite (vectorised) {t_fl / len(x) * 1e9:.0f} ns per point, fuzzycore "
          f"{t_ours / len(x) * 1e9:.0f} ns ({t_fl / t_ours:.0f}x)")


if __name__ == "__main__":
    main()
