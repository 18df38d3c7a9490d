"""fuzzycore from Python: loading, evaluation against fuzzylite's own numbers, errors."""

import math
import pathlib

import numpy as np
import pytest

import fuzzycore

ROOT = pathlib.Path(__file__).resolve().parents[2]
PAPER = ROOT / "fuzzy-core" / "rule-bases" / "paper_table1.yaml"
DEBIAN = ROOT / "testdata" / "fuzzylite-debian"


def test_paper_engine_value_and_metadata():
    e = fuzzycore.Engine.load(PAPER)
    assert e.name == "paper_table1"
    assert e.input_names == ["E", "EC"] and e.output_names == ["U"]
    assert e.input_ranges == [(-6.0, 6.0), (-6.0, 6.0)]
    assert e.terms["E"] == ["NB", "NM", "NS", "Z", "PS", "PM", "PB"]
    u = e.evaluate(np.array([[-6.0, -6.0]]))
    assert u.shape == (1, 1) and u.dtype == np.float64
    assert abs(u[0, 0] - 5.3222103698428649) < 1e-12
    # One point, 1-D in and out; lists are converted.
    assert e.evaluate([-6.0, -6.0]).shape == (1,)
    assert e.evaluate([[0.0, 0.0], [1.0, 2.0]]).shape == (2, 1)


def test_batch_is_row_by_row_bit_for_bit():
    e = fuzzycore.Engine.load(PAPER)
    x = np.random.default_rng(7).uniform(-7, 7, size=(20_000, 2))
    batch = e.evaluate(x)
    rows = np.array([e.evaluate(p) for p in x[:500]])
    assert np.array_equal(batch[:500], rows)
    # Column-major and non-contiguous inputs give the same numbers.
    assert np.array_equal(e.evaluate(np.asfortranarray(x)), batch)
    assert np.array_equal(e.evaluate(np.hstack([x, x])[:, :2]), batch)


def test_from_string_every_format():
    for fmt in ["yaml", "fll", "fis", "fcl"]:
        path = PAPER if fmt == "yaml" else DEBIAN / f"mamdani_SimpleDimmer.{fmt}"
        if not path.exists():
            pytest.skip(f"{path} is absent")
        e = fuzzycore.Engine.from_string(path.read_text(encoding="latin-1"), fmt)
        assert e.input_names and e.output_names


@pytest.mark.skipif(not DEBIAN.exists(), reason="testdata/fuzzylite-debian is absent")
@pytest.mark.parametrize("fmt", ["fll", "fis", "fcl"])
def test_fuzzylites_examples_give_fuzzylites_numbers(fmt):
    """Each of Debian's fuzzylite examples in each format, read with fuzzylite 6.0's semantics,
    gives fuzzylite 6.0's own evaluation of that file on every row, to 1e-6 (rows in order)."""
    agree = 0
    files = sorted(DEBIAN.glob(f"*.{fmt}"))
    assert files
    for path in files:
        reference = DEBIAN / f"{path.name}.fld"
        if not reference.exists():
            continue
        e = fuzzycore.Engine.load(path, semantics="fuzzylite6")
        lines = reference.read_text().split("\n")
        rows = np.array([[float(w) for w in l.split()] for l in lines[1:] if l.strip()])
        ni = len(e.input_names)
        ours = e.evaluate(rows[:, :ni])
        theirs = rows[:, ni:]
        same = np.isclose(ours, theirs, rtol=1e-6, atol=1e-6, equal_nan=True).all()
        agree += bool(same)
    assert agree == len(files), f"{agree} of {len(files)}"


def test_errors_say_what_and_where(tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.fll"):
        fuzzycore.Engine.load(ROOT / "missing.fll")
    # A file's own errors name it, with the line and column.
    bad = tmp_path / "bad_term.fll"
    bad.write_text("Engine: e\nInputVariable: x\n  range: 0 1\n  term: A Triangel 0 0.5 1\n")
    with pytest.raises(fuzzycore.FuzzyError, match=r"bad_term\.fll: line 4, column 9: term `A`"):
        fuzzycore.Engine.load(bad)
    with pytest.raises(fuzzycore.FuzzyError, match=r"line 4, column 16"):
        fuzzycore.Engine.from_string("name: a\ninputs:\n  - name: x\n    range: [0, 1e400]\n")
    with pytest.raises(fuzzycore.FuzzyError, match="not a rule-base format"):
        fuzzycore.Engine.from_string("", "xml")
    e = fuzzycore.Engine.load(PAPER)
    with pytest.raises(fuzzycore.FuzzyError, match="2 inputs"):
        e.evaluate([[1.0, 2.0, 3.0]])
    # The refused row as Python counts it.
    with pytest.raises(fuzzycore.FuzzyError, match=r"row 1 of x \(counting from 0\): input `E` is NaN"):
        e.evaluate([[0.0, 0.0], [math.nan, 0.0]])
    with pytest.raises(fuzzycore.FuzzyError, match="1-D or 2-D"):
        e.evaluate(np.zeros((2, 2, 2)))
    with pytest.raises(fuzzycore.FuzzyError, match="semantics `nonsense`"):
        fuzzycore.Engine.load(PAPER, semantics="nonsense")
    assert issubclass(fuzzycore.FuzzyError, ValueError)


def test_semantics_and_defuzzifier():
    exact = fuzzycore.Engine.load(PAPER)
    grid = fuzzycore.Engine.load(PAPER, defuzzifier="centroid-midpoint:100")
    x = [[1.3, -2.1]]
    a, b = exact.evaluate(x)[0, 0], grid.evaluate(x)[0, 0]
    assert a != b and abs(a - b) < 1e-2


def test_surface_and_conversion():
    e = fuzzycore.Engine.load(PAPER)
    xs, ys, values = e.surface(nx=7, ny=5)
    assert xs.shape == (7,) and ys.shape == (5,) and values.shape == (5, 7)
    # The surface is the engine's value at each (x, y).
    assert values[2, 3] == e.evaluate([xs[3], ys[2]])[0]
    # Written as .fll and read back, it is evaluated as fuzzylite evaluates that file
    # (fuzzylite's semantics, where the YAML engine had the exact ones with fuzzylite's grid):
    # the same to within what the two semantics differ by.
    grid = fuzzycore.Engine.load(PAPER, defuzzifier="centroid-midpoint:100")
    text = grid.to_string("fll")
    assert text.startswith("Engine: paper_table1")
    back = fuzzycore.Engine.from_string(text, "fll")
    x = np.random.default_rng(3).uniform(-6, 6, size=(200, 2))
    assert np.allclose(back.evaluate(x), grid.evaluate(x), rtol=0, atol=1e-5)
    # The exact centroid has no .fll form: the error says so.
    with pytest.raises(fuzzycore.FuzzyError, match="midpoint"):
        e.to_string("fll")


def test_firing_threshold():
    loose = fuzzycore.Engine.load(PAPER, defuzzifier="centroid-midpoint:100", firing_threshold=0.0)
    strict = fuzzycore.Engine.load(
        PAPER, defuzzifier="centroid-midpoint:100", firing_threshold=1e-6
    )
    x = np.random.default_rng(1).uniform(-6, 6, size=(200, 2))
    # Rules below 1e-6 move the centroid by up to about 1e-5 (pyfuzzylite 8 fires them all).
    d = np.abs(loose.evaluate(x) - strict.evaluate(x)).max()
    assert 1e-9 < d < 1e-4


def test_dict_inputs_give_dict_outputs():
    e = fuzzycore.Engine.load(PAPER)
    x = np.random.default_rng(5).uniform(-6, 6, size=(50, 2))
    out = e.evaluate({"E": x[:, 0], "EC": list(x[:, 1])})
    assert list(out) == ["U"] and np.array_equal(out["U"], e.evaluate(x)[:, 0])
    with pytest.raises(fuzzycore.FuzzyError, match="`X` is not an input"):
        e.evaluate({"E": [0.0], "EC": [0.0], "X": [1.0]})
    with pytest.raises(fuzzycore.FuzzyError, match="no values for the input `EC`"):
        e.evaluate({"E": [0.0]})
    with pytest.raises(fuzzycore.FuzzyError, match="has 2 values"):
        e.evaluate({"E": [0.0], "EC": [0.0, 1.0]})
    with pytest.raises(fuzzycore.FuzzyError, match="input `E`: expected a 1-D array"):
        e.evaluate({"E": 0.0, "EC": 0.0})


def test_fuzzy_pi_steps_resets_and_analyses():
    e = fuzzycore.Engine.load(PAPER)
    c = fuzzycore.FuzzyPi(
        e, {"k_e": 0.1, "k_ec": 0.01, "form": {"incremental": {"k_du": 0.5}}, "ts": 0.01}
    )
    first = [c.step(1.0, y) for y in (0.0, 0.2, 0.5)]
    c.reset()
    assert [c.step(1.0, y) for y in (0.0, 0.2, 0.5)] == first
    # Table 1 gives PB for E = NB: with the default e = y - r, a measurement below the
    # setpoint raises the command.
    assert first[0] > 0 and c.last_fuzzy_output != 0
    report = c.stability([[-1.0]], [1.0], [1.0])
    assert {"local_gains", "loop_gains", "sampled", "continuous", "margin"} <= set(report)
    assert isinstance(report["sampled"]["stable"], bool)
    paper = fuzzycore.FuzzyPi.paper_table3(e, 0.001)
    assert paper.step(0.0, 0.0) == 0.0
    with pytest.raises(fuzzycore.FuzzyError, match="config"):
        fuzzycore.FuzzyPi(e, {"k_e": 0.1})


def test_firing_strengths_explain_an_output():
    e = fuzzycore.Engine.load(PAPER)
    assert len(e.rules) == 49 and e.rules[0].startswith("if E is NB and EC is NB")
    w = e.firing_strengths([-6.0, -6.0])
    assert w.shape == (49,) and w[0] == 1.0
    x = np.random.default_rng(2).uniform(-6, 6, size=(30, 2))
    ws = e.firing_strengths(x)
    assert ws.shape == (30, 49) and (ws >= 0).all() and (ws <= 1).all()
    # The strongest rule at a point is the table cell of its nearest terms.
    k = int(np.argmax(e.firing_strengths([2.1, -3.9])))
    assert e.rules[k].startswith("if E is PS and EC is NM")
    with pytest.raises(fuzzycore.FuzzyError, match="row 0 of x .*NaN"):
        e.firing_strengths([math.nan, 0.0])
