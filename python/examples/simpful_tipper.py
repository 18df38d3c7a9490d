"""Migration guide: simpful's own tipper (its README's Sugeno example), evaluated by simpful and by
fuzzycore.

    pip install . simpful
    python python/examples/simpful_tipper.py

simpful builds the system with objects (FuzzySet, LinguisticVariable, crisp outputs, an output
function, rules as text) and evaluates one point at a time (`set_variable`, then
`Sugeno_inference`). In fuzzycore the same system is a rule base: the terms are the same
triangles, the consequents Takagi-Sugeno terms (`constant`, and `linear` for `Food+Service+5`:
one coefficient per input, then the constant), the rules the same text with `or`. Both take the
weighted average of the rules' consequents, so the numbers agree to rounding.
"""

import pathlib
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() not in (HERE, HERE.parent)]
import fuzzycore  # noqa: E402

TIPPER = """
name: simpful_tipper
inputs:
  - name: Service
    range: [0, 10]
    terms:
      - { name: poor, type: triangle, a: 0, b: 0, c: 5 }
      - { name: good, type: triangle, a: 0, b: 5, c: 10 }
      - { name: excellent, type: triangle, a: 5, b: 10, c: 10 }
  - name: Food
    range: [0, 10]
    terms:
      - { name: rancid, type: triangle, a: 0, b: 0, c: 10 }
      - { name: delicious, type: triangle, a: 0, b: 10, c: 10 }
outputs:
  - name: Tip
    range: [0, 30]
    defuzzifier: weighted_average
    terms:
      - { name: small, type: constant, value: 5 }
      - { name: average, type: constant, value: 15 }
      - { name: generous, type: linear, coefficients: [1, 1, 5] }
rules:
  text:
    - if Service is poor or Food is rancid then Tip is small
    - if Service is good then Tip is average
    - if Service is excellent or Food is delicious then Tip is generous
"""


def simpful_tipper():
    import simpful as sf

    fs = sf.FuzzySystem(show_banner=False)
    s1 = sf.FuzzySet(function=sf.Triangular_MF(a=0, b=0, c=5), term="poor")
    s2 = sf.FuzzySet(function=sf.Triangular_MF(a=0, b=5, c=10), term="good")
    s3 = sf.FuzzySet(function=sf.Triangular_MF(a=5, b=10, c=10), term="excellent")
    fs.add_linguistic_variable("Service", sf.LinguisticVariable([s1, s2, s3], universe_of_discourse=[0, 10]))
    f1 = sf.FuzzySet(function=sf.Triangular_MF(a=0, b=0, c=10), term="rancid")
    f2 = sf.FuzzySet(function=sf.Triangular_MF(a=0, b=10, c=10), term="delicious")
    fs.add_linguistic_variable("Food", sf.LinguisticVariable([f1, f2], universe_of_discourse=[0, 10]))
    fs.set_crisp_output_value("small", 5)
    fs.set_crisp_output_value("average", 15)
    fs.set_output_function("generous", "Food+Service+5")
    fs.add_rules(
        [
            "IF (Service IS poor) OR (Food IS rancid) THEN (Tip IS small)",
            "IF (Service IS good) THEN (Tip IS average)",
            "IF (Service IS excellent) OR (Food IS delicious) THEN (Tip IS generous)",
        ]
    )

    def tips(points):
        out = []
        for service, food in points:
            fs.set_variable("Service", service)
            fs.set_variable("Food", food)
            out.append(fs.Sugeno_inference(["Tip"])["Tip"])
        return np.array(out)

    return tips


def main():
    ours = fuzzycore.Engine.from_string(TIPPER)
    theirs = simpful_tipper()
    x = np.random.default_rng(1).uniform(0, 10, size=(2000, 2))
    t = time.perf_counter()
    a = theirs(x)
    t_sf = (time.perf_counter() - t) / len(x)
    t = time.perf_counter()
    b = ours.evaluate(x)[:, 0]
    t_us = (time.perf_counter() - t) / len(x)
    print(f"simpful's README point (Service 4, Food 8): simpful {theirs([(4, 8)])[0]:.6f}, "
          f"fuzzycore {ours.evaluate([4.0, 8.0])[0]:.6f}")
    print(f"largest difference over {len(x)} points: {np.max(np.abs(a - b)):.1e}")
    print(f"per point: simpful {t_sf * 1e6:.1f} us, fuzzycore {t_us * 1e9:.0f} ns ({t_sf / t_us:,.0f}x)")


if __name__ == "__main__":
    main()
