"""A Dask worker preload (``--preload tests/dask_hidden_data.py``) that makes the directory
named by ``$REDUCTION_LAB_TEST_HIDDEN`` unreadable to this worker alone, as on a machine
that lacks the VirtualHome data directory (the worker's check must then refuse the run)."""

from __future__ import annotations

import os
from typing import Any

_access = os.access


def dask_setup(worker: Any = None) -> None:
    named = os.environ.get("REDUCTION_LAB_TEST_HIDDEN")
    if not named:
        return
    hidden = os.path.abspath(named)

    def access(path: Any, mode: int, *args: Any, **kwargs: Any) -> bool:
        if os.path.abspath(os.fspath(path)).startswith(hidden):
            return False
        return _access(path, mode, *args, **kwargs)

    os.access = access  # type: ignore[assignment]
