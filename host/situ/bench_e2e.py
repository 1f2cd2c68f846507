"""The end-to-end benchmark (`situ bench --e2e`): `situ run` on a recording, as a user runs it.

`situ bench` times the pipeline inside one process; a user waits for `situ run`, which also starts
Python, loads the KB, reads the recording, assesses in a child process (isolated.py) and writes
JSON lines. So each scene is written to a recording and `situ run` runs on it as a subprocess;
every output line is timestamped as it arrives (`situ run` flushes after each line). The scenes:
the attentive driver (every vehicle fixated every 4 frames, so both views are full) for each
vehicle count, and the bundled SUMO scenario. Per scene: frames/s end to end (process start
counted once), the time per frame (the interval between consecutive output lines) at p50, p95 and
p99, the steady frames/s, and beside them the floor: clingo's load, facts, ground and solve alone
on the same frames' facts, which whatever the host does per frame adds to.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from .bench import WARM_UP, Verdicts, _percentile, scene_stream, shown
from .isolated import call_in_child
from .sources.jsonl import parse_json_line

SUMO_SCENARIO = Path(__file__).resolve().parents[2] / "fixtures" / "construction_site.jsonl"
FLOOR_FRAMES = 60     # the floor's frames per scene: a fresh solve each, so it stays quick
STALL_S = 120.0       # `situ run` printing no line for this long is killed: a hang is an error, not a wait


class E2EError(Exception):
    """`situ run` failed on a bench recording (its stderr in the message)."""


def without_sagat(line: str) -> str:
    """An assessment line as a run without --sagat writes it: the line of an older run (which always
    had the `sagat` list) with that key left out, the rest byte for byte."""
    d = json.loads(line)
    if "sagat" not in d:
        return line.rstrip("\n")
    d.pop("sagat")
    return json.dumps(d, ensure_ascii=False, separators=(",", ":"), allow_nan=False)


def same_but_sagat(ours: str | Path, theirs: str | Path) -> tuple[int, int | None]:
    """Compare two assessment files line by line, apart from `sagat`: (lines, the first line that
    differs or None)."""
    with open(ours, encoding="utf-8") as a, open(theirs, encoding="utf-8") as b:
        n = 0
        for n, (x, y) in enumerate(itertools.zip_longest(a, b), start=1):
            if x is None or y is None or without_sagat(x) != without_sagat(y):
                return n, n
    return n, None


def sumo_records(frames: int) -> list[dict]:
    """The bundled SUMO scenario: its road line and its first `frames` frames (all if it has fewer)."""
    with SUMO_SCENARIO.open(encoding="utf-8") as f:
        records = [parse_json_line(line) for line in f if line.strip()]
    return records[:1 + frames]     # the road line comes first


def most_vehicles(records: list[dict]) -> int:
    """The most vehicles around the ego car in one frame (the road line first)."""
    return max(len(r.get("vehicles", [])) for r in records[1:])


def time_run(recording: Path, args: tuple[str, ...] = (), tree: str | Path | None = None,
             keep: list | None = None) -> dict:
    """`situ run RECORDING [ARGS]` as a subprocess, each output line timestamped as it arrives.
    tree: the checkout whose `situ` runs (its host/ and kb/; default: this one); keep: a list the
    output lines are appended to."""
    env = None
    if tree is not None:
        env = {k: v for k, v in os.environ.items() if k != "SITU_KB"}
        env["PYTHONPATH"] = str(Path(tree) / "host")
    with tempfile.TemporaryFile() as errors:   # a file, not a pipe: a full stderr pipe would stall the run
        t0 = time.perf_counter()
        # a buffered pipe's readline returns as soon as a whole line is there: no waiting for a full buffer
        with subprocess.Popen([sys.executable, "-m", "situ.cli", "run", str(recording), *args],
                              stdout=subprocess.PIPE, stderr=errors, env=env) as proc:
            stamps: list[float] = []
            stalled = threading.Event()
            watchdog = threading.Thread(target=_watch, args=(proc, stamps, t0, stalled), daemon=True)
            watchdog.start()
            try:
                for line in proc.stdout:
                    stamps.append(time.perf_counter())
                    if keep is not None:
                        keep.append(line.decode("utf-8"))
            except BaseException:       # Ctrl-C: `situ run` stops too (Popen would leave it running)
                _interrupt(proc)
                raise
        wall = time.perf_counter() - t0       # the process has exited (Popen's exit waits for it)
        watchdog.join()
        errors.seek(0)
        stderr = errors.read().decode("utf-8", "replace").strip()
    if stalled.is_set():
        raise E2EError(f"situ run {recording} printed no line for {STALL_S:g} s after {len(stamps)} lines "
                       f"and was stopped:\n{stderr}")
    if proc.returncode:
        raise E2EError(f"situ run {recording} exited with {proc.returncode}:\n{stderr}")
    intervals = [b - a for a, b in zip(stamps[WARM_UP:], stamps[WARM_UP + 1:])]
    intervals = intervals or [b - a for a, b in zip(stamps, stamps[1:])]
    if not intervals:
        raise E2EError(f"situ run {recording} printed {len(stamps)} lines: a frame time needs at least 2 frames")
    return {
        "frames": len(stamps),
        "wall_s": wall,
        "first_line_s": stamps[0] - t0,     # process start, imports, the KB, the first frame
        "fps_e2e": len(stamps) / wall,
        "p50_ms": _percentile(intervals, 0.50) * 1000,
        "p95_ms": _percentile(intervals, 0.95) * 1000,
        "p99_ms": _percentile(intervals, 0.99) * 1000,
        "fps_steady": len(intervals) / sum(intervals),
    }


def _interrupt(proc: subprocess.Popen) -> None:
    """Stop `situ run` as Ctrl-C stops it (it ends its assessor's child process): a Ctrl-C in the
    terminal has reached it too, so it gets a second of its own first; then SIGINT, then, after
    5 s more, SIGKILL."""
    for signal_it, wait in ((None, 1.0), (signal.SIGINT, 5.0), (signal.SIGKILL, None)):
        if signal_it is not None:
            proc.send_signal(signal_it)
        try:
            proc.wait(wait)
            return
        except subprocess.TimeoutExpired:
            pass


def _watch(proc: subprocess.Popen, stamps: list[float], t0: float, stalled: threading.Event) -> None:
    """Kill `proc` once it has printed no line for STALL_S seconds."""
    while proc.poll() is None:
        if time.perf_counter() - (stamps[-1] if stamps else t0) > STALL_S:
            stalled.set()
            proc.kill()
            return
        time.sleep(0.2)


def floor_ms(recording: str, frames: int = FLOOR_FRAMES) -> float:
    """Median ms of clingo's load + facts + ground + solve alone on the recording's first `frames`
    frames: the pipeline runs once to make each frame's facts, then each is solved afresh."""
    from .pipeline import Assessor
    from .reasoner import Reasoner
    from .sources import read_records

    assessor = Assessor(source=recording)
    captured = []
    for record in itertools.islice(read_records(recording), 1 + frames):   # the road line, then frames
        if assessor.feed(record) is not None:
            captured.append(list(assessor.facts))
    reasoner = Reasoner()
    times = []
    for facts in captured:
        t = reasoner.solve(facts).timings
        times.append(t["load"] + t["facts"] + t["ground"] + t["solve"])
    return statistics.median(times[WARM_UP:] or times) * 1000


def fixed_ms(repeat: int = 9) -> float:
    """Median ms of grounding and solving the KB with no facts at all: gringo's work per rule and
    ground call, which any design that grounds the whole KB once per frame pays every frame."""
    from .reasoner import Reasoner

    reasoner = Reasoner()
    times = []
    for _ in range(repeat):
        t = reasoner.solve([]).timings
        times.append(t["ground"] + t["solve"])
    return statistics.median(times) * 1000


def bench_e2e(counts=(20, 200), frames: int = 300, seed: int = 1, report=None) -> list[dict]:
    """The attentive scene for each vehicle count, then the SUMO scenario, one after the other, each
    floor after its run: nothing competes with `situ run` (its parent and its assessor's child
    process) for the 2 cores. Each floor runs in a fresh process: clingo keeps every symbol it
    made (see bench.bench). Ctrl-C ends `situ run` and that process at once."""
    scenes = [(f"attentive driver, {n} vehicles", "attentive", list(scene_stream(n, frames, seed, attentive=True)))
              for n in counts]
    sumo = sumo_records(frames)
    scenes.append((f"SUMO {SUMO_SCENARIO.name}, up to {most_vehicles(sumo)} vehicles", "sumo", sumo))
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, kind, records) in enumerate(scenes):
            path = Path(tmp) / f"scene{k}.jsonl"
            path.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
            row = {"scene": name, "kind": kind, "vehicles": most_vehicles(records), **time_run(path)}
            row["floor_ms"] = call_in_child(floor_ms, str(path))
            row["floor_fps"] = 1000 / row["floor_ms"]
            results.append(row)
            if report:
                report(line(row))
        fixed = call_in_child(fixed_ms)
    for row in results:
        row["fixed_ms"] = fixed
    return results


def line(r: dict) -> str:
    """One scene's figures on one line."""
    return (f"{r['scene']}: {r['frames']} frames in {r['wall_s']:.2f} s, {r['fps_e2e']:.1f} frames/s end to end "
            f"(first line after {r['first_line_s']:.2f} s), steady {r['fps_steady']:.1f} frames/s | per frame "
            f"p50 {r['p50_ms']:.1f} p95 {r['p95_ms']:.1f} p99 {r['p99_ms']:.1f} ms | floor (clingo's load, "
            f"ground and solve alone) {r['floor_ms']:.1f} ms = {r['floor_fps']:.0f} frames/s")


def summary(results: list[dict]) -> str:
    """Each scene's frames/s and p99 beside its floor, each issue-17 target followed by "met" or
    "not met", and a last line counting the targets met."""
    lines, target = [], Verdicts()

    for r in results:
        n = r["vehicles"] if r["kind"] == "attentive" else None
        fps = (f"{shown('fps_e2e_' + str(n), r['fps_e2e'], 1)} frames/s ({target('fps_e2e_' + str(n), r['fps_e2e'])})"
               if n in (20, 200) else f"{r['fps_e2e']:.1f} frames/s")
        p99 = (f"p99 {shown('p99_e2e_20', r['p99_ms'], 1)} ms ({target('p99_e2e_20', r['p99_ms'], ' ms')})"
               if n == 20 else f"p99 {r['p99_ms']:.1f} ms")
        lines.append(f"{r['scene']}, end to end: {fps}, steady {r['fps_steady']:.1f}; per frame {p99}; "
                     f"floor {r['floor_ms']:.1f} ms = {r['floor_fps']:.0f} frames/s")
    if results and "fixed_ms" in results[0]:
        fixed = results[0]["fixed_ms"]
        lines.append(f"grounding and solving the KB with no facts at all: {fixed:.1f} ms, so at most "
                     f"{1000 / fixed:.0f} frames/s for any design that grounds the whole KB once per frame")
    scenes = ", ".join(r["scene"] for r in results)
    lines.append(target.last_line("the targets are for the attentive driver at 20 and 200 vehicles "
                                  "(situ bench --e2e --vehicles 20 200)",
                                  f"`situ run` end to end, a subprocess per recording ({scenes})",
                                  "the targets of situ.bench.TARGETS and each scene's floor (clingo's load, "
                                  "ground and solve alone)"))
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# Issue 24: the targets as ratios to a baseline commit, measured interleaved in one run.

BASELINE = "c0e0cc0"
REPO = Path(__file__).resolve().parents[2]
# what: (op, bound) of the ratio ours / baseline
RATIO_TARGETS = {
    "offline_20": (">=", 3.0),       # frames/s of `situ run`, 20 vehicles, process start included
    "offline_200": (">=", 2.5),      # frames/s, 200 vehicles
    "live_p99_20": ("<=", 0.5),      # p99 of the time per frame with --budget-ms 33, 20 vehicles
}
LIVE_BUDGET_MS = 33.0


@contextlib.contextmanager
def baseline_tree(rev: str = BASELINE, directory: str | Path | None = None):
    """A checkout of `rev`: `directory` when given (used as it is), else a git worktree of this
    repository made in a temporary directory and removed afterwards."""
    if directory is not None:
        yield Path(directory)
        return
    if not (REPO / ".git").exists():
        raise E2EError(f"{REPO} is not a git checkout: give the baseline as a directory (--baseline-dir)")
    tmp = Path(tempfile.mkdtemp(prefix="situ-baseline-"))
    tree = tmp / "tree"
    made = subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", str(tree), rev],
                          capture_output=True, text=True)
    if made.returncode:
        shutil.rmtree(tmp, ignore_errors=True)
        raise E2EError(f"git worktree add {rev}: {made.stderr.strip()}")
    try:
        yield tree
    finally:
        subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(tree)], capture_output=True)
        shutil.rmtree(tmp, ignore_errors=True)


def differing_on_time(budgeted: list[str], unbudgeted: list[str]) -> tuple[int, int]:
    """(on-time frames of a budgeted run, how many of them differ from the unbudgeted run): a
    frame whose sensing was dropped before changes the frames after it."""
    on_time = differ = 0
    for a, b in zip(budgeted, unbudgeted):
        if '"stale":true' in a:
            continue
        on_time += 1
        differ += without_sagat(a) != without_sagat(b)
    return on_time, differ


def bench_targets(baseline: str | Path, counts=(20, 200), frames: int = 300, repeat: int = 3, seed: int = 1,
                  report=None, fixtures: bool = True) -> dict:
    """Issue 24's targets: `situ run` of this checkout and of `baseline` (a checkout) on the same
    attentive recordings, interleaved (baseline, ours, baseline, ours, ...), `repeat` rounds;
    medians. Offline frames/s per vehicle count, the live p99 at 20 vehicles (--budget-ms 33), the
    on-time frames of the live runs that differ from the unbudgeted ones, and whether every
    output is byte-identical to the baseline's apart from `sagat` (the recordings, and with
    `fixtures` the bundled and hand-made drives)."""
    from .bench import attentive_records

    trees = {"baseline": Path(baseline), "ours": None}
    runs: dict = {}
    outputs: dict = {}
    with tempfile.TemporaryDirectory() as tmp:
        recordings = {}
        for n in counts:
            path = Path(tmp) / f"attentive{n}.jsonl"
            path.write_text("".join(json.dumps(r) + "\n" for r in attentive_records(n, frames, seed)), encoding="utf-8")
            recordings[n] = path
        plan = [(f"offline_{n}", recordings[n], ()) for n in counts]
        if 20 in counts:
            plan.append(("live_20", recordings[20], ("--budget-ms", f"{LIVE_BUDGET_MS:g}")))
        for k in range(repeat):
            for name, path, args in plan:
                for who, tree in trees.items():
                    keep: list[str] = []
                    row = time_run(path, args, tree=tree if tree is not None else REPO, keep=keep)
                    runs.setdefault((name, who), []).append(row)
                    if k == 0:
                        outputs[(name, who)] = keep
                    if report:
                        report(f"round {k + 1}/{repeat} {name} {who}: {row['frames']} frames in {row['wall_s']:.2f} s, "
                               f"{row['fps_e2e']:.2f} frames/s, p99 {row['p99_ms']:.1f} ms")
        identical = {}
        for n in counts:
            a, b = outputs[(f"offline_{n}", "ours")], outputs[(f"offline_{n}", "baseline")]
            identical[f"attentive {n} vehicles"] = len(a) == len(b) and all(
                without_sagat(x) == without_sagat(y) for x, y in zip(a, b))
        if fixtures:
            root = Path(__file__).resolve().parents[2] / "fixtures"
            for name in ("default.jsonl", "handmade_takeover.jsonl"):
                got = {}
                for who, tree in trees.items():
                    keep = []
                    time_run(root / name, (), tree=tree if tree is not None else REPO, keep=keep)
                    got[who] = keep
                identical[name] = len(got["ours"]) == len(got["baseline"]) and all(
                    without_sagat(x) == without_sagat(y) for x, y in zip(got["ours"], got["baseline"]))
    result = {"frames": frames, "repeat": repeat, "counts": list(counts), "identical": identical, "medians": {}}
    for (name, who), rows in runs.items():
        result["medians"][f"{name}/{who}"] = {key: statistics.median(r[key] for r in rows)
                                              for key in ("fps_e2e", "wall_s", "p50_ms", "p99_ms")}
    if 20 in counts:
        result["live_differ"] = {who: differing_on_time(outputs[("live_20", who)], outputs[("offline_20", who)])
                                 for who in trees}
    return result


def _met(name: str, value: float) -> bool:
    op, bound = RATIO_TARGETS[name]
    return value >= bound if op == ">=" else value <= bound


def targets_summary(result: dict, baseline: str = BASELINE) -> str:
    """The issue-24 targets table: each ratio (ours / the baseline) with "met" or "not met"."""
    m = result["medians"]
    lines, verdicts = [], []
    for n in result["counts"]:
        name = f"offline_{n}"
        ours, base = m[f"{name}/ours"]["fps_e2e"], m[f"{name}/baseline"]["fps_e2e"]
        ratio = ours / base
        verdicts.append(_met(name, ratio))
        op, bound = RATIO_TARGETS.get(name, (">=", 0.0))
        lines.append(f"offline situ run, {n} vehicles: {ours:.2f} against {base:.2f} frames/s = {ratio:.2f}x "
                     f"{baseline} (target {op} {bound:g}x: {'met' if verdicts[-1] else 'not met'})")
    if "live_20/ours" in m:
        ours, base = m["live_20/ours"]["p99_ms"], m["live_20/baseline"]["p99_ms"]
        ratio = ours / base
        verdicts.append(_met("live_p99_20", ratio))
        lines.append(f"live --budget-ms {LIVE_BUDGET_MS:g}, 20 vehicles: per-frame p99 {ours:.1f} against {base:.1f} ms "
                     f"= {ratio:.2f}x {baseline} (target <= 0.5x: {'met' if verdicts[-1] else 'not met'})")
        (on_time, differ), (b_on, b_differ) = result["live_differ"]["ours"], result["live_differ"]["baseline"]
        verdicts.append(differ == 0)
        lines.append(f"live, any budget: {differ} of {on_time} on-time frames differ from the unbudgeted run "
                     f"({b_differ} of {b_on} for {baseline}); the carried state is the unbudgeted one "
                     f"(target: none differ: {'met' if verdicts[-1] else 'not met'})")
    same = result["identical"]
    verdicts.append(all(same.values()))
    lines.append("output byte-identical to " + baseline + " apart from sagat: "
                 + ", ".join(f"{k} {'yes' if v else 'NO'}" for k, v in same.items())
                 + f" (target: all: {'met' if verdicts[-1] else 'not met'})")
    lines.append(f"targets: {sum(verdicts)} of {len(verdicts)} met (medians of {result['repeat']} interleaved runs, "
                 f"{result['frames']} frames, process start included)")
    return "\n".join(lines)
