"""fuzzy-core for Python: fuzzy inference engines (Mamdani, Takagi-Sugeno, Tsukamoto) read from
YAML, fuzzylite's .fll, MATLAB's .fis or FCL, evaluated on numpy arrays.

Example (from the repository's root)::

    import fuzzycore
    engine = fuzzycore.Engine.load("fuzzy-core/rule-bases/paper_table1.yaml")
    engine.evaluate([[-6.0, -6.0], [0.0, 0.0]])          # shape (2, 1)
"""

from ._fuzzycore import Engine, FuzzyError, FuzzyPi, __version__

__all__ = ["Engine", "FuzzyError", "FuzzyPi", "__version__"]
