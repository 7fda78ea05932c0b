"""Random garbage into every entry point: only ValueError or TypeError may come out, never a
crash, and the objects keep working afterwards."""

import numpy as np
import pytest

import cbfstl


def garbage(rng, depth=0):
    """A random Python value: scalars of every kind, strings, arrays, nested lists and dicts."""
    kind = rng.integers(0, 12 if depth < 3 else 8)
    if kind == 0:
        return None
    if kind == 1:
        return bool(rng.integers(0, 2))
    if kind == 2:
        return int(rng.integers(-10**12, 10**12))
    if kind == 3:
        return float(rng.choice([0.0, -1.0, 1e308, -1e-308, np.nan, np.inf, rng.normal()]))
    if kind == 4:
        return str(rng.choice(["", "x", "90 deg", "1e3", "nan", "\0", "é", "anytime"]))
    if kind == 5:
        return np.asarray(rng.normal(size=rng.integers(0, 6)))
    if kind == 6:
        return rng.normal(size=(rng.integers(0, 3), rng.integers(0, 6)))
    if kind == 7:
        return b"bytes"
    if kind in (8, 9):
        return [garbage(rng, depth + 1) for _ in range(rng.integers(0, 4))]
    keys = ["max_speed", "fov", "width", "people", "max_people", "solver", "x", "time",
            "robot", "controller", "sim", "duration", "extends", 3]
    return {keys[rng.integers(0, len(keys))] if rng.integers(0, 4) else str(rng.normal()):
            garbage(rng, depth + 1) for _ in range(rng.integers(0, 4))}


def survive(fn, *args, **kwargs):
    try:
        fn(*args, **kwargs)
    except (ValueError, TypeError):
        pass


def test_garbage_into_every_entry_point():
    rng = np.random.default_rng(16)
    spec = cbfstl.parse("always[0,1](x > 0)")
    barrier = cbfstl.Barrier(cbfstl.parse("eventually[0,5](robot.x > 1)"))
    online = cbfstl.OnlineMonitor(spec, ["x"])
    for _ in range(400):
        g = [garbage(rng) for _ in range(4)]
        survive(cbfstl.Controller, cbfstl.Omni3(), settings=g[0])
        survive(cbfstl.Controller, cbfstl.Omni3(), obstacles=g[1])
        survive(cbfstl.Omni3, g[0])
        survive(cbfstl.Barrier, spec, g[2])
        survive(cbfstl.monitor, spec, g[1], time=g[3])
        survive(cbfstl.monitor, spec, {"time": g[0], "x": g[1]})
        survive(online.push, g[2] if isinstance(g[2], float) else 0.0, g[3])
        survive(barrier.evaluate, 0.0, g[0], g[1])
        survive(cbfstl.parse, g[0] if isinstance(g[0], str) else "x >", places=g[1], regions=g[2])
        if isinstance(g[0], dict):
            survive(cbfstl.Scenario.from_dict, {k: v for k, v in g[0].items() if k != "extends"})
    assert cbfstl.Controller(cbfstl.Omni3()).step(0.0, [0, 0, 0]).status == "solved"


def test_self_referential_settings():
    loop = {}
    loop["fov"] = loop
    with pytest.raises(ValueError, match="nested deeper than"):
        cbfstl.Controller(cbfstl.Omni3(), settings=loop)
    with pytest.raises(ValueError):
        cbfstl.Scenario.from_dict(loop)
