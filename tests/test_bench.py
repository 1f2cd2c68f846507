"""`situ bench` prints every figure issue 8 asks for (a short run: the figures themselves are noisy)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from situ.bench import bench, summary

FIGURES = {"vehicles", "frames", "median_ms", "p95_ms", "fps", "stages_ms", "ground_atoms", "ground_rules",
           "peak_rss_mb", "reasoner_ms", "host_ms", "baseline_median_ms", "speedup_vs_baseline", "cli_median_ms"}


def test_bench_reports_every_figure_for_each_size():
    results = bench((20, 200), frames=14, baseline_frames=10)
    assert [r["vehicles"] for r in results] == [20, 200]
    for r in results:
        assert FIGURES <= set(r)
        assert set(r["stages_ms"]) == {"host_before", "load", "ground", "solve", "free", "drain"}
        assert 0 < r["reasoner_ms"] < r["median_ms"] <= r["p95_ms"]
        assert 0 < r["host_ms"] < r["median_ms"] - r["reasoner_ms"]
        assert r["fps"] == pytest.approx(1000 / r["median_ms"])
        assert r["ground_atoms"] > 0 and r["cli_median_ms"] > 0 and r["baseline_median_ms"] > 0
    assert results[1]["ground_atoms"] > 5 * results[0]["ground_atoms"]
    text = summary(results)
    for line in ("time per frame at 200 vs 20 vehicles", "20 vehicles:", "host share", "200 vehicles:",
                 "with no host work at all"):
        assert line in text


def test_bench_command_writes_json(tmp_path):
    out = tmp_path / "bench.json"
    run = subprocess.run([sys.executable, "-m", "situ.cli", "bench", "--vehicles", "20", "--frames", "10",
                          "--no-cli", "--json", str(out)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert "20 vehicles: median" in run.stderr
    data = json.loads(out.read_text())
    assert data["results"][0]["vehicles"] == 20 and "summary" in data
