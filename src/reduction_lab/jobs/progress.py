"""One progress bar on stderr (rich), with a time-left column that counts only the
steps of this session (steps resumed from an earlier run took no time now)."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterator, Sequence
from typing import Any


class Bar:
    """One progress bar on stderr (rich); a bar that is not shown does nothing."""

    def __init__(self, progress: Any = None, task: Any = None) -> None:
        self._progress = progress
        self._task = task

    def advance(self, steps: float = 1, description: str | None = None) -> None:
        if self._progress is None:
            return
        if description is None:
            self._progress.update(self._task, advance=steps)
        else:
            self._progress.update(self._task, advance=steps, description=description)


@contextlib.contextmanager
def progress_bar(
    description: str,
    total: float | None,
    *,
    show: bool | None = None,
    transient: bool = True,
    completed: int = 0,
    columns: Sequence[Any] = (),
    **fields: Any,
) -> Iterator[Bar]:
    """A :class:`Bar` of ``total`` steps, ``completed`` of them done before, shown when
    ``show`` (default: when stderr is a terminal) and, when ``transient``, erased at the
    end (else its last state stays, printed once on a stderr that is no terminal).
    ``columns`` replace rich's default columns; ``fields`` are the task's fields those
    columns may show (``before`` is ``completed``, for :func:`time_left_column`).

    >>> with progress_bar("working", 3, show=False) as bar:
    ...     bar.advance()
    """
    if show is None:
        show = sys.stderr.isatty()
    if not show:
        yield Bar()
        return
    from rich.console import Console
    from rich.progress import Progress

    fields.setdefault("before", completed)
    with Progress(*columns, console=Console(stderr=True), transient=transient) as progress:
        task = progress.add_task(description, total=total, completed=completed, **fields)
        yield Bar(progress, task)


def time_left(elapsed: float, finished: int, remaining: int) -> float | None:
    """Seconds left, from the steps finished in this session only:
    ``elapsed / finished * remaining``; ``None`` before the first step finishes.

    >>> time_left(elapsed=10.0, finished=2, remaining=3)
    15.0
    """
    if remaining <= 0:
        return 0.0
    if finished <= 0 or elapsed <= 0:
        return None
    return elapsed / finished * remaining


def time_left_column() -> Any:
    """A rich column ``left H:MM:SS`` estimated by :func:`time_left` from the steps
    finished since the bar started (its ``before`` field: the steps done before); rich's
    own column estimates from the last 30 s, which says nothing while every step takes
    longer than that."""
    from rich.progress import ProgressColumn, Task
    from rich.text import Text

    class TimeLeftColumn(ProgressColumn):
        def render(self, task: Task) -> Text:
            before = int(task.fields.get("before", 0))
            total = int(task.total or 0)
            seconds = time_left(
                task.elapsed or 0.0, int(task.completed) - before, total - int(task.completed)
            )
            if seconds is None:
                return Text("left -:--:--", style="progress.remaining")
            minutes, secs = divmod(round(seconds), 60)
            hours, minutes = divmod(minutes, 60)
            return Text(f"left {hours}:{minutes:02d}:{secs:02d}", style="progress.remaining")

    return TimeLeftColumn()
