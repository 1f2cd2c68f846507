"""Write docs/KB.md: the KB's vocabulary, from the headers and `%*! ... *%` doc blocks of kb/*.lp.

    .venv/bin/python tools/kb_docs.py            # rewrite docs/KB.md
    .venv/bin/python tools/kb_docs.py --check    # exit 1 if docs/KB.md is out of date (a test runs this)

Each rule file's header (the comment block it opens with) and each documented predicate or
constant (`%*! name(Args)` or `%*! name` followed by its text) become a section of the page, in
the order of kb/main.lp's includes; the default of every #const is read from the file.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "host"))
from situ.kb import HOST_SHOW  # noqa: E402  (what the host drains: listed from the host itself)
KB = ROOT / "kb"
OUT = ROOT / "docs" / "KB.md"
_BLOCK = re.compile(r"^%\*!\s*(?P<head>[^\n]*)\n(?P<body>.*?)^\*%", re.S | re.M)
_CONST = re.compile(r"^\s*#const\s+([a-z][A-Za-z0-9_]*)\s*=\s*(-?\d+)\s*\.", re.M)
_INCLUDE = re.compile(r'^#include\s+"([^"]+)"\s*\.', re.M)
_SHOW = re.compile(r"^#show\s+([a-z][A-Za-z0-9_]*/\d+)\s*\.", re.M)


def header(text: str) -> str:
    """The comment block a file opens with, without the % and the ==== rules."""
    lines = []
    for line in text.splitlines():
        if not line.startswith("%"):
            break
        body = line[1:].strip() if line.startswith("% ") or line == "%" else line[1:]
        if set(body) <= {"="}:
            continue
        lines.append(line[2:] if line.startswith("% ") else "")
    return "\n".join(lines).strip()


def render() -> str:
    main = (KB / "main.lp").read_text(encoding="utf-8")
    files = _INCLUDE.findall(main)
    out = ["# The knowledge base's vocabulary", "",
           "Generated from the headers and `%*! ... *%` doc blocks of `kb/` by `tools/kb_docs.py` "
           "(do not edit by hand: edit the `.lp` file and run the tool; `make test` checks this page is up to date).",
           "", "Units inside the KB: lengths in cm, speeds in cm/s, accelerations in cm/s², times in ms, "
           "probabilities in ppm (parts per million), scores in permille. Every scene predicate has a view "
           "first (`world`: sensed, `driver`: the driver's mental belief state) and the frame last.", "",
           "## What the host reads (the output interface)", "",
           "`kb/main.lp` shows, for the command line: " + ", ".join(f"`{s}`" for s in _SHOW.findall(main)) + ". "
           "The host drains " + ", ".join(f"`{n}/{a}`" for n, a in HOST_SHOW) + " and the clingo-dl value of "
           "`target(W,C,T)` of each possible lane change (`host/situ/kb.py`, `HOST_SHOW`). Inside them "
           "the vocabulary is open: a divergence kind, score level, vehicle status, fluent or event that a "
           "rule adds reaches the JSON, `situ batch` and `situ report` with no host change.", ""]
    for name in files:
        path = KB / name
        text = path.read_text(encoding="utf-8")
        consts = dict(_CONST.findall(text))
        out += [f"## `kb/{name}`", "", "```text", header(text), "```", ""]
        for m in _BLOCK.finditer(text):
            head = m["head"].strip()
            body = " ".join(m["body"].split())
            if head in consts:
                out.append(f"- **`#const {head} = {consts[head]}`**: {body}")
            else:
                out.append(f"- **`{head}`**: {body}")
        undocumented = sorted(set(consts) - {m["head"].strip() for m in _BLOCK.finditer(text)})
        if undocumented:
            out.append("- constants: " + ", ".join(f"`{c} = {consts[c]}`" for c in undocumented))
        out.append("")
    return "\n".join(out).rstrip() + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if docs/KB.md is out of date")
    args = parser.parse_args(argv)
    text = render()
    if args.check:
        if not OUT.exists() or OUT.read_text(encoding="utf-8") != text:
            print(f"{OUT.relative_to(ROOT)} is out of date: run .venv/bin/python tools/kb_docs.py", file=sys.stderr)
            return 1
        return 0
    OUT.write_text(text, encoding="utf-8")
    print(f"wrote {OUT.relative_to(ROOT)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
