from os import PathLike
from typing import Any, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

class FuzzyError(ValueError):
    """What fuzzy-core refused, with the library's message (file, line, column, rule, variable)."""

class Engine:
    """A fuzzy inference engine, validated once, evaluated on numpy arrays."""

    @staticmethod
    def load(
        path: Union[str, PathLike[str]],
        format: Optional[str] = None,
        semantics: Optional[str] = None,
        defuzzifier: Optional[str] = None,
        firing_threshold: Optional[float] = None,
    ) -> "Engine":
        """Reads a rule base from a file (.yaml/.yml, .fll, .fis, .fcl, or `format`), evaluated
        as `semantics` says (exact, fuzzylite, fuzzylite6, matlab, octave; default the file's
        tool's), every output's defuzzifier replaced by `defuzzifier` if given. Raises
        `FileNotFoundError` for a missing file and `FuzzyError` (naming the file, line and
        column) for one fuzzy-core refuses."""
    @staticmethod
    def from_string(
        text: str,
        format: str = "yaml",
        semantics: Optional[str] = None,
        defuzzifier: Optional[str] = None,
        firing_threshold: Optional[float] = None,
    ) -> "Engine":
        """Reads a rule base from a string in `format` (yaml, fll, fis or fcl)."""
    @property
    def name(self) -> str: ...
    @property
    def input_names(self) -> list[str]: ...
    @property
    def output_names(self) -> list[str]: ...
    @property
    def input_ranges(self) -> list[tuple[float, float]]: ...
    @property
    def output_ranges(self) -> list[tuple[float, float]]: ...
    @property
    def terms(self) -> dict[str, list[str]]:
        """Each variable's term names."""
    @property
    def rules(self) -> list[str]:
        """The rules' texts, in order."""
    def firing_strengths(self, x: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Each rule's firing strength at each point: shape (n, rules), or (rules,)."""
    def to_string(self, format: str) -> str:
        """The rule base written in `format` (yaml, fll, fis or fcl)."""
    def surface(
        self,
        x: int = 0,
        y: int = 1,
        output: int = 0,
        nx: int = 61,
        ny: int = 61,
        held: Optional[Sequence[float]] = None,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(xs, ys, values of shape (ny, nx)): `output` over inputs `x` and `y`."""
    @overload
    def evaluate(self, x: dict[str, npt.ArrayLike]) -> dict[str, npt.NDArray[np.float64]]: ...
    @overload
    def evaluate(
        self, x: Union[npt.ArrayLike, Sequence[Sequence[float]]]
    ) -> npt.NDArray[np.float64]:
        """Rows of `x` (shape (n, inputs), or one point of shape (inputs,)) to outputs
        (shape (n, outputs), or (outputs,)), in order, with the GIL released; a dict of input
        columns gives a dict of output columns."""

class FuzzyPi:
    """fuzzy-pi's fuzzy PI controller over an engine (inputs E, EC; output U)."""

    def __init__(self, engine: Engine, config: dict[str, Any]) -> None: ...
    @staticmethod
    def paper_table3(engine: Engine, ts: float) -> "FuzzyPi": ...
    def step(self, setpoint: float, measurement: float) -> float: ...
    def reset(self) -> None: ...
    @property
    def last_fuzzy_output(self) -> float: ...
    def stability(
        self, a: Sequence[Sequence[float]], b: Sequence[float], c: Sequence[float]
    ) -> dict[str, Any]: ...
