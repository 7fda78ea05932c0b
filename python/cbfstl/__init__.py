"""cbfstl: safe, socially aware robot navigation with control barrier functions and STL.

The C++ library (controller, STL parser/monitors/barrier, simulator, scenarios and suites)
bound for Python; see docs/python.md. Everything a setup step rejects raises
:class:`cbfstl.Error` (a ValueError) with the library's message unchanged; bad array
arguments raise ValueError naming the argument.

pandas is optional: ``RunResult.dataframe()``, ``SuiteResult.dataframe()`` and monitoring a
DataFrame need it; everything else works with numpy alone.
"""

from ._core import (  # noqa: F401
    Barrier,
    BarrierCompileError,
    Controller,
    Error,
    OfflineMonitor,
    OnlineMonitor,
    Omni3,
    ReachGoal,
    RobotModel,
    RunResult,
    Scenario,
    SingleIntegrator,
    SpecError,
    Specification,
    StepResult,
    Suite,
    SuiteResult,
    __version__,
    parse,
)

__all__ = [
    "Barrier",
    "BarrierCompileError",
    "Controller",
    "Error",
    "OfflineMonitor",
    "OnlineMonitor",
    "Omni3",
    "ReachGoal",
    "RobotModel",
    "RunResult",
    "Scenario",
    "SingleIntegrator",
    "SpecError",
    "Specification",
    "StepResult",
    "Suite",
    "SuiteResult",
    "__version__",
    "monitor",
    "parse",
    "robustness",
]


def _specification(spec):
    if isinstance(spec, Specification):
        return spec
    if isinstance(spec, str):
        return parse(spec)
    raise ValueError(f"spec: expected a Specification or its text, got {type(spec).__name__}")


def monitor(spec, trace, time="time"):
    """The robustness signal rho(spec, t_i) at every sample of ``trace``.

    spec: a :class:`Specification` or its text. trace: a dict of 1-D arrays or a pandas
    DataFrame whose columns include every signal the formula reads. time: the name of the
    time column [s] or an array of strictly increasing times. Returns a float64 array.
    Raises :class:`Error` for an unknown signal (with the nearest column) or bad times.
    """
    return OfflineMonitor(_specification(spec)).evaluate(trace, time)


def robustness(spec, trace, time="time"):
    """rho(spec, t_0): the robustness of the whole trace (positive = satisfied)."""
    signal = monitor(spec, trace, time)
    if len(signal) == 0:
        raise ValueError("trace: no samples")
    return float(signal[0])


def _pandas():
    try:
        import pandas
    except ImportError as e:  # pandas is optional
        raise ImportError("this needs pandas (apt-get install python3-pandas)") from e
    return pandas


def _run_dataframe(self):
    """The trace as a pandas DataFrame (one row per step, the columns of trace.csv)."""
    return _pandas().DataFrame(self.trace)


def _suite_dataframe(self):
    """The results table as a pandas DataFrame (the rows and columns of results.csv)."""
    return _pandas().DataFrame(self.table)


RunResult.dataframe = _run_dataframe
SuiteResult.dataframe = _suite_dataframe

# help() and repr() name the public package, not the extension module.
for _name in __all__:
    _obj = globals()[_name]
    if isinstance(_obj, type) and _obj.__module__ == "cbfstl._core":
        _obj.__module__ = "cbfstl"
del _name, _obj
