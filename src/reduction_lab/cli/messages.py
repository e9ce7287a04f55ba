"""How the command line words its errors: one line, ``reduction-lab: error: WHERE: WHAT``.

Library errors name the library's parameter (``ReductionLabError.parameter``);
:func:`error_text` renders it as the flag (:data:`PARAMETER_FLAGS`). click's own usage
errors (a bad flag value, a missing or unknown option) are reworded by
:func:`usage_error_text` into the same form, WHERE being the flag.
"""

from __future__ import annotations

import re

import click

from reduction_lab.errors import ReductionLabError

PARAMETER_FLAGS: dict[str, str] = {
    "domain": "--domain",
    "seed": "--seed",
    "relations": "--relation",
    "mode": "--mode",
    "part": "--part",
    "assign": "--assign",
    "project": "--project",
    "max_rules": "--max-ground-rules",
    "oracle": "--oracle",
    "variant": "--variant",
    "variants": "--variants",
    "skeletons": "--skeletons",
    "out": "--out",
    "instances": "--instances",
    "workers": "--workers",
    "embeddings": "--embeddings",
    "scene": "--scene",
    "data_dir": "--data-dir",
}
"""The flag of each library parameter that a :class:`ReductionLabError` may name."""


ERROR_PREFIX = "reduction-lab: error: "
"""How every error line starts: ``reduction-lab: error: WHERE: WHAT``."""


def error_text(error: ReductionLabError) -> str:
    """The one-line message of a library error, its parameter rendered as the flag:
    ``WHERE: WHAT``, WHERE being ``file:line:col``, the flag, or what the error names."""
    if error.parameter is None:
        return str(error)
    flag = PARAMETER_FLAGS.get(error.parameter, error.parameter)
    where = "" if error.location is None else f"{error.location}: "
    return f"{where}{error.subject(flag)}: {error.message}"


_OPTION_SAYS = re.compile(r"^Option '([^']+)' (.*)$", re.DOTALL)
_CLICK_SAYS = (
    (re.compile(r"^No such command '(.*)'\.?$", re.DOTALL), "{0}: no such command"),
    (re.compile(r"^Got unexpected extra arguments? \((.*)\)$", re.DOTALL), "{0}: extra argument"),
)


def _hint(error: click.BadParameter) -> str | None:
    """The flag (or argument) a click usage error is about, without quotes."""
    if isinstance(error.param_hint, str):
        return error.param_hint.split(" / ")[0].strip("'\"")
    if error.param_hint:
        return str(next(iter(error.param_hint))).strip("'\"")
    if isinstance(error.param, click.Option) and error.param.opts:
        return max(error.param.opts, key=len)
    if isinstance(error.param, click.Argument):
        return error.param.make_metavar(error.ctx) if error.ctx else error.param.name
    return None


def _sentence(text: str) -> str:
    """click's message as a clause: one line, no final period."""
    text = " ".join(text.split())
    return text[:-1] if text.endswith(".") and not text.endswith("..") else text


def usage_error_text(error: click.UsageError) -> str:
    """The one-line ``WHERE: WHAT`` of a click usage error (bad flag value, missing or
    unknown option, extra argument), WHERE being the flag when click knows it."""
    if isinstance(error, click.MissingParameter):
        where = _hint(error)
        extra = f" ({_sentence(error.message)})" if error.message else ""
        return (
            f"{where}: missing, it is required{extra}"
            if where
            else _sentence(error.format_message())
        )
    if isinstance(error, click.BadParameter):
        where = _hint(error)
        message = _sentence(error.message)
        return f"{where}: {message}" if where else message
    if isinstance(error, click.NoSuchOption):
        close = f" (did you mean {', '.join(error.possibilities)}?)" if error.possibilities else ""
        return f"{error.option_name}: no such option{close}"
    if isinstance(error, click.BadOptionUsage):
        said = _OPTION_SAYS.match(error.message)
        if said:
            return f"{said.group(1)}: {_sentence(said.group(2))}"
        return f"{error.option_name}: {_sentence(error.message)}"
    message = _sentence(error.format_message())
    for pattern, form in _CLICK_SAYS:
        said = pattern.match(message)
        if said:
            return form.format(said.group(1))
    return message


__all__ = ["ERROR_PREFIX", "PARAMETER_FLAGS", "error_text", "usage_error_text"]
