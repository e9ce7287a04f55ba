"""Signals of a run of jobs: Ctrl-C held back while a result is written whole, SIGINT
blocked while a worker starts, and SIGTERM turned into a ``KeyboardInterrupt``."""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from types import FrameType
from typing import Any


@contextlib.contextmanager
def interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C and SIGTERM back for the block (writing a result whole, stopping
    workers); the signal is acted on right after it, as its handler would have."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []
    held = (signal.SIGINT, signal.SIGTERM)
    previous = {kind: signal.signal(kind, lambda n, _f: received.append(n)) for kind in held}
    try:
        yield
    finally:
        for kind, handler in previous.items():
            signal.signal(kind, handler)
        for number in dict.fromkeys(received):
            handler = previous[signal.Signals(number)]
            if handler is signal.SIG_IGN:
                continue
            if callable(handler):
                handler(number, None)
            elif number == signal.SIGINT:
                raise KeyboardInterrupt
            else:
                signal.raise_signal(number)  # the default action, now that it is restored


@contextlib.contextmanager
def sigint_blocked() -> Iterator[None]:
    """SIGINT blocked in this thread: a process started meanwhile inherits the mask, so
    a Ctrl-C during its start-up (before it ignores SIGINT) prints no traceback there;
    here it is delivered when the block ends."""
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, blocked)


def _on_sigterm(_number: int, _frame: FrameType | None) -> None:
    raise KeyboardInterrupt


def raise_on_sigterm() -> Any:
    """Make SIGTERM a KeyboardInterrupt (if nothing else handles it); the old handler."""
    if threading.current_thread() is not threading.main_thread():
        return None
    if signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL:
        return None
    return signal.signal(signal.SIGTERM, _on_sigterm)


def restore_sigterm_handler(previous: Any) -> None:
    """Put back the handler :func:`raise_on_sigterm` replaced (if it did)."""
    if previous is not None and threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, previous)
