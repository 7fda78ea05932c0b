"""STL from Python: parse errors with positions, the offline monitor against values worked
out by hand, online == offline bit for bit, and the barrier's gradient against central
differences."""

import numpy as np
import pytest

import cbfstl


def test_parse_error_carries_line_column_and_caret():
    with pytest.raises(cbfstl.SpecError) as info:
        cbfstl.parse("always[0,2](x > 0) and\n  eventually[0,1 (y < 1)", name="mine")
    e = info.value
    assert (e.line, e.column) == (2, 18)
    assert str(e).startswith("mine:2:18: expected ']'")
    source, caret = e.excerpt.splitlines()
    assert source.strip() == "eventually[0,1 (y < 1)"
    assert caret.index("^") == source.index("(")
    assert isinstance(e, cbfstl.Error) and isinstance(e, ValueError)


def test_closed_signals_suggest():
    with pytest.raises(cbfstl.SpecError, match="speed"):
        cbfstl.parse("always(sped < 1)", signals=["speed", "x"])


def test_offline_monitor_by_hand():
    t = np.arange(6) * 0.5
    x = np.array([3.0, 1.0, 2.0, -1.0, 4.0, 5.0])
    spec = cbfstl.parse("always[0,1](x > 0)")
    assert spec.signals == ["x"]
    rho = cbfstl.monitor(spec, {"time": t, "x": x})
    # min of x over [t, t + 1] = the sample and the next two, cut at the end of the trace.
    np.testing.assert_array_equal(rho, [1.0, -1.0, -1.0, -1.0, 4.0, 5.0])
    assert cbfstl.robustness("eventually(x > 4.5)", {"time": t, "x": x}) == pytest.approx(0.5)


def test_monitor_times_as_array_and_dataframe():
    pd = pytest.importorskip("pandas")
    t = np.linspace(0, 10, 101)
    frame = pd.DataFrame({"time": t, "a": np.sin(t), "label": ["s"] * len(t)})
    rho = cbfstl.monitor("historically[0,1](a > -2)", frame)
    np.testing.assert_allclose(rho[15], 2 + np.sin(t[5:16]).min())
    # The string column is not read; the time may also be given as an array.
    rho2 = cbfstl.monitor("a > 0", {"a": np.sin(t)}, time=t)
    np.testing.assert_array_equal(rho2, np.sin(t))


def test_monitor_errors():
    t = np.arange(3.0)
    with pytest.raises(cbfstl.Error, match="unknown signal 'speed'.*did you mean 'speed_x'"):
        cbfstl.monitor("speed < 1", {"time": t, "speed_x": t})
    with pytest.raises(cbfstl.Error, match=r"time\[2\] = 1.000000: must be greater than time\[1\]"):
        cbfstl.monitor("x < 1", {"time": [0.0, 2.0, 1.0], "x": t})
    with pytest.raises(cbfstl.Error):
        cbfstl.monitor("x < 1", {"time": t, "x": [1.0, 2.0]})
    with pytest.raises(ValueError, match="^time: the trace has no column 'time'"):
        cbfstl.monitor("x < 1", {"x": t})
    with pytest.raises(ValueError, match=r"^trace\['x'\]"):
        cbfstl.monitor("x < 1", {"time": t, "x": ["a", "b", "c"]})
    with pytest.raises(ValueError, match="^trace"):
        cbfstl.monitor("x < 1", [1, 2, 3])


def test_online_equals_offline():
    rng = np.random.default_rng(3)
    t = np.cumsum(rng.uniform(0.05, 0.15, size=400))
    a, b = rng.normal(size=(2, 400))
    spec = cbfstl.parse("always[0,1.5]((a > -1) or eventually[0,0.7](b > 0.5))")
    offline = cbfstl.monitor(spec, {"time": t, "a": a, "b": b})
    online = cbfstl.OnlineMonitor(spec, ["a", "b"])
    got = {}
    for i in range(len(t)):
        for index, time, rho, delay in online.push(t[i], [a[i], b[i]]):
            assert time == t[index] and delay <= online.horizon + 0.15
            got[index] = rho
    for index, _, rho, _ in online.finish():
        got[index] = rho
    assert sorted(got) == list(range(len(t)))
    np.testing.assert_array_equal([got[i] for i in range(len(t))], offline)
    with pytest.raises(ValueError, match="^push: the monitor is finished"):
        online.push(t[-1] + 1, [0.0, 0.0])


def test_online_push_errors():
    online = cbfstl.OnlineMonitor(cbfstl.parse("x > 0"), ["x"])
    online.push(0.0, [1.0])
    with pytest.raises(ValueError, match="^time"):
        online.push(0.0, [1.0])
    with pytest.raises(ValueError, match="^values: expected 1 values"):
        online.push(1.0, [1.0, 2.0])
    assert online.samples_seen == 1


def test_barrier_value_and_gradient_by_central_differences():
    spec = cbfstl.parse(
        "eventually[0,20](dist(robot, Goal) < 0.3) and always[0,30](dist(robot, user) < 2)",
        places={"Goal": [4.0, 1.0]},
    )
    barrier = cbfstl.Barrier(spec, max_speed=1.0)
    assert [task["kind"] for task in barrier.tasks] == ["eventually", "always"]
    rng = np.random.default_rng(11)
    for _ in range(20):
        x = np.array([*rng.uniform(-1, 3, size=2), rng.uniform(-3, 3)])
        user = np.array([x[0] - 0.8, x[1] + 0.3, 0.0, 0.0])
        t = rng.uniform(0.0, 5.0)
        barrier.reset()
        barrier.update(0.0, x, user)
        v = barrier.evaluate(t, x, user)
        assert v is not None
        eps = 1e-6
        for k in range(3):
            dx = np.zeros(3)
            dx[k] = eps
            numeric = (barrier.evaluate(t, x + dx, user)["value"]
                       - barrier.evaluate(t, x - dx, user)["value"]) / (2 * eps)
            assert v["d_dx"][k] == pytest.approx(numeric, rel=1e-4, abs=1e-5)
        numeric_t = (barrier.evaluate(t + eps, x, user)["value"]
                     - barrier.evaluate(t - eps, x, user)["value"]) / (2 * eps)
        assert v["d_dt_explicit"] == pytest.approx(numeric_t, rel=1e-4, abs=1e-5)


def test_barrier_settings_errors():
    spec = cbfstl.parse("eventually[0,5](robot.x > 1)")
    with pytest.raises(cbfstl.Error, match=r"^barrier.eta = -1: must be > 0"):
        cbfstl.Barrier(spec, eta=-1)
    with pytest.raises(cbfstl.Error, match=r"^barrier.policy = fast: expected one of anytime, lindemann"):
        cbfstl.Barrier(spec, policy="fast")
    assert cbfstl.Barrier(spec, policy="lindemann").settings["policy"] == "lindemann"


def test_stub_names_every_public_name(source_dir):
    # The .pyi stub and the package agree: every public name is declared, with its methods.
    import ast

    stub = ast.parse((source_dir / "python" / "cbfstl" / "__init__.pyi").read_text())
    declared = {}
    for node in stub.body:
        if isinstance(node, ast.ClassDef):
            declared[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        elif isinstance(node, ast.FunctionDef):
            declared[node.name] = set()
    for name in cbfstl.__all__:
        if name == "__version__":
            continue
        assert name in declared, name
        obj = getattr(cbfstl, name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            public = {m for m in vars(obj) if not m.startswith("_")}
            assert public <= declared[name], (name, public - declared[name])
        assert obj.__doc__, name


def test_controller_enforces_a_compiled_specification():
    spec = cbfstl.parse("eventually[0,10](dist(robot, Goal) < 0.3)", places={"Goal": [3.0, 1.0]})
    robot = cbfstl.SingleIntegrator()
    barrier = cbfstl.Barrier(spec, max_speed=1.0)
    controller = cbfstl.Controller(robot, barrier=barrier, max_speed=1.0, enable_fov=False)
    x, reached = np.zeros(3), None
    for k in range(600):  # 12 s; no nominal: the barrier alone moves the robot
        result = controller.step(k * 0.02, x)
        assert result.rows["stl"] <= 1
        x = robot.integrate(x, result.command, 0.02)
        if reached is None and np.hypot(x[0] - 3.0, x[1] - 1.0) < 0.3:
            reached = (k + 1) * 0.02
    assert reached is not None and reached <= 10.0
    assert barrier.tasks[0]["phase"] == "satisfied"


def test_barrier_compile_error_points_at_the_text():
    with pytest.raises(cbfstl.BarrierCompileError) as info:
        cbfstl.Barrier(cbfstl.parse("eventually[0,5](robot.speed > 1)"))
    e = info.value
    assert isinstance(e, cbfstl.SpecError) and (e.line, e.column) == (1, 17)
    assert "signal 'robot.speed' is not part of the state" in str(e)
    with pytest.raises(cbfstl.BarrierCompileError, match="disjunction"):
        cbfstl.Barrier(cbfstl.parse("eventually[0,5](robot.x > 1) or eventually[0,4](robot.y > 1)"))


def test_pandas_is_optional(monkeypatch, source_dir):
    import sys

    result = cbfstl.Scenario.load(source_dir / "scenarios" / "minimal.yaml").run(duration=0.2)
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now fails
    with pytest.raises(ImportError, match="python3-pandas"):
        result.dataframe()
    assert len(result.trace["time"]) == 11  # numpy alone still works
