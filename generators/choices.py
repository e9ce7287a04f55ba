"""One source of random choices for both hypothesis and seeded generation.

Every generator in :mod:`reduction_lab.generators` is written once against the
:class:`Chooser` protocol. :class:`RandomChooser` drives it from a
``random.Random(seed)`` (for the CLI and the benchmarks); :class:`DrawChooser`
drives it from hypothesis' ``draw`` (for the property tests), so that hypothesis
can shrink a failing input: every choice shrinks towards its *simplest* value,
which by convention is the lowest integer, the first option and ``False``.

>>> chooser = RandomChooser.from_seed(7)
>>> chooser.integer(1, 3) in (1, 2, 3)
True
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol, TypeVar

from hypothesis import strategies as st

T = TypeVar("T")


class Chooser(Protocol):
    """The choices a generator may make; each one shrinks to its first/lowest option."""

    def integer(self, low: int, high: int) -> int:
        """An integer in ``[low, high]`` (shrinks to ``low``)."""
        ...

    def choice(self, options: Sequence[T]) -> T:
        """One of ``options`` (shrinks to ``options[0]``)."""
        ...

    def flag(self, probability: float) -> bool:
        """``True`` with the given probability (shrinks to ``False``)."""
        ...

    def items(self, low: int, high: int, build: Callable[[Chooser], T]) -> list[T]:
        """Between ``low`` and ``high`` items made by ``build`` (which makes its own choices
        with the chooser it is given); shrinks by deleting items, as hypothesis' lists do."""
        ...


@dataclass
class RandomChooser:
    """Choices from a seeded ``random.Random``: the same seed, the same choices."""

    rng: random.Random

    @staticmethod
    def from_seed(seed: int) -> RandomChooser:
        return RandomChooser(random.Random(seed))

    def integer(self, low: int, high: int) -> int:
        return self.rng.randint(low, high)

    def choice(self, options: Sequence[T]) -> T:
        return options[self.rng.randrange(len(options))]

    def flag(self, probability: float) -> bool:
        return self.rng.random() < probability

    def items(self, low: int, high: int, build: Callable[[Chooser], T]) -> list[T]:
        return [build(self) for _ in range(self.integer(low, high))]


@dataclass
class DrawChooser:
    """Choices drawn by hypothesis, so that every one of them can be shrunk."""

    draw: st.DrawFn

    def integer(self, low: int, high: int) -> int:
        return self.draw(st.integers(low, high))

    def choice(self, options: Sequence[T]) -> T:
        return options[self.draw(st.integers(0, len(options) - 1))]

    def flag(self, probability: float) -> bool:
        if probability <= 0:
            return False
        if probability >= 1:
            return True
        # 0 shrinks to False; the threshold keeps roughly the intended frequency.
        return self.draw(st.integers(0, 999)) >= 1000 - round(1000 * probability)

    def items(self, low: int, high: int, build: Callable[[Chooser], T]) -> list[T]:
        # Each item is a strategy of its own inside st.lists, so hypothesis sees item
        # boundaries and can delete any one item while shrinking.
        @st.composite
        def item(draw: st.DrawFn) -> T:
            return build(DrawChooser(draw))

        return list(self.draw(st.lists(item(), min_size=low, max_size=high)))
