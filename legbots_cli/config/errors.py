"""The one error type of bad input: names the file, line and field, and maps to exit code 2."""

from __future__ import annotations


class ConfigError(Exception):
    """Bad input: a malformed file, an unknown name, a value out of range, a missing file."""

    def __init__(self, message: str, file: str | None = None, line: int | None = None, field: str | None = None):
        self.message = message
        self.file = file
        self.line = line
        self.field = field
        super().__init__(str(self))

    def __str__(self) -> str:
        where = ""
        if self.file:
            where = f"{self.file}:{self.line}: " if self.line else f"{self.file}: "
        fld = f"{self.field}: " if self.field else ""
        return f"{where}{fld}{self.message}"
