import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "fixtures"


def load_records(name: str) -> list[dict]:
    return [json.loads(line) for line in (FIXTURES / name).read_text(encoding="utf-8").splitlines() if line.strip()]


@pytest.fixture(scope="session")
def handmade_records():
    return load_records("handmade_takeover.jsonl")


@pytest.fixture(scope="session")
def handmade_assessments(handmade_records):
    from situ import assess_records
    return [a.to_dict() for a in assess_records(handmade_records, source="handmade")]
