"""situ batch --scheduler against a real cluster: a `dask scheduler` and two `dask worker` processes
on 127.0.0.1 (the venv's dask CLI), compared with a LocalCluster byte for byte, and a worker killed
in the middle of a batch."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed")

from situ.cli import main  # noqa: E402
from situ.synthetic import write_study  # noqa: E402

DASK = Path(sys.executable).with_name("dask")
DURATION = 12.0   # seconds per synthetic drive (120 frames, a few seconds to assess)
DRIVES = 4
START_TIMEOUT = 90.0
BATCH_TIMEOUT = 240.0

pytestmark = pytest.mark.skipif(not DASK.exists(), reason="no dask CLI next to the Python")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc: subprocess.Popen, timeout: float = 15.0) -> None:
    """Stop a process we started and everything it started (its own session), bounded in time."""
    if proc.poll() is not None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)   # stray children of a finished leader
        return
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGTERM)
    try:
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(10)
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)


class Cluster:
    def __init__(self, root: Path):
        self.root = root
        self.port = _free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}  # the isolated assessor's child
        self.scheduler = None
        self.workers: dict[str, subprocess.Popen] = {}
        self.logs = []

    def _spawn(self, name: str, args: list[str]) -> subprocess.Popen:
        log = open(self.root / f"{name}.log", "wb")
        self.logs.append(log)
        return subprocess.Popen([str(DASK), *args], stdout=log, stderr=subprocess.STDOUT, env=self.env,
                                cwd=self.root, start_new_session=True)

    def start(self, n_workers: int = 2) -> None:
        self.scheduler = self._spawn("scheduler", ["scheduler", "--host", "127.0.0.1", "--port", str(self.port),
                                                   "--no-dashboard"])
        for k in range(1, n_workers + 1):
            self.add_worker(f"w{k}")
        from distributed import Client

        with Client(self.address, timeout=START_TIMEOUT) as client:
            client.wait_for_workers(n_workers, timeout=START_TIMEOUT)

    def add_worker(self, name: str) -> None:
        self.workers[name] = self._spawn(name, [
            "worker", self.address, "--nworkers", "1", "--nthreads", "1", "--name", name,
            "--host", "127.0.0.1", "--no-dashboard", "--death-timeout", "60"])

    def stop(self) -> None:
        for proc in self.workers.values():
            _stop(proc)
        if self.scheduler is not None:
            _stop(self.scheduler)
        for log in self.logs:
            log.close()


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    root = tmp_path_factory.mktemp("cluster")
    write_study(root / "in", DRIVES, broken=1, duration=DURATION)
    local = root / "local"
    code = main(["batch", str(root / "in"), "--out", str(local), "--workers", "2", "--no-progress"])
    assert code == 1  # the broken drive
    return {"root": root, "inputs": root / "in", "local": local}


@pytest.fixture(scope="module")
def cluster(study):
    c = Cluster(study["root"])
    try:
        c.start(2)
        yield c
    finally:
        c.stop()


def _files(out: Path) -> dict[str, bytes]:
    """summary.csv and every file under drives/ (the per-drive files, the broken drive's partial and
    each finished drive's result; of a result, what does not depend on the process that ran it:
    not its pid and elapsed time)."""
    import json

    files = {"summary.csv": (out / "summary.csv").read_bytes()}
    for p in sorted((out / "drives").rglob("*")):
        if p.is_file():
            data = p.read_bytes()
            if p.name.endswith(".result.json"):
                result = json.loads(data)
                assert isinstance(result.pop("pid"), int) and result.pop("elapsed") >= 0
                data = json.dumps(result, sort_keys=True).encode()
            files[str(p.relative_to(out))] = data
    return files


def test_scheduler_results_equal_a_local_clusters_byte_for_byte(study, cluster):
    out = study["root"] / "remote"
    code = main(["batch", str(study["inputs"]), "--out", str(out), "--scheduler", cluster.address, "--no-progress"])
    assert code == 1
    local, remote = _files(study["local"]), _files(out)
    assert sorted(remote) == sorted(local)
    assert len([k for k in local if k.endswith(".jsonl")]) == DRIVES
    for name in local:
        assert remote[name] == local[name], name
    import json

    meta = json.loads((out / "batch.json").read_text())
    assert meta["scheduler"] == cluster.address and meta["workers"] == 2
    assert len({d["status"] for d in meta["drives"]}) == 2


def test_a_worker_killed_in_the_middle_loses_no_drive(study, cluster):
    from distributed import Client

    out = study["root"] / "killed"
    batch = subprocess.Popen(
        [str(Path(sys.executable).with_name("situ")), "batch", str(study["inputs"]), "--out", str(out),
         "--scheduler", cluster.address, "--no-progress"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    victim = cluster.workers["w2"]
    killed_drive = None
    try:
        with Client(cluster.address, timeout=30) as client:
            names = {addr: w.get("name") for addr, w in client.scheduler_info(n_workers=-1)["workers"].items()}
            addr = next(a for a, n in names.items() if n == "w2")
            deadline = time.monotonic() + BATCH_TIMEOUT
            while killed_drive is None and time.monotonic() < deadline and batch.poll() is None:
                for key in client.processing().get(addr, ()):
                    drive = str(key).split("-")[1]
                    tmp = list((out / "drives").glob(f".{drive}.jsonl.*.tmp")) if (out / "drives").exists() else []
                    if drive.startswith("drive_") and any(p.stat().st_size > 100_000 for p in tmp):
                        killed_drive = drive   # the victim is in the middle of this drive
                        break
                time.sleep(0.05)
        assert killed_drive is not None, "the worker never got a drive to kill it in"
        os.killpg(victim.pid, signal.SIGKILL)   # the worker, its nanny and the assessor's child
        victim.wait(10)
        stdout, stderr = batch.communicate(timeout=BATCH_TIMEOUT)
    finally:
        _stop(batch)
    assert batch.returncode == 1, stderr.decode()   # the broken drive, and no other
    import pandas as pd

    summary = pd.read_csv(out / "summary.csv")
    assert sorted(summary["drive"]) == sorted(set(summary["drive"]))   # every drive exactly once
    assert set(summary.loc[summary["status"] != "ok", "drive"]) == {"broken_000"}
    local, remote = _files(study["local"]), _files(out)
    assert sorted(remote) == sorted(local)          # no temporary file of the killed attempt left
    for name in local:
        assert remote[name] == local[name], name    # the drive Dask ran again: whole, the same bytes
    assert not list((out / "drives").glob(".*.tmp"))
