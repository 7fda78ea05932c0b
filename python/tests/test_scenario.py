"""Scenarios and suites from Python: load (file, text, dict) with the loader's messages, run,
trace and summary; a suite run in process against its own results.csv."""

import csv
import io
import math

import numpy as np
import pytest

import cbfstl


def test_run_reference_trace_and_summary(source_dir):
    scenario = cbfstl.Scenario.load(source_dir / "scenarios" / "reference.yaml")
    assert scenario.name == "reference" and "eventually" in scenario.specification
    result = scenario.run(duration=4.0)
    trace = result.trace
    assert list(trace)[0] == "time"
    n = len(trace["time"])
    assert n == 201 and all(len(column) == n for column in trace.values())
    np.testing.assert_allclose(np.diff(trace["time"]), 0.02, atol=1e-12)
    summary = result.summary
    assert summary["scenario"] == "reference" and summary["steps"] == n
    assert summary["passed"] == result.passed
    # The trace is the robot's: its speed never exceeds the cap.
    cap = scenario.settings["controller"]["max_speed"]
    assert trace["robot.speed"].max() <= cap * (1 + 1e-9)
    # Deterministic: the same run, the same numbers.
    again = scenario.run(duration=4.0).trace
    for name in ("robot.x", "robot.y", "u0", "barrier.stl"):
        np.testing.assert_array_equal(trace[name], again[name])


def test_monitor_the_run_trace(source_dir):
    result = cbfstl.Scenario.load(source_dir / "scenarios" / "minimal.yaml").run(duration=2.0)
    trace = result.trace
    rho = cbfstl.monitor("always(robot.speed <= 1.0)", trace)
    np.testing.assert_allclose(rho[0], (1.0 - trace["robot.speed"]).min())


def test_out_dir_writes_the_run_files(tmp_path, source_dir):
    result = cbfstl.Scenario.load(source_dir / "scenarios" / "minimal.yaml").run(
        duration=1.0, out_dir=tmp_path)
    names = {p.split("/")[-1] for p in result.written}
    assert {"trace.csv", "summary.json", "events.json"} <= names
    with open(tmp_path / "trace.csv") as f:
        header = next(csv.reader(f))
    assert "robot.x" in header and "step_time_us" not in header
    # Reproducible without profile: a second run writes the same bytes.
    first = (tmp_path / "trace.csv").read_bytes()
    scenario = cbfstl.Scenario.load(source_dir / "scenarios" / "minimal.yaml")
    scenario.run(duration=1.0, out_dir=tmp_path / "again")
    assert (tmp_path / "again" / "trace.csv").read_bytes() == first
    profiled = scenario.run(duration=1.0, profile=True).trace
    assert "step_time_us" in profiled and np.all(profiled["step_time_us"] >= 0)


def test_scenario_warnings_are_the_loaders_lines():
    # A robot started inside a disc: loaded, with a warning naming the place in the text.
    text = "\n".join([
        "world:",
        "  discs:",
        "    - {center: [0, 0], radius: 1}",
        "robot:",
        "  initial: [0.2, 0, 0]",
    ])
    scenario = cbfstl.Scenario.from_yaml(text, name="inside")
    assert len(scenario.warnings) == 1
    warning = scenario.warnings[0]
    assert warning.startswith("inside:5:") and "robot.initial" in warning
    assert "inside world.discs[0]" in warning
    assert cbfstl.Scenario.from_yaml("robot:\n  initial: [5, 5, 0]\n").warnings == []


def test_scenario_errors_keep_the_loader_message(source_dir):
    with pytest.raises(cbfstl.Error, match=r"^x.yaml:1:25: controller.max_speed = -1: must be"):
        cbfstl.Scenario.from_yaml("controller: {max_speed: -1}\n", name="x.yaml")
    with pytest.raises(cbfstl.Error,
                       match=r"controller.max_sped: unknown key \(did you mean 'max_speed'\?\)"):
        cbfstl.Scenario.from_dict({"controller": {"max_sped": 1}})
    with pytest.raises(cbfstl.Error, match="no-such.yaml: no such scenario file"):
        cbfstl.Scenario.load(source_dir / "scenarios" / "no-such.yaml")


def test_from_dict_extends_a_file(source_dir):
    base = cbfstl.Scenario.load(source_dir / "scenarios" / "minimal.yaml")
    variant = cbfstl.Scenario.from_dict(
        {"extends": str(source_dir / "scenarios" / "minimal.yaml"),
         "controller": {"max_speed": 0.5}, "sim": {"duration": 1.0}})
    assert variant.settings["controller"]["max_speed"] == 0.5
    assert base.settings["controller"]["max_speed"] != 0.5
    assert variant.run().summary["steps"] == 51


def test_settings_round_trip(source_dir):
    scenario = cbfstl.Scenario.load(source_dir / "scenarios" / "reference.yaml")
    settings = scenario.settings
    again = cbfstl.Scenario.from_dict(settings)
    assert again.settings["controller"] == settings["controller"]
    assert again.settings["robot"] == settings["robot"]


def _cell(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return value


def test_suite_run_matches_its_results_csv(source_dir):
    suite = cbfstl.Suite.load(source_dir / "tests" / "data" / "suites" / "tiny.yaml")
    assert len(suite.episodes) == 4 and len(suite.fingerprint) == 16
    results = suite.run(jobs=2)
    table = results.table
    rows = list(csv.reader(io.StringIO(results.results_csv())))
    assert rows[0] == list(table)
    assert [row[0] for row in rows[1:]] == sorted(e["id"] for e in suite.episodes)
    for i, row in enumerate(rows[1:]):
        for name, text in zip(rows[0], row):
            value = _cell(table[name][i])
            if isinstance(value, float):
                assert math.isclose(float(text), value, rel_tol=1e-15), name
            else:
                assert str(value) == text, name
    # Threads do not change the results.
    one = suite.run(jobs=1, episodes=[suite.episodes[1]["id"]])
    assert one.table["id"] == [suite.episodes[1]["id"]]
    assert one.episodes[0]["summary"] == results.episodes[1]["summary"]
    summary = results.summary()
    assert summary["suite"] == "tiny"
    with pytest.raises(ValueError, match="^episodes: no episode 'nope'"):
        suite.run(episodes=["nope"])


def test_suite_dataframe(source_dir):
    pd = pytest.importorskip("pandas")
    suite = cbfstl.Suite.load(source_dir / "tests" / "data" / "suites" / "tiny.yaml")
    frame = suite.run(jobs=2).dataframe()
    assert isinstance(frame, pd.DataFrame) and len(frame) == 4
    assert frame["passed"].dtype == bool


def test_run_releases_the_gil(source_dir):
    import threading

    scenario = cbfstl.Scenario.load(source_dir / "scenarios" / "reference.yaml")
    done = []
    worker = threading.Thread(target=lambda: done.append(scenario.run(duration=60.0)))
    count = 0
    worker.start()
    while worker.is_alive():
        count += 1  # runs only if the simulation does not hold the GIL
    worker.join()
    assert done and done[0].summary["steps"] == 3001
    assert count > 10_000
