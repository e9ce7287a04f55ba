r"""Program text before clingo reads it: bytes as UTF-8, and clingo's ASCII identifiers.

Both refusals are :class:`~reduction_lab.errors.ProgramSyntaxError`\ s at the
``file:line:column`` of the bad byte or character (columns count bytes, as clingo's do).
"""

from __future__ import annotations

from reduction_lab.errors import ProgramSyntaxError, SourceLocation

__all__ = ["check_characters", "decode_program"]


def decode_program(data: bytes, name: str) -> str:
    """Program bytes as text: UTF-8, else a :class:`ProgramSyntaxError` at the first bad byte.

    >>> decode_program(b"p(a).\\n\\xffq.", "x.lp")
    Traceback (most recent call last):
    ...
    reduction_lab.errors.ProgramSyntaxError: x.lp:2:1: byte 0xff is not UTF-8 ...
    """
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        start = error.start
        line_start = data.rfind(b"\n", 0, start) + 1
        location = SourceLocation(name, data.count(b"\n", 0, start) + 1, start - line_start + 1)
        raise ProgramSyntaxError(
            f"byte 0x{data[start]:02x} is not UTF-8 (programs are read as UTF-8)", location
        ) from None


def check_characters(text: str, name: str) -> None:
    """Refuse a non-ASCII character outside strings, comments and ``#script`` blocks.

    clingo's lexer refuses such a character too, but its message then holds a partial
    UTF-8 sequence that its Python logger cannot decode; so the engine looks first.

    >>> check_characters('p("été"). % été', "x.lp")
    >>> check_characters("p(été).", "x.lp")
    Traceback (most recent call last):
    ...
    reduction_lab.errors.ProgramSyntaxError: x.lp:1:3: lexer error, unexpected 'é' ...
    """
    if text.isascii():
        return
    index = _first_foreign_character(text)
    if index is None:
        return
    line_start = text.rfind("\n", 0, index) + 1
    line = text.count("\n", 0, index) + 1
    column = len(text[line_start:index].encode("utf-8", "surrogatepass")) + 1
    character = text[index]
    shown = repr(character)[1:-1] if character.isprintable() else f"U+{ord(character):04X}"
    raise ProgramSyntaxError(
        f"lexer error, unexpected '{shown}' (clingo's identifiers are ASCII; other "
        "characters may occur only in strings and comments)",
        SourceLocation(name, line, column),
    )


def _first_foreign_character(text: str) -> int | None:
    """The index of the first non-ASCII character that clingo's lexer would read as a token."""
    index, length, depth = 0, len(text), 0
    while index < length:
        character = text[index]
        if depth:  # inside %* ... *%, which nests
            if text.startswith("%*", index):
                depth, index = depth + 1, index + 2
            elif text.startswith("*%", index):
                depth, index = depth - 1, index + 2
            else:
                index += 1
        elif text.startswith("%*", index):
            depth, index = 1, index + 2
        elif character == "%":
            end = text.find("\n", index)
            index = length if end < 0 else end
        elif character == '"':
            index += 1
            while index < length and text[index] not in '"\n':
                index += 2 if text[index] == "\\" else 1
            index += 1
        elif text.startswith("#script", index):
            end = text.find("#end", index)
            index = length if end < 0 else end + 4
        elif not character.isascii():
            return index
        else:
            index += 1
    return None
