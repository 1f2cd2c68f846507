"""situ report: a self-contained HTML whose plots are real, non-empty PNGs."""

from __future__ import annotations

import base64
import re
import struct

import pytest

from situ import batch, report
from situ.cli import main
from situ.pipeline import Assessor
from situ.synthetic import takeover_drive, write_drive

IMG = re.compile(r'<img [^>]*src="data:image/png;base64,([A-Za-z0-9+/=]+)"')
DURATION = 7.0


def _pngs(html: str) -> list[bytes]:
    return [base64.b64decode(m) for m in IMG.findall(html)]


def _check_png(data: bytes) -> None:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])  # the IHDR chunk
    assert width >= 400 and height >= 150
    assert len(data) > 10_000  # a plot, not a blank image


def _assess(path, records) -> None:
    a = Assessor(source=str(path))
    with open(path, "w", encoding="utf-8") as f:
        for r in records:
            out = a.feed(r)
            if out is not None:
                f.write(out.to_json() + "\n")


@pytest.fixture(scope="module")
def one_drive(tmp_path_factory):
    root = tmp_path_factory.mktemp("report1")
    path = root / "drive.jsonl"
    _assess(path, takeover_drive(seed=4, duration=DURATION))
    return path


def test_single_drive_report(one_drive, tmp_path):
    out = tmp_path / "report.html"
    assert main(["report", str(one_drive), "--out", str(out)]) == 0
    html = out.read_text(encoding="utf-8")
    pngs = _pngs(html)
    assert len(pngs) == 2  # L1-L3 over time, the bird's-eye view at the key frames
    for png in pngs:
        _check_png(png)
    assert not re.search(r'(src|href)="https?:', html)  # self-contained
    # without the input recording the TOR comes from the world view (fluent takeover_request)
    res = report.load_results(one_drive)
    row = res["summary"].iloc[0]
    assert row["tor_t"] == pytest.approx(1.5)
    assert row["lane_change_from"] == -3


def test_batch_report(tmp_path):
    study = tmp_path / "out"
    rows = []
    for seed in (5, 6):
        rec = write_drive(tmp_path / f"d{seed}.jsonl", takeover_drive(seed=seed, duration=DURATION))
        rows += batch.assess_drive(str(rec), f"d{seed}", str(study))["rows"]
    rows.append(batch.error_row("broken", "broken.jsonl", "FrameError: broken.jsonl:3: not valid JSON"))
    batch.write_summary(rows, study)
    out = tmp_path / "study.html"
    report.write_report(study, out)
    html = out.read_text(encoding="utf-8")
    pngs = _pngs(html)
    assert len(pngs) == 3 + 2 * 2  # 3 distribution figures, 2 figures per drive
    for png in pngs:
        _check_png(png)
    assert "broken" in html and "not valid JSON" in html
    assert html.count('<h3 id="drive-') == 2
