"""Answers of simulated participants to a SAGAT query sheet (how fixtures/sagat/answers.csv is made).

    python tools/simulated_answers.py SHEET.csv --participant NAME=PREDICTED.csv ... \
        [--random NAME] [--slips 0.1] [--seed 7] --out ANSWERS.csv

SHEET.csv is the sheet the participants are given (`situ sagat plan`). A participant NAME=PREDICTED.csv
answers each question of SHEET.csv as situ predicts a driver answers it in PREDICTED.csv (a sheet
of the same drives planned with other KB constants, e.g. `-c retention_ms=2000`: a driver with a
2 s memory; a query PREDICTED.csv does not ask is answered as SHEET.csv predicts), except for a
share --slips of the questions, answered with another answer that kind of question gets (a slip).
--random NAME adds a participant who answers every question at random among those answers. The
same seed gives the same answers. The answers are the columns `situ sagat score --answers` reads:
participant,drive,t,query,answer.

fixtures/sagat/answers.csv was made so (docs/SAGAT.md, "The example study"):

    situ sagat plan fixtures/handmade_takeover.jsonl --out fixtures/sagat/sheet.csv
    situ sagat plan fixtures/handmade_takeover.jsonl -c retention_ms=2000 --out /tmp/sheet_2000.csv
    python tools/simulated_answers.py fixtures/sagat/sheet.csv --participant long_memory=fixtures/sagat/sheet.csv \
        --participant short_memory=/tmp/sheet_2000.csv --random guesser --out fixtures/sagat/answers.csv
"""

from __future__ import annotations

import argparse
import csv
import random
import sys


def _read(path: str) -> list[dict]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def kind(query: str) -> str:
    return query.split("(", 1)[0]


def answers(sheet: list[dict], participants: dict[str, list[dict]], randoms: list[str], slips: float,
            seed: int) -> list[dict]:
    rng = random.Random(seed)
    options: dict[str, list[str]] = {}
    for rows in [sheet, *participants.values()]:
        for r in rows:
            for a in (r["truth"], r["predicted"]):
                if a not in options.setdefault(kind(r["query"]), []):
                    options[kind(r["query"])].append(a)
    out = []
    for name, predicted in participants.items():
        own = {(r["drive"], r["t"], r["query"]): r["predicted"] for r in predicted}
        for r in sheet:
            answer = own.get((r["drive"], r["t"], r["query"]), r["predicted"])
            others = [a for a in options[kind(r["query"])] if a != answer]
            if others and rng.random() < slips:
                answer = rng.choice(others)
            out.append({"participant": name, "drive": r["drive"], "t": r["t"], "query": r["query"], "answer": answer})
    for name in randoms:
        for r in sheet:
            out.append({"participant": name, "drive": r["drive"], "t": r["t"], "query": r["query"],
                        "answer": rng.choice(options[kind(r["query"])])})
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("sheet", help="the query sheet the participants answer (situ sagat plan --out)")
    p.add_argument("--participant", action="append", default=[], metavar="NAME=PREDICTED.csv",
                   help="a participant who answers as PREDICTED.csv's prediction (repeatable)")
    p.add_argument("--random", action="append", default=[], metavar="NAME", help="a participant who guesses")
    p.add_argument("--slips", type=float, default=0.1, help="share of slips (default 0.1)")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--out", required=True, metavar="ANSWERS.csv")
    args = p.parse_args(argv)
    sheet = _read(args.sheet)
    participants = {}
    for item in args.participant:
        name, sep, path = item.partition("=")
        if not sep or not name or not path:
            print(f"simulated_answers: --participant {item!r}: expected NAME=PREDICTED.csv", file=sys.stderr)
            return 2
        participants[name] = _read(path)
    rows = answers(sheet, participants, args.random, args.slips, args.seed)
    with open(args.out, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=["participant", "drive", "t", "query", "answer"], lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    print(f"simulated_answers: {len(rows)} answers of {len(participants) + len(args.random)} participants "
          f"-> {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
