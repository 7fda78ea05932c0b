"""The Python examples (examples/python) run and do what they say."""

import os
import subprocess
import sys

import pytest


def run(source_dir, name, *args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, str(source_dir / "examples" / "python" / name), *args],
                          check=True, capture_output=True, text=True, env=env, cwd=cwd).stdout


def test_safety_filter(source_dir, tmp_path):
    out = run(source_dir, "safety_filter.py", "--steps", "600", cwd=tmp_path)
    alone, filtered = out.splitlines()
    # The naive policy alone walks into someone; filtered it never does, and still arrives.
    assert float(alone.split("person ")[1].split()[0]) < 0
    gap = float(filtered.split("person ")[1].split()[0])
    left = float(filtered.split("m, ")[1].split()[0])
    assert gap >= 0 and left <= 0.2


def test_monitor_trace_writes_a_png(source_dir, tmp_path):
    pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    out = run(source_dir, "monitor_trace.py", "--out", str(tmp_path), "--duration", "10",
              cwd=tmp_path)
    assert "501 samples" in out
    png = tmp_path / "robustness.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
