"""Sources of records (CONTRACT.md dicts): JSON-lines files, ROS bags, the SUMO simulator."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

from .jsonl import read_jsonl_records


def read_records(path: str | Path) -> Iterator[dict]:
    """The records of a recording, whatever its kind (chosen by its name)."""
    p = Path(path)
    name = p.name.lower()
    if name.endswith((".jsonl", ".json", ".ndjson")) or name == "-":
        return read_jsonl_records(p)
    if name.endswith((".bag", ".mcap", ".db3")) or (p.is_dir() and (p / "metadata.yaml").exists()):
        from .bags import read_bag_records  # needs the rosbags library
        return read_bag_records(p)
    return read_jsonl_records(p)
