"""The fuzzing battery's input classes: hypothesis strategies of malformed files and odd
flag values, and the predicates that tell a case's class.

>>> deep_term(2)
'p(f(f(a))).\\n'
>>> widest_interval(b"p(1..20). q(3..7)."), nesting(b"p(f(a))")
(20, 2)
"""

from __future__ import annotations

import gzip
import re
import zlib

from hypothesis import strategies as st

# --- input classes --------------------------------------------------------------------

PROGRAMS = (
    "f(a). f(b). g(a,b).\n:- g(X,Y), f(X), f(Y).\n",
    "p(X) :- q(X), not r(X).\nq(1..3). r(2).\n",
    "a :- not b.\nb :- not a.\n",
    "{ p(X) : q(X) }.\nq(a;b).\n:- p(a), p(b).\n",
    "e(1,2). e(2,1). path(X,Y) :- e(X,Y). path(X,Z) :- path(X,Y), e(Y,Z).\n",
    '#const n = 3.\nnum(1..n).\ns("x y"). t(-1). u(f(a, g(b))).\n',
)
"""Well-formed programs that the malformed ones are cut from or re-encoded."""

CLINGO_ALPHABET = "pqab(),.:-_ Xnot{}=<>!1;#%\"'\\\n\t|&@^~+*/?0123456789"
ENCODINGS = ("latin-1", "cp1252", "utf-16", "utf-16-be", "utf-32")
NON_ASCII = ("p(été).\n", 'q("ü").\n', "r(日本).\n", "s(a) :- t(ß).\nt(ß).\n", "p(\u00a0).\n")


def deep_term(depth: int) -> str:
    """``p(f(f(...f(a)...))).``: a function term nested ``depth`` deep."""
    return "p(" + "f(" * depth + "a" + ")" * depth + ").\n"


def huge_interval(upper: int) -> str:
    return f"p(1..{upper}).\n"


def _truncated(texts: tuple[str, ...]) -> st.SearchStrategy[bytes]:
    return st.sampled_from(texts).flatmap(
        lambda text: st.integers(0, len(text)).map(lambda cut: text[:cut].encode())
    )


def _invalid_utf8(data: tuple[str, int, bytes]) -> bytes:
    text, at, junk = data
    raw = text.encode()
    return raw[:at] + junk + raw[at:]


def text_bytes() -> st.SearchStrategy[bytes]:
    """Bytes of a text file gone wrong: random bytes, wrong encodings, invalid UTF-8."""
    return st.one_of(
        st.binary(max_size=200),
        st.tuples(st.sampled_from(PROGRAMS + NON_ASCII), st.sampled_from(ENCODINGS)).map(
            lambda pair: pair[0].encode(pair[1], errors="replace")
        ),
        st.tuples(
            st.sampled_from(PROGRAMS),
            st.integers(0, 40),
            st.sampled_from([b"\xff", b"\xc3", b"\xe9", b"\xed\xa0\x80", b"\x00", b"\xfe\xff"]),
        ).map(_invalid_utf8),
        st.sampled_from(PROGRAMS).map(lambda text: b"\xef\xbb\xbf" + text.encode()),
    )


def program_bytes() -> st.SearchStrategy[bytes]:
    """A malformed (or merely odd) program file: every input class of the battery."""
    return st.one_of(
        text_bytes(),
        st.text(alphabet=CLINGO_ALPHABET, max_size=80).map(str.encode),
        _truncated(PROGRAMS),
        st.sampled_from(NON_ASCII).map(str.encode),
        st.integers(1, 400).map(lambda depth: deep_term(depth).encode()),
        st.sampled_from([10**3, 10**5, 2 * 10**6, 10**8, 2**31 - 1, 2**31, 2**63]).map(
            lambda upper: huge_interval(upper).encode()
        ),
        st.integers(2, 5000).map(lambda n: ("p(" + ";".join(map(str, range(n))) + ").").encode()),
    )


def gzip_bytes(inner: bytes) -> st.SearchStrategy[bytes]:
    """A ``.gz`` file that is not one, or one cut short."""
    whole = gzip.compress(inner)
    return st.one_of(
        st.just(inner),
        st.binary(max_size=100),
        st.integers(0, len(whole) - 1).map(lambda cut: whole[:cut]),
        st.just(whole[:10] + b"\x00" * 20),
    )


NUMBERS = (
    "inf",
    "-inf",
    "nan",
    "-0",
    "0",
    "-1",
    "1e300",
    "-1e300",
    "1e-300",
    "2147483648",
    "4294967296",
    "9223372036854775808",
    "18446744073709551616",
    "1.5",
    "",
    " ",
    "0x10",
    "1_0",
    "\uff12",
)
"""Extreme, non-finite and odd numbers, for every numeric flag."""


def numbers() -> st.SearchStrategy[str]:
    return st.one_of(
        st.sampled_from(NUMBERS),
        st.integers(-(2**70), 2**70).map(str),
        st.floats().map(repr),
    )


def small_work(value: str) -> bool:
    """Whether a count flag's value is small enough to run (larger accepted counts are
    the range checks' business, :func:`tests.test_fuzz_cli`'s static part)."""
    try:
        return int(value) <= 4
    except ValueError:
        return True


def words() -> st.SearchStrategy[str]:
    """Text for flags that take names or lists (``--domain``, ``--variants``...)."""
    return st.one_of(
        st.text(alphabet=CLINGO_ALPHABET + ",:/", max_size=30),
        st.text(max_size=20),
        st.sampled_from(["", ",", ",,", "a,", "été", "f(" * 200, "a" * 5000, "-", "--help"]),
    )


# --- what class a case is in ---------------------------------------------------------


def widest_interval(raw: bytes) -> int:
    """The largest upper bound of an interval ``L..U`` in ``raw`` (0 without one)."""
    return max((int(u) for u in re.findall(rb"\.\.\s*(\d{1,30})", raw)), default=0)


def nesting(raw: bytes) -> int:
    """The deepest nesting of parentheses in ``raw``."""
    depth = deepest = 0
    for byte in raw:
        depth += (byte == ord("(")) - (byte == ord(")"))
        deepest = max(deepest, depth)
    return deepest


def damaged_deflate(raw: bytes) -> bool:
    """Whether ``raw`` is gzip whose compressed data zlib refuses (``zlib.error``)."""
    try:
        gzip.decompress(raw)
    except zlib.error:
        return True
    except (OSError, EOFError):
        return False
    return False


def is_utf8(raw: bytes) -> bool:
    try:
        raw.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return True
