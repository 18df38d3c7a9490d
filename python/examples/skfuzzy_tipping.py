"""Migration guide: scikit-fuzzy's tipping problem, evaluated by scikit-fuzzy and by fuzzycore.

    pip install . scikit-fuzzy networkx packaging   # scikit-fuzzy 0.5 imports packaging undeclared
    python python/examples/skfuzzy_tipping.py

scikit-fuzzy's own example (its documentation's "The Tipping Problem"): quality and service on
[0, 10] with three triangles each (`automf(3)`: poor, average, good), tip on [0, 25] with
triangles low, medium, high, and three rules. The same system as a fuzzycore YAML rule base is
below: the terms are the same triangles, the rules the same text.

What differs, and why (measured below):
- scikit-fuzzy holds every membership function as samples on its universe (`np.arange(0, 11, 1)`
  and `np.arange(0, 26, 1)` in its example), interpolates the inputs' degrees between samples,
  clips the consequents on their samples and integrates the piecewise-linear curve through them.
  A clip that falls between two samples is lost, so on its example's 1.0 steps it differs from
  the exact centroid and from the trapezoid rule on the same 26 samples (`centroid-trapezoid:26`)
  by up to 0.05 of a tip.
- On a fine universe (0.01 steps) scikit-fuzzy's answer is fuzzycore's exact centroid to 5e-14:
  the differences are scikit-fuzzy's sampling, not a difference of method.
- The change for a scikit-fuzzy user: the system is a rule-base file or string (YAML here; .fll,
  .fis and FCL too) instead of Antecedent/Consequent/Rule objects, and `evaluate` takes every
  point at once instead of `sim.input[...] = ...; sim.compute()` per point.
"""

import pathlib
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() not in (HERE, HERE.parent)]
import fuzzycore  # noqa: E402

TIPPER = """
name: tipping
inputs:
  - name: quality
    range: [0, 10]
    terms:
      - { name: poor, type: triangle, a: 0, b: 0, c: 5 }
      - { name: average, type: triangle, a: 0, b: 5, c: 10 }
      - { name: good, type: triangle, a: 5, b: 10, c: 10 }
  - name: service
    range: [0, 10]
    terms:
      - { name: poor, type: triangle, a: 0, b: 0, c: 5 }
      - { name: average, type: triangle, a: 0, b: 5, c: 10 }
      - { name: good, type: triangle, a: 5, b: 10, c: 10 }
outputs:
  - name: tip
    range: [0, 25]
    terms:
      - { name: low, type: triangle, a: 0, b: 0, c: 13 }
      - { name: medium, type: triangle, a: 0, b: 13, c: 25 }
      - { name: high, type: triangle, a: 13, b: 25, c: 25 }
rules:
  text:
    - if quality is poor or service is poor then tip is low
    - if service is average then tip is medium
    - if service is good or quality is good then tip is high
"""


def scikit_fuzzy(step):
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    quality = ctrl.Antecedent(np.arange(0, 10 + step / 2, step), "quality")
    service = ctrl.Antecedent(np.arange(0, 10 + step / 2, step), "service")
    tip = ctrl.Consequent(np.arange(0, 25 + step / 2, step), "tip")
    quality.automf(3)
    service.automf(3)
    tip["low"] = fuzz.trimf(tip.universe, [0, 0, 13])
    tip["medium"] = fuzz.trimf(tip.universe, [0, 13, 25])
    tip["high"] = fuzz.trimf(tip.universe, [13, 25, 25])
    rules = [
        ctrl.Rule(quality["poor"] | service["poor"], tip["low"]),
        ctrl.Rule(service["average"], tip["medium"]),
        ctrl.Rule(service["good"] | quality["good"], tip["high"]),
    ]
    sim = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False)

    def tips(points):
        out = []
        for q, s in points:
            sim.input["quality"], sim.input["service"] = q, s
            sim.compute()
            out.append(sim.output["tip"])
        return np.array(out)

    return tips


def main():
    points = np.array([[6.5, 9.8], [3.0, 4.0], [9.0, 1.0], [5.0, 5.0], [0.5, 8.5]])
    exact = fuzzycore.Engine.from_string(TIPPER)
    on_grid = fuzzycore.Engine.from_string(TIPPER, defuzzifier="centroid-trapezoid:26")
    coarse, fine = scikit_fuzzy(1.0), scikit_fuzzy(0.01)
    print("quality service | scikit-fuzzy (1.0 steps)  fuzzycore trapezoid:26 | scikit-fuzzy (0.01)  fuzzycore exact")
    sk_c, sk_f = coarse(points), fine(points)
    ours_c, ours_e = on_grid.evaluate(points)[:, 0], exact.evaluate(points)[:, 0]
    for p, a, b, c, d in zip(points, sk_c, ours_c, sk_f, ours_e):
        print(f"{p[0]:7.1f} {p[1]:7.1f} | {a:24.6f} {b:22.6f} | {c:19.6f} {d:16.6f}")
    print(f"largest difference: {np.abs(sk_c - ours_c).max():.1e} on scikit-fuzzy's grid, "
          f"{np.abs(sk_f - ours_e).max():.1e} from the exact centroid at 0.01 steps")
    # Speed, per point.
    x = np.random.default_rng(1).uniform(0, 10, size=(100_000, 2))
    t = time.perf_counter()
    exact.evaluate(x)
    ours = (time.perf_counter() - t) / len(x)
    t = time.perf_counter()
    coarse(x[:200])
    theirs = (time.perf_counter() - t) / 200
    print(f"per point: scikit-fuzzy {theirs * 1e6:.0f} us, fuzzycore {ours * 1e9:.0f} ns ({theirs / ours:,.0f}x)")


if __name__ == "__main__":
    main()
