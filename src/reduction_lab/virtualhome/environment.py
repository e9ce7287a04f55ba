"""What of the machine a VirtualHome command depends on: the data directory and the
simulator, located once at the CLI edge and passed down explicitly.

Nothing below the CLI reads ``$REDUCTION_LAB_DATA_DIR`` or writes ``os.environ``: the
CLI resolves ``--data-dir`` (else the variable, else ``../shared/virtualhome``) into an
:class:`Environment` and hands it to the planner, the evaluation and the agreement
checks. A job sent to another process or a Dask worker carries it (it pickles).
"""

from __future__ import annotations

from dataclasses import dataclass

from reduction_lab.errors import ReductionLabError
from reduction_lab.virtualhome import data
from reduction_lab.virtualhome.data import DataDir


@dataclass(frozen=True)
class Environment:
    """A located data directory (or none) and whether VirtualHome's simulator runs."""

    data_dir: DataDir | None
    simulator_problem: str | None  # None when the simulator is ready, else why it is not

    @property
    def simulator(self) -> bool:
        """Whether plans can be executed by VirtualHome's simulator."""
        return self.simulator_problem is None

    def require_data(self) -> DataDir:
        """The data directory, or an error that says how to give one."""
        if self.data_dir is None:
            raise ReductionLabError(
                f"no VirtualHome data directory: pass --data-dir DIR or set ${data.ENV_VAR}"
            )
        return self.data_dir

    def record(self) -> dict[str, bool]:
        """What a run's rows depend on, as ``run.json`` records it."""
        return {"data_dir": self.data_dir is not None, "simulator": self.simulator}


def detect(data_dir_flag: str | None = None, *, required: bool = False) -> Environment:
    """Locate the data directory (flag, else ``$REDUCTION_LAB_DATA_DIR``, else the
    default) and check the simulator, configuring it on the data's resource files.

    A ``--data-dir`` that is given but wrong is always an error; a missing default is an
    error only when ``required``.
    """
    from reduction_lab.virtualhome import simulator

    if data_dir_flag is not None or required:
        located: DataDir | None = data.resolve_data_dir(data_dir_flag)
    else:
        located = data.data_dir_available()
    if located is None:
        return Environment(None, "no VirtualHome data directory (resource files of the simulator)")
    problem = simulator.available()
    if problem is None:
        simulator.configure(located.resources_dir)
    return Environment(located, problem)


def offline() -> Environment:
    """No data directory and no simulator: the built-in examples only."""
    return Environment(None, "no VirtualHome data directory (resource files of the simulator)")
