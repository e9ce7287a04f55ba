"""Similarity of embeddings: cosine, unit vectors and dot products over sparse (mapping)
or dense (sequence) vectors, as SGR compares a plan's terms with the environment's
("cosine similarities (cos θ = a·b / |a||b|) between plan element embeddings and
environmental component embeddings")."""

from __future__ import annotations

import math
import operator
from collections.abc import Mapping, Sequence

from reduction_lab.errors import ReductionLabError

Vector = Mapping[str, float] | Sequence[float]
"""An embedding: sparse (term weights) or dense."""


def cosine(a: Vector, b: Vector) -> float:
    """cos θ = a·b / (|a| |b|) for two sparse (mapping) or two dense (sequence) vectors;
    0 when either is the zero vector."""
    if isinstance(a, Mapping) and isinstance(b, Mapping):
        if len(a) > len(b):
            a, b = b, a
        dot = sum(value * b.get(key, 0.0) for key, value in a.items())
        norm_a = math.sqrt(sum(v * v for v in a.values()))
        norm_b = math.sqrt(sum(v * v for v in b.values()))
    elif not isinstance(a, Mapping) and not isinstance(b, Mapping):
        if len(a) != len(b):
            raise ReductionLabError(f"embeddings of different sizes ({len(a)} and {len(b)})")
        dot, norm_a, norm_b = _dense_products(a, b)
    else:
        raise ReductionLabError("cannot compare a sparse with a dense embedding")
    if norm_a == 0 or norm_b == 0:
        return 0.0
    return dot / (norm_a * norm_b)


def _dense_products(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    """a·b, |a| and |b|: with numpy where it is installed (SGR compares a term with every
    class of a scene, 384 dimensions each), else exactly with ``math.fsum``."""
    try:
        import numpy
    except ImportError:
        dot = math.fsum(x * y for x, y in zip(a, b, strict=True))
        return dot, math.sqrt(math.fsum(x * x for x in a)), math.sqrt(math.fsum(y * y for y in b))
    left, right = numpy.asarray(a, dtype=float), numpy.asarray(b, dtype=float)
    return (
        float(left @ right),
        float(numpy.sqrt(left @ left)),
        float(numpy.sqrt(right @ right)),
    )


def unit(vector: Vector) -> Vector:
    """``vector`` scaled to length 1 (the zero vector stays zero)."""
    if isinstance(vector, Mapping):
        norm = math.sqrt(sum(v * v for v in vector.values()))
        return {k: v / norm for k, v in vector.items()} if norm else dict(vector)
    norm = math.sqrt(math.fsum(x * x for x in vector))
    return tuple(x / norm for x in vector) if norm else tuple(vector)


def dot(a: Vector, b: Vector) -> float:
    if isinstance(a, Mapping) and isinstance(b, Mapping):
        if len(a) > len(b):
            a, b = b, a
        return sum(value * b.get(key, 0.0) for key, value in a.items())
    if isinstance(a, Mapping) or isinstance(b, Mapping):
        raise ReductionLabError("cannot compare a sparse with a dense embedding")
    if len(a) != len(b):
        raise ReductionLabError(f"embeddings of different sizes ({len(a)} and {len(b)})")
    return sum(map(operator.mul, a, b))
