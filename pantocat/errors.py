"""Errors a user can act on. The CLI turns these into one message and exit code 2."""
from __future__ import annotations

from dataclasses import dataclass


class PantocatError(Exception):
    """Base class: an error whose message is meant for the user, without a traceback."""


@dataclass
class Problem:
    """One thing wrong in an input file, located by its key path."""

    file: str
    path: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}: {self.path}" if self.path else self.file
        return f"{where}: {self.message}"


class ConfigError(PantocatError):
    """All problems found while reading one configuration, reported together."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__(self._text())

    def _text(self) -> str:
        if len(self.problems) == 1:
            return str(self.problems[0])
        lines = [f"{len(self.problems)} problems in the input:"]
        lines += [f"  - {p}" for p in self.problems]
        return "\n".join(lines)


class SolverError(PantocatError):
    """A solve that failed: says when, where and what to try."""


class DiskFullError(PantocatError):
    """A result file that did not fit on its file system (the CLI exits with code 3): names the
    file and the space it needed; nothing half-written is left behind."""

    def __init__(self, file: str, needed_bytes: float | None = None, free_bytes: float | None = None,
                 detail: str = ""):
        self.file, self.needed_bytes, self.free_bytes, self.detail = str(file), needed_bytes, free_bytes, detail
        super().__init__(file, needed_bytes, free_bytes, detail)

    def __str__(self) -> str:
        need = f", needs ~{byte_size(self.needed_bytes)}" if self.needed_bytes else ""
        free = f", {byte_size(self.free_bytes)} free there" if self.free_bytes is not None else ""
        return f"no space left on the device to write {self.file}{need}{free}" + (f"; {self.detail}" if self.detail else "")


def byte_size(n: float) -> str:
    """Bytes as a person reads them: 34.2 MB, 820 kB."""
    for unit, scale in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= scale:
            return f"{n / scale:.1f} {unit}"
    return f"{n:.0f} B"
