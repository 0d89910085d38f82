"""Error types of spica.

Every error a user can cause derives from :class:`InputError` (a ``ValueError``): the CLI
turns it into one line on stderr and exit code 2. Its message names the file, line and
column where there is one, the parameter, and what was expected.
"""

from __future__ import annotations

import difflib
from os import PathLike
from typing import Iterable

__all__ = ["SpicaError", "InputError", "TopologyError", "MissingDependencyError", "did_you_mean"]


class SpicaError(Exception):
    """Base class of every error raised by spica."""


class InputError(SpicaError, ValueError):
    """Bad user input: a file, a parameter or an array that does not meet its contract.

    Parameters
    ----------
    message : str
        What is wrong and what was expected.
    path : str or PathLike, optional
        The file the input came from.
    line, column : int, optional
        1-based position in that file.
    parameter : str, optional
        The name of the offending parameter, key or field.
    """

    def __init__(
        self,
        message: str,
        *,
        path: str | PathLike | None = None,
        line: int | None = None,
        column: int | None = None,
        parameter: str | None = None,
    ) -> None:
        self.message = message
        self.path = None if path is None else str(path)
        self.line = line
        self.column = column
        self.parameter = parameter
        super().__init__(self._format())

    def _format(self) -> str:
        where = ""
        if self.path is not None:
            where = self.path
            if self.line is not None:
                where += f":{self.line}"
                if self.column is not None:
                    where += f":{self.column}"
            where += ": "
        what = f"{self.parameter}: " if self.parameter else ""
        return f"{where}{what}{self.message}"


class TopologyError(InputError):
    """Control nets, faces or (u, v) layouts that do not match each other."""


class MissingDependencyError(SpicaError, ImportError):
    """An optional dependency is needed; the message names the extra to install."""


def did_you_mean(name: str, known: Iterable[str]) -> str:
    """A ``"; did you mean 'x'?"`` suffix naming the closest known spelling, or ``""``."""
    close = difflib.get_close_matches(name, sorted(set(known)), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""
