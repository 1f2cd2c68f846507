"""docs/KB.md, the KB's vocabulary, is generated from kb/ and must be up to date."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_kb_vocabulary_page_is_up_to_date():
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "kb_docs.py"), "--check"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_every_public_predicate_of_the_output_interface_is_documented():
    text = (ROOT / "docs" / "KB.md").read_text(encoding="utf-8")
    for head in ("divergence(Kind,Element,Priority,T)", "score(Level,Permille,T)", "attention_target(X,T)",
                 "vehicle_status(E,S,T)", "relevant(E,T)", "ego_lane_change(W,L1,L2,Loc,T)", "memory(E,L,T)",
                 "sense(E,T)", "holds_at(W,F,V,T)", "possible(W,C,T)"):
        assert f"**`{head}`**" in text, head
