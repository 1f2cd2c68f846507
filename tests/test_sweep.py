"""situ batch --sweep: every drive under every combination of KB #const values, and the report's
comparison of the settings (situ.report_sweep)."""

from __future__ import annotations

import json

import pandas as pd
import pytest

pytest.importorskip("distributed")

from situ import batch  # noqa: E402
from situ.cli import main  # noqa: E402
from situ.kb import UnknownConstant  # noqa: E402
from situ.synthetic import write_study  # noqa: E402

DURATION = 5.0
SETTINGS = ["fixation_threshold=50,retention_ms=1000", "fixation_threshold=50,retention_ms=8000",
            "fixation_threshold=95,retention_ms=1000", "fixation_threshold=95,retention_ms=8000"]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    root = tmp_path_factory.mktemp("sweep")
    inputs = write_study(root / "in", 2, broken=1, duration=DURATION)
    out = root / "out"
    code = main(["batch", str(root / "in"), "--out", str(out), "--workers", "2", "--no-progress",
                 "--sweep", "fixation_threshold=50,95", "--sweep", "retention_ms=1000,8000"])
    return {"root": root, "inputs": inputs, "out": out, "code": code}


def test_a_row_per_drive_and_setting(sweep):
    assert sweep["code"] == 1   # the broken drive, under every setting
    df = pd.read_parquet(sweep["out"] / "summary.parquet")
    csv = pd.read_csv(sweep["out"] / "summary.csv")
    assert list(df.columns) == list(csv.columns)
    assert list(df.columns[:4]) == ["drive", "setting", "c_fixation_threshold", "c_retention_ms"]
    assert list(df.columns[4:4 + len(batch.BASE_COLUMNS) - 1]) == batch.BASE_COLUMNS[1:]
    assert len(df) == 3 * len(SETTINGS)
    assert sorted(zip(df["setting"], df["drive"])) == sorted(
        (s, d) for s in SETTINGS for d in ("broken_000", "drive_000", "drive_001"))
    assert list(dict.fromkeys(df["setting"])) == SETTINGS      # the product, the last name fastest
    for _, row in df.iterrows():
        consts = dict(kv.split("=") for kv in row["setting"].split(","))
        assert row["c_fixation_threshold"] == int(consts["fixation_threshold"])
        assert row["c_retention_ms"] == int(consts["retention_ms"])
    assert str(df["c_fixation_threshold"].dtype) == "Int64"
    assert set(df.loc[df["status"] != "ok", "drive"]) == {"broken_000"}
    meta = json.loads((sweep["out"] / "batch.json").read_text())
    assert meta["settings"] == SETTINGS
    assert meta["sweep"] == {"fixation_threshold": [50, 95], "retention_ms": [1000, 8000]}
    assert len(meta["drives"]) == 3 * len(SETTINGS)


def test_per_drive_files_per_setting_equal_a_run_with_those_constants(sweep, tmp_path):
    drives = sweep["out"] / "drives"
    for setting in SETTINGS:
        for name in ("drive_000", "drive_001"):
            assert (drives / setting / f"{name}.jsonl").exists()
        assert (drives / setting / "broken_000.jsonl.partial").exists()
        assert not (drives / setting / "broken_000.jsonl").exists()
    assert not list(drives.glob("*.jsonl"))             # nothing outside the settings' directories
    one = tmp_path / "one.jsonl"
    assert main(["run", str(sweep["inputs"][1]), "-c", "fixation_threshold=95", "-c", "retention_ms=1000",
                 "--out", str(one)]) == 0
    assert one.read_bytes() == (drives / SETTINGS[2] / "drive_001.jsonl").read_bytes()
    # the constants matter: a higher fixation threshold perceives less
    df = pd.read_parquet(sweep["out"] / "summary.parquet")
    ok = df[df["status"] == "ok"]
    low = ok[ok["c_fixation_threshold"] == 50]["l1_mean"].mean()
    high = ok[ok["c_fixation_threshold"] == 95]["l1_mean"].mean()
    assert low != high


def test_the_report_compares_the_settings(sweep):
    from situ.report_sweep import sweep_section, sweep_table

    summary = pd.read_parquet(sweep["out"] / "summary.parquet")
    columns, rows = sweep_table(summary, sweep["out"])
    assert [r["setting"] for r in rows] == SETTINGS
    assert {"fixation_threshold", "retention_ms", "drives", "failed", "L1 at TOR", "L1 mean"} <= set(columns)
    assert all(r["drives"] == 3 and r["failed"] == 1 for r in rows)
    assert all(r["L1 at TOR"] is not None and 0.0 <= r["L1 at TOR"] <= 1.0 for r in rows)
    assert all(len(r["_l1_at_tor"]) == 2 for r in rows)
    section = sweep_section(summary, sweep["out"])
    assert "<h2>Parameter sweep: the settings compared</h2>" in section and section.count("<img") == 2
    assert all(s in section for s in SETTINGS)
    plain = batch.summary_frame([{**batch.error_row("x", "x", "e")}])
    assert sweep_section(plain, sweep["out"]) == ""


def test_sweep_names_must_be_kb_constants(tmp_path, capsys):
    with pytest.raises(UnknownConstant, match="fixation_threshold"):
        batch.parse_sweep(["fixation_treshold=50,60"])
    for bad in ("fixation_threshold", "fixation_threshold=", "fixation_threshold=a,b", "retention_ms=1,1"):
        with pytest.raises(ValueError):
            batch.parse_sweep([bad])
    with pytest.raises(ValueError, match="twice"):
        batch.parse_sweep(["retention_ms=1", "retention_ms=2"])
    assert batch.sweep_settings({"a": [1, 2], "b": [3]}) == [{"a": 1, "b": 3}, {"a": 2, "b": 3}]
    assert batch.sweep_settings(None) == [{}]
    write_study(tmp_path / "in", 1, duration=1.0)
    assert main(["batch", str(tmp_path / "in"), "--out", str(tmp_path / "o"),
                 "--sweep", "fixation_treshold=50,60"]) == 2
    assert "did you mean fixation_threshold" in capsys.readouterr().err
    assert main(["batch", str(tmp_path / "in"), "--out", str(tmp_path / "o"),
                 "--sweep", "retention_ms=1000,2000", "-c", "retention_ms=3000"]) == 2
    assert "-c and --sweep" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_the_sweep_report_shows_the_settings_first_and_on_every_row(sweep, monkeypatch):
    from situ import report

    html = report.build_report(sweep["out"], max_drives=0)
    assert html.index("<h2>Parameter sweep: the settings compared</h2>") < html.index("<h2>Summary</h2>") \
        < html.index("<h2>Across drives</h2>")
    table = html[html.index("<h2>Summary</h2>"):html.index("<h2>Across drives</h2>")]
    assert '<th class="l">setting</th>' in table
    for setting in SETTINGS:      # 3 drives under each setting: each row says its setting
        assert table.count(f'<td class="l">{setting}</td>') == 3
    assert "3 drive(s) × 4 settings" in html

    figs = []
    monkeypatch.setattr(report, "_png", lambda fig: figs.append(fig) or "")
    report.plot_distributions(pd.read_parquet(sweep["out"] / "summary.parquet"))
    timing = figs[0].axes[0]
    # a row per setting, and each counts its 2 assessed drives (not 8 runs of them)
    assert [t.get_text() for t in timing.get_yticklabels()] == SETTINGS
    lines = timing.get_title(loc="left").splitlines()
    assert len(lines) == len(SETTINGS)
    assert all(line.startswith(f"{s}: n=2 drives, median ") for line, s in zip(lines, SETTINGS)), lines
    legend = [t.get_text() for t in figs[1].axes[0].get_legend().get_texts()]
    assert legend == SETTINGS      # the levels plot: a colour per setting
