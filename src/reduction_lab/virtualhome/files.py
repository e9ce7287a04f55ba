"""Reading and writing the planner's input files, every failure one line naming the file.

Text is UTF-8: a byte that is not is an error at ``file:line:col`` (the column counted
in characters), never a ``UnicodeDecodeError``, and the bytes are never echoed. A NUL
byte marks a binary file. A name ending in ``.gz`` is gzip: a file that is not gzip, or
a gzip stream cut short, is an error naming the file (Python's ``EOFError`` for a
truncated stream would otherwise read as an interrupt). A file written with
:func:`writing` is removed when the writing fails, so no half-written file is left.

>>> decode_text("wash\\ncafé\\n".encode(), "plan.txt")
'wash\\ncafé\\n'
>>> decode_text(b"find(2)\\nwash(\\xff)\\n", "plan.txt")
Traceback (most recent call last):
reduction_lab.errors.ReductionLabError: plan.txt:2:6: not UTF-8 text (byte 0xff)
"""

from __future__ import annotations

import gzip
import json
import os
import zlib
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any, BinaryIO, cast

from reduction_lab.errors import ReductionLabError, SourceLocation


def _location(data: bytes, offset: int, filename: str, first_line: int) -> SourceLocation:
    """The line and column (1-based, the column in characters) of byte ``offset``."""
    start = data.rfind(b"\n", 0, offset) + 1
    line = first_line + data.count(b"\n", 0, start)
    column = len(data[start:offset].decode("utf-8", errors="replace")) + 1
    return SourceLocation(filename, line, column)


def decode_text(data: bytes, filename: str, first_line: int = 1) -> str:
    """``data`` as UTF-8 text; an undecodable or NUL byte is an error at its line and column.

    ``first_line`` is the line number of ``data``'s first line (for one line of a file).
    """
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        where = _location(data, error.start, filename, first_line)
        raise ReductionLabError(f"not UTF-8 text (byte 0x{data[error.start]:02x})", where) from None
    nul = data.find(b"\0")
    if nul >= 0:
        where = _location(data, nul, filename, first_line)
        raise ReductionLabError("a binary file, not text (a NUL byte)", where)
    return text


def _cannot(path: Path, verb: str, error: OSError) -> ReductionLabError:
    return ReductionLabError(f"{path}: cannot {verb} ({error.strerror or error})")


def read_text(path: Path) -> str:
    """The whole file as UTF-8 text (:func:`decode_text`)."""
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise _cannot(path, "read", error) from None
    return decode_text(data, str(path))


def read_json(path: Path) -> Any:
    """The JSON value of a file; invalid JSON is an error at its line and column."""
    text = read_text(path)
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        where = SourceLocation(str(path), error.lineno, error.colno)
        raise ReductionLabError(f"invalid JSON: {error.msg}", where) from None


def _open_binary(path: Path) -> BinaryIO:
    if path.suffix == ".gz":
        return cast(BinaryIO, gzip.open(path, "rb"))
    return path.open("rb")


def iter_lines(path: Path) -> Iterator[tuple[int, str]]:
    """``(line number, line)`` of a text file (gunzipped when its name ends in ``.gz``),
    each line decoded as UTF-8 on its own, so that an error names its line."""
    path = Path(path)
    number = 0
    try:
        with _open_binary(path) as handle:
            for number, raw in enumerate(handle, start=1):
                yield number, decode_text(raw, str(path), number)
    except gzip.BadGzipFile as error:
        if str(error).startswith("Not a gzipped file"):  # the file's bytes are not echoed
            raise ReductionLabError(f"{path}: not a gzip file, though named .gz") from None
        raise ReductionLabError(f"{path}: a damaged gzip file ({error})") from None
    except EOFError:
        raise ReductionLabError(
            f"{path}: a truncated gzip file (its compressed data ends in line {number + 1})"
        ) from None
    except zlib.error as error:
        raise ReductionLabError(f"{path}: a damaged gzip file ({error})") from None
    except OSError as error:
        raise _cannot(path, "read", error) from None


def _open_for_writing(path: Path) -> IO[str]:
    # The caller closes it in its own `with`, after the open has been checked.
    if path.suffix == ".gz":
        return cast(IO[str], gzip.open(path, "wt", encoding="utf-8"))
    return path.open("w", encoding="utf-8")


def _open_for_appending(path: Path) -> IO[str]:
    if path.suffix == ".gz":  # a new gzip member: readers see one stream
        return cast(IO[str], gzip.open(path, "at", encoding="utf-8"))
    return path.open("a", encoding="utf-8")


@contextmanager
def writing(path: Path, *, append: bool = False) -> Iterator[IO[str]]:
    """A text file open for writing (gzipped when its name ends in ``.gz``; ``append``:
    after what it holds, in a gzip file as a new gzip member).

    Failing to open or write it is an error naming it; on any error (not an interrupt,
    which keeps what was written) a new file is removed, so none is left half-written
    (a file appended to keeps what it held: :func:`read_whole_lines` drops a line cut
    short).
    """
    path = Path(path)
    try:
        handle = _open_for_appending(path) if append else _open_for_writing(path)
    except OSError as error:
        raise _cannot(path, "write", error) from None
    try:
        with handle:
            yield handle
    except OSError as error:
        if not append:
            path.unlink(missing_ok=True)
        raise _cannot(path, "write", error) from None
    except Exception:
        if not append:
            path.unlink(missing_ok=True)
        raise


@dataclass(frozen=True)
class WholeLines:
    """The whole lines of a file (each without its newline), and what was cut short
    after them: a last line without its newline, or a gzip stream that ends early."""

    lines: tuple[bytes, ...]
    dropped: int = 0  # bytes of text after the last newline
    stream_cut: bool = False  # a gzip stream cut short or damaged after these lines

    @property
    def clean(self) -> bool:
        return not self.dropped and not self.stream_cut


def _gunzip_prefix(path: Path, raw: bytes) -> tuple[bytes, bool]:
    """What the gzip members of ``raw`` decompress to, up to where they are cut short,
    and whether they are."""
    if raw and not raw.startswith(b"\x1f\x8b"):
        raise ReductionLabError(f"{path}: not a gzip file, though named .gz")
    text, rest = bytearray(), raw
    while rest:
        member = zlib.decompressobj(wbits=31)
        try:
            text += member.decompress(rest)
        except zlib.error:
            return bytes(text), True
        if not member.eof:
            return bytes(text), True
        rest = member.unused_data
    return bytes(text), False


def read_whole_lines(path: Path) -> WholeLines:
    """A file's whole lines (gunzipped when its name ends in ``.gz``), tolerating an end
    cut short by a hard kill during a write: what follows the last whole line is
    reported, not read."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise _cannot(path, "read", error) from None
    text, cut = _gunzip_prefix(path, raw) if path.suffix == ".gz" else (raw, False)
    keep = text.rfind(b"\n") + 1
    return WholeLines(tuple(text[:keep].split(b"\n")[:-1]), len(text) - keep, cut)


def replace_lines(path: Path, lines: Iterable[bytes]) -> None:
    """Write ``lines`` (each without its newline) as the whole file, to a temporary file
    beside it renamed over it: an interrupt leaves the old file or the new one."""
    path = Path(path)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with temporary.open("wb") as raw:
            if path.suffix == ".gz":
                with gzip.GzipFile(fileobj=raw, mode="wb") as packed:
                    packed.writelines(line + b"\n" for line in lines)
            else:
                raw.writelines(line + b"\n" for line in lines)
        os.replace(temporary, path)
    except OSError as error:
        raise _cannot(path, "write", error) from None
    finally:
        temporary.unlink(missing_ok=True)
