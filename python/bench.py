"""fuzzycore against pyfuzzylite (vectorised and per point), scikit-fuzzy and simpful on the
paper engine, and against pyfuzzylite on every example engine of fuzzylite, in one run on one
machine, with the largest difference in the numbers.

    pip install . pyfuzzylite scikit-fuzzy networkx simpful packaging
    python python/bench.py [--points 1000] [--large 100000]

Each tool evaluates the paper's rule base (fuzzy-core/testdata/paper-engine/paper.fll: seven
Gaussian terms per variable, Table 1's 49 rules, min/max, centroid) as its own file or API
defines it; then each of Debian's 18 fuzzylite examples (testdata/fuzzylite-debian/*.fll) on its
own dataset's rows. Times are the fastest of several runs, per point. fuzzycore evaluates fewer
than 8192 points on one thread and splits larger batches over every core, at least 4096 points
a thread (`--large` points).
"""

import argparse
import pathlib
import sys
import time

import numpy as np

# The installed module, not the source folder this script sits in (which has no compiled part).
HERE = pathlib.Path(__file__).resolve().parent
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() != HERE]
import fuzzycore  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FLL = ROOT / "fuzzy-core" / "testdata" / "paper-engine" / "paper.fll"
TERMS = ["NB", "NM", "NS", "Z", "PS", "PM", "PB"]
# Table 1, rows EC, columns E (robot-6pus-upu/MODEL.md 7.2).
TABLE = [
    "PB PB PB PB PM PS Z",
    "PB PB PM PM PS Z Z",
    "PB PM PM PS Z Z NS",
    "PM PS PS Z NS NS NM",
    "PS Z Z NS NM NM NB",
    "Z Z Z NM NM NB NB",
    "Z NS NS NB NB NB NB",
]
SIGMA = 0.8493218002880191


def best(f, repeat, least=0.3):
    """The fastest of at least `repeat` calls of `f` taking at least `least` seconds in all, in
    seconds (a short measurement alone would catch the processor still waking up)."""
    times = []
    start = time.perf_counter()
    while len(times) < repeat or time.perf_counter() - start < least:
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def ours(x, cells):
    # pyfuzzylite 8 integrates by the midpoint rule and fires every rule (no 1e-6 threshold).
    e = fuzzycore.Engine.load(FLL, defuzzifier=f"centroid-midpoint:{cells}", firing_threshold=0.0)
    return e, lambda: e.evaluate(x)


def pyfuzzylite(x, cells):
    import fuzzylite as fl

    e = fl.FllImporter().from_file(str(FLL))
    e.output_variables[0].defuzzifier.resolution = cells

    def vectorised():
        e.input_variables[0].value = x[:, 0]
        e.input_variables[1].value = x[:, 1]
        e.process()
        return np.asarray(e.output_variables[0].value, dtype=float)

    def per_point(n):
        out = []
        for p in x[:n]:
            e.input_variables[0].value = p[0]
            e.input_variables[1].value = p[1]
            e.process()
            out.append(float(np.asarray(e.output_variables[0].value).reshape(-1)[0]))
        return np.array(out)

    return vectorised, per_point


def scikit_fuzzy(universe_points):
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    u = np.linspace(-6, 6, universe_points)
    E, EC = ctrl.Antecedent(u, "E"), ctrl.Antecedent(u, "EC")
    U = ctrl.Consequent(u, "U", defuzzify_method="centroid")
    for v in (E, EC, U):
        for k, t in enumerate(TERMS):
            v[t] = fuzz.gaussmf(u, -6 + 2 * k, SIGMA)
    rules = [
        ctrl.Rule(E[TERMS[c]] & EC[TERMS[r]], U[cell])
        for r, row in enumerate(TABLE)
        for c, cell in enumerate(row.split())
    ]
    # No cache: each point is computed (the cache would answer repeated runs from memory).
    sim = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False)

    def per_point(points):
        out = []
        for p in points:
            sim.input["E"], sim.input["EC"] = p[0], p[1]
            sim.compute()
            out.append(sim.output["U"])
        return np.array(out)

    return per_point


def simpful_engine():
    import simpful as sf

    fs = sf.FuzzySystem(show_banner=False)
    for v in ("E", "EC", "U"):
        sets = [sf.FuzzySet(function=sf.Gaussian_MF(-6 + 2 * k, SIGMA), term=t) for k, t in enumerate(TERMS)]
        fs.add_linguistic_variable(v, sf.LinguisticVariable(sets, universe_of_discourse=[-6, 6]))
    fs.add_rules(
        [
            f"IF (E IS {TERMS[c]}) AND (EC IS {TERMS[r]}) THEN (U IS {cell})"
            for r, row in enumerate(TABLE)
            for c, cell in enumerate(row.split())
        ]
    )

    def per_point(points):
        out = []
        for p in points:
            fs.set_variable("E", p[0])
            fs.set_variable("EC", p[1])
            out.append(fs.Mamdani_inference(["U"])["U"])
        return np.array(out)

    return per_point


def fld_rows(path):
    """The rows of a fuzzylite dataset (.fld): a line of names, then space-separated numbers."""
    lines = [line.split() for line in open(path) if line.strip()]
    return np.array([[float(v) for v in row] for row in lines[1:]])


def largest_difference(a, b):
    """max |a - b| where both are numbers; equal values (infinities too) and NaN on both sides
    count as 0, NaN on one side only as infinity."""
    d = np.abs(a - b)
    d[(a == b) | (np.isnan(a) & np.isnan(b))] = 0.0
    d[np.isnan(d)] = np.inf
    return float(d.max()) if d.size else 0.0


def examples():
    """pyfuzzylite 8 (vectorised) against fuzzycore on each fuzzylite example, rows of its .fld."""
    import fuzzylite as fl

    rows = []
    for path in sorted((ROOT / "testdata" / "fuzzylite-debian").glob("*.fll")):
        e = fl.FllImporter().from_file(str(path))
        ni = len(e.input_variables)
        x = fld_rows(path.with_suffix(".fld"))[:, :ni]

        def theirs():
            for i, v in enumerate(e.input_variables):
                v.value = x[:, i]
            e.process()
            return np.column_stack([np.asarray(o.value, dtype=float).reshape(-1) for o in e.output_variables])

        # pyfuzzylite 8 fires every rule (no 1e-6 threshold); the rest is fuzzylite 7's.
        ours = fuzzycore.Engine.load(path, semantics="fuzzylite", firing_threshold=0.0)
        t_theirs = best(theirs, 5) / len(x)
        t_ours = best(lambda: ours.evaluate(x), 20) / len(x)
        # The numbers from a fresh engine: with lock-previous, pyfuzzylite's vectorised
        # evaluation takes the previous call's values (fuzzycore, the previous row's in a call).
        e = fl.FllImporter().from_file(str(path))
        mine, their = ours.evaluate(x), theirs()
        # Only where pyfuzzylite alone gives NaN is a value left out (named below).
        theirs_only = np.isnan(their) & ~np.isnan(mine)
        # Where no rule fires, fuzzylite 7 reads an empty set's maxima as its grid's (mid-range
        # for the mean of maxima); pyfuzzylite 8 gives NaN.
        empty = int(np.sum(theirs_only))
        note = f"{empty} values NaN in pyfuzzylite 8 only (empty sets)" if empty else ""
        d = largest_difference(np.where(theirs_only, 0.0, mine), np.where(theirs_only, 0.0, their))
        rows.append((path.stem, len(x), t_theirs, t_ours, d, note))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--large", type=int, default=100_000, help="points of the paper engine's large batch (0: none)")
    args = ap.parse_args()
    x = np.random.default_rng(1).uniform(-6, 6, size=(args.points, 2))
    rows = []
    for cells in (100, 1000):
        e, run = ours(x, cells)
        t_ours = best(run, 20) / len(x)
        mine = run()[:, 0]
        vec, per_point = pyfuzzylite(x, cells)
        t_vec = best(vec, 5) / len(x)
        theirs = vec()
        n = min(200, len(x))
        t_pp = best(lambda: per_point(n), 2) / n
        diff = np.nanmax(np.abs(mine - theirs))
        rows.append((f"paper engine, {cells} cells", "pyfuzzylite vectorised", t_vec, t_ours, diff))
        rows.append((f"paper engine, {cells} cells", "pyfuzzylite per point", t_pp, t_ours, np.nanmax(np.abs(mine[:n] - per_point(n)))))
    if args.large:
        xl = np.random.default_rng(2).uniform(-6, 6, size=(args.large, 2))
        e, run = ours(xl, 100)
        t_ours = best(run, 5) / len(xl)
        vec, _ = pyfuzzylite(xl, 100)
        t_vec = best(vec, 2) / len(xl)
        diff = np.nanmax(np.abs(run()[:, 0] - vec()))
        rows.append((f"paper engine, 100 cells, {args.large} points (fuzzycore on every core)", "pyfuzzylite vectorised", t_vec, t_ours, diff))
    for universe in (101, 1001):
        sk = scikit_fuzzy(universe)
        n = 20
        t_sk = best(lambda: sk(x[:n]), 2) / n
        # fuzzycore on scikit-fuzzy's own grid: the trapezoid rule on `universe` samples.
        e = fuzzycore.Engine.load(FLL, defuzzifier=f"centroid-trapezoid:{universe}")
        t_ours = best(lambda: e.evaluate(x), 20) / len(x)
        diff = np.nanmax(np.abs(e.evaluate(x[:n])[:, 0] - sk(x[:n])))
        rows.append((f"paper engine, {universe} samples", "scikit-fuzzy 0.5", t_sk, t_ours, diff))
    sp = simpful_engine()
    n = 20
    t_sp = best(lambda: sp(x[:n]), 2) / n
    e = fuzzycore.Engine.load(FLL, defuzzifier="centroid")
    t_ours = best(lambda: e.evaluate(x), 20) / len(x)
    diff = np.nanmax(np.abs(e.evaluate(x[:n])[:, 0] - sp(x[:n])))
    rows.append(("paper engine, exact centroid", "simpful", t_sp, t_ours, diff))

    def fmt(s):
        return f"{s * 1e9:.0f} ns" if s < 1e-6 else f"{s * 1e6:.1f} us" if s < 1e-3 else f"{s * 1e3:.1f} ms"

    print(f"{args.points} points; fuzzycore {fuzzycore.__version__}")
    print("| case | other tool | other | fuzzycore | ratio | largest difference |")
    print("|---|---|---|---|---|---|")
    for case, tool, t_other, t_us, diff in rows:
        print(f"| {case} | {tool} | {fmt(t_other)} | {fmt(t_us)} | {t_other / t_us:,.0f}x | {diff:.1e} |")
    print()
    print("fuzzylite's examples, each on its own dataset's rows (one thread): pyfuzzylite 8 vectorised against fuzzycore")
    print("| engine | points | pyfuzzylite 8 | fuzzycore | ratio | largest difference | |")
    print("|---|---|---|---|---|---|---|")
    ratios = []
    for name, n, t_theirs, t_us, d, note in examples():
        ratios.append(t_theirs / t_us)
        print(f"| {name} | {n} | {fmt(t_theirs)} | {fmt(t_us)} | {t_theirs / t_us:,.0f}x | {d:.1e} | {note} |")
    print(f"ratios from {min(ratios):,.0f}x to {max(ratios):,.0f}x, median {np.median(ratios):,.0f}x")


if __name__ == "__main__":
    main()
