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


class ConfigErrors(ConfigError):
    """Several problems found in one pass (e.g. every invalid field of a file); one `file:line: field: what` each."""

    def __init__(self, errors: list[ConfigError]):
        if not errors:
            raise ValueError("ConfigErrors needs at least one error")
        self.errors = list(errors)
        first = self.errors[0]
        super().__init__(first.message, first.file, first.line, first.field)

    def __str__(self) -> str:
        return "\n".join(ConfigError.__str__(e) for e in self.errors)


def error_lines(e: ConfigError) -> list[str]:
    """The one-line messages of a ConfigError (several for ConfigErrors)."""
    return [ConfigError.__str__(x) for x in getattr(e, "errors", [e])]


def raise_all(errors: list[ConfigError]) -> None:
    """Raise nothing, the one error, or all of them as ConfigErrors."""
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise ConfigErrors(errors)
