"""Grounding cost of the gap encoding: the KB's chain walk (kb/domain/order.lp + gaps.lp) against the
textbook "no vehicle in between" rule over all triples, on the same facts of one frame.

    .venv/bin/python benchmarks/gap_encodings.py [--vehicles 20 50 100 200]
"""

from __future__ import annotations

import argparse
import statistics
import time

import clingo
from clingodl import ClingoDLTheory

from situ.bench import _frames, scene_records
from situ.kb import kb_dir
from situ.pipeline import Assessor

NAIVE = """
naive_at(E,L,X) :- sensed(E,L,X,_,_,_).
between(A,B) :- naive_at(A,L,XA), naive_at(B,L,XB), naive_at(C,L,XC), XA < XC, XC < XB.
naive_gap(gap(A,B)) :- naive_at(A,L,XA), naive_at(B,L,XB), XA < XB, not between(A,B).
"""


def frame_facts(vehicles: int) -> list[clingo.Symbol]:
    road, frames = _frames(scene_records(vehicles, 12))
    assessor = Assessor(road=road)
    for frame in frames:
        assessor.step(frame)
    return list(assessor.facts)


def ground_ms(program: str, facts, repeat: int = 7) -> float:
    times = []
    for _ in range(repeat):
        ctl = clingo.Control(["--warn=none"])
        ClingoDLTheory().register(ctl)
        ctl.add("base", [], program)
        with ctl.backend() as backend:
            for s in facts:
                backend.add_rule([backend.add_atom(s)])
        t0 = time.process_time()
        ctl.ground([("base", [])])
        times.append(time.process_time() - t0)
    return statistics.median(times) * 1000


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--vehicles", type=int, nargs="+", default=[20, 50, 100, 200])
    args = parser.parse_args()
    kb = kb_dir()
    chain = "".join((kb / f).read_text() for f in ("inputs.lp", "domain/scene.lp", "domain/order.lp", "domain/gaps.lp"))
    chain += "sense(E,T) :- fixation(E,P,_,T), P > 50.\nretained(E,T) :- was(driver,known(E),true,T).\n"
    base = {}
    for n in args.vehicles:
        facts = frame_facts(n)
        c, t = ground_ms(chain, facts), ground_ms(NAIVE, facts)
        base.setdefault("c", c), base.setdefault("t", t)
        print(f"{n:4d} vehicles: chain walk {c:8.2f} ms ({c / base['c']:5.1f}x)   "
              f"triples {t:8.2f} ms ({t / base['t']:6.1f}x)")
    print(f"measured: grounding the gaps with the KB's chain walk (kb/domain/gaps.lp), against the naive "
          f"triples encoding; each x against its own time at {args.vehicles[0]} vehicles")


if __name__ == "__main__":
    main()
