"""Building many small records at once: the cyclic garbage collector paused meanwhile.

CPython runs a collection of its youngest generation every few hundred new container
objects (tuples, lists, dataclass instances), and now and then one of the older
generations, which visits every record built so far. Reading 10^5 ground rules back from
clingo therefore runs hundreds of collections that find nothing: rules, their atom
tuples and bodies hold no cycles, so reference counting frees them. Pausing the collector
for the length of such a bulk construction is the standard remedy (the standard library
exposes it as ``gc.disable``/``gc.enable``); the collector resumes afterwards and sees
the new records once.

>>> import gc
>>> with collector_paused():
...     gc.isenabled()
False
>>> gc.isenabled()
True
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

__all__ = ["collector_paused"]


@contextlib.contextmanager
def collector_paused() -> Iterator[None]:
    """Run the block with the cyclic garbage collector paused, if it was running
    (nested uses and a collector the caller disabled are left as they are)."""
    if not gc.isenabled():
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.enable()
