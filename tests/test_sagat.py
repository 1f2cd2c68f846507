"""SAGAT freeze probes without people: simulated participants who answer from a memory with known
parameters (the driver view of situ's own model run with retention_ms=4000, with some slips), and a
participant who answers at random.

A study of three short synthetic take-overs (situ.synthetic) on a local Dask cluster
of two workers, 8 s at 4 Hz: `situ sagat plan` at the default freezes and a few more times; the simulated
participant's answers are the plan's predictions under retention_ms=4000; `situ sagat score` with
the KB's default constants (retention_ms=8000, a mismatch) and `situ sagat fit` over a grid of
retention times must find the participant's retention again, and the random participant must
score at chance.
"""

from __future__ import annotations

import csv
import json
import random

import clingo
import pytest

from situ import sagat
from situ.assessment import drain
from situ.cli import main
from situ.reasoner import Model
from situ.synthetic import takeover_drive, write_drive

SEEDS = (0, 1, 2)
AT = ["3.0", "4.4", "6.0", "7.0", "7.75"]
RETENTION = 4000                 # the simulated participant's memory
GRID = [2000, 4000, 8000]
SLIPS = 0.1                      # share of the simulated participant's answers that are slips


def _read(path) -> list[dict]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    root = tmp_path_factory.mktemp("sagat")
    drives = root / "drives"
    records = {}
    for seed in SEEDS:
        records[f"drive_{seed}"] = takeover_drive(seed=seed, duration=8.0, rate=4.0)
        write_drive(drives / f"drive_{seed}.jsonl", records[f"drive_{seed}"])
    sheet = root / "sheet.csv"
    argv = ["sagat", "plan", str(drives), "--out", str(sheet), "-c", f"retention_ms={RETENTION}",
            "--workers", "2", "--no-progress"]
    for t in AT:
        argv += ["--at", t]
    assert main(argv) == 0
    rows = _read(sheet)

    # The participants: "sim" answers what situ predicts a driver with a 4 s memory answers, with
    # a slip (another answer of that kind of question) in 10% of the questions; "rand" answers at
    # random among the answers that kind of question gets.
    rng = random.Random(7)
    options: dict[str, list[str]] = {}
    for r in rows:
        options.setdefault(sagat.query_kind(r["query"]), [])
        for a in (r["truth"], r["predicted"]):
            if a not in options[sagat.query_kind(r["query"])]:
                options[sagat.query_kind(r["query"])].append(a)
    answers = []
    for r in rows:
        kind = options[sagat.query_kind(r["query"])]
        own = r["predicted"]
        if rng.random() < SLIPS and len(kind) > 1:
            own = rng.choice([a for a in kind if a != own])
        answers.append({"participant": "sim", "drive": r["drive"], "t": r["t"], "query": r["query"], "answer": own})
        answers.append({"participant": "rand", "drive": r["drive"], "t": r["t"], "query": r["query"],
                        "answer": rng.choice(kind)})
    answers_csv = root / "answers.csv"
    sagat.write_csv(answers_csv, answers, sagat.ANSWER_COLUMNS)
    return {"root": root, "drives": drives, "records": records, "sheet": sheet, "rows": rows,
            "answers": answers_csv}


@pytest.fixture(scope="module")
def scored(study):
    out = study["root"] / "summary.csv"
    freezes = study["root"] / "freezes.csv"
    report = study["root"] / "sagat.html"
    assert main(["sagat", "score", str(study["drives"]), "--answers", str(study["answers"]), "--out", str(out),
                 "--freezes", str(freezes), "--report", str(report), "--workers", "2", "--no-progress"]) == 0
    return {"rows": _read(out), "freezes": _read(freezes), "path": out, "report": report}


@pytest.fixture(scope="module")
def fitted(study):
    out = study["root"] / "fit.csv"
    grid = "retention_ms=" + ",".join(str(g) for g in GRID)
    assert main(["sagat", "fit", str(study["drives"]), "--answers", str(study["answers"]), "--grid", grid,
                 "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    return _read(out)


# --------------------------------------------------------------------------- the sheet


def test_the_sheet_has_the_contract_columns_and_a_question_per_query(study):
    with open(study["sheet"], encoding="utf-8") as f:
        assert f.readline().strip() == "drive,t,query,level,question,truth,predicted"
    rows = study["rows"]
    assert {r["drive"] for r in rows} == {f"drive_{s}" for s in SEEDS}
    assert {r["level"] for r in rows} == {"1", "2", "3"}
    for r in rows:
        assert r["question"] and r["question"] != r["query"] + "?"          # a template of its own
        assert "{" not in r["question"] and "?" in r["question"]
        assert r["truth"] and r["predicted"]                                 # both views answer
    # the constants in the questions are the KB's (with the run's overrides)
    assert any("within 50 m behind you" in r["question"] for r in rows)
    assert any("within the next 3 s" in r["question"] for r in rows)


def test_default_freezes_are_the_tor_the_take_over_and_the_lane_change(study):
    times = {}
    for r in study["rows"]:
        times.setdefault(r["drive"], set()).add(float(r["t"]))
    for name, records in study["records"].items():
        frames = [r for r in records if "t" in r]
        tor = next(f["t"] for f in frames if f["automation"]["takeover_request"])
        take = next(f["t"] for f in frames if not f["automation"]["ego_automation_state"])
        change = next(i for i, f in enumerate(frames) if f["ego"]["current_lane"] != frames[0]["ego"]["current_lane"])
        expected = {round(tor, 3), round(take, 3), round(frames[change - 1]["t"], 3)} | {float(t) for t in AT}
        assert times[name] == expected, name


# --------------------------------------------------------------------------- scores


def _row(rows, participant, level):
    return next(r for r in rows if r["participant"] == participant and r["level"] == str(level))


def test_summary_columns(scored):
    with open(scored["path"], encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    assert header[:8] == ["participant", "level", "n", "sagat_score", "agreement", "kappa",
                          "error_precision", "error_recall"]
    assert {"baseline_agreement", "baseline_kappa", "situ_score_r", "situ_score_mean"} <= set(header)
    assert {(r["participant"], r["level"]) for r in scored["rows"]} >= {
        (p, lv) for p in ("sim", "rand", "all") for lv in ("1", "2", "3", "all")}
    assert "SAGAT freeze probes" in scored["report"].read_text(encoding="utf-8")


def test_random_answers_score_at_chance(scored):
    row = _row(scored["rows"], "rand", "all")
    assert int(row["n"]) > 200
    # within each query kind a random answerer agrees at chance; Cohen's kappa over all answers
    # credits it with answering a yes/no question with yes or no, a count with a count
    assert abs(float(row["kappa_by_query"])) < 0.15
    assert float(row["kappa"]) > float(row["kappa_by_query"]) + 0.05


def test_the_simulated_participant_agrees_with_situ_beyond_the_baseline(scored):
    sim = _row(scored["rows"], "sim", "all")
    # even with the wrong retention (the KB's 8 s against the participant's 4 s) situ's driver
    # view predicts the answers better than "the driver knows everything"
    assert float(sim["agreement"]) > float(sim["baseline_agreement"])
    assert float(sim["kappa"]) > float(sim["baseline_kappa"])
    assert float(sim["kappa"]) > 0.5
    # the errors situ predicts are made; with its longer memory it misses some the participant makes
    # (their recall is higher with the participant's own retention: see the fit)
    assert float(sim["error_precision"]) > 0.7
    assert float(_row(scored["rows"], "rand", "all")["agreement"]) < float(sim["agreement"])


def test_per_freeze_scores_and_the_correlation_with_situ(scored):
    points = [f for f in scored["freezes"] if f["participant"] == "sim"]
    assert points and all(f["situ_score"] != "" for f in points if f["level"] in ("1", "2"))
    # the simulated participant's L1 score follows situ's L1 (both come from the driver view)
    assert float(_row(scored["rows"], "sim", 1)["situ_score_r"]) > 0.3


# --------------------------------------------------------------------------- fit


def test_agreement_is_lower_for_mismatched_constants(fitted):
    sim = {int(r["retention_ms"]): float(r["agreement"]) for r in fitted if r["participant"] == "sim"}
    assert set(sim) == set(GRID)
    assert sim[RETENTION] == max(sim.values())
    assert sim[2000] < sim[RETENTION] and sim[8000] < sim[RETENTION]
    assert sim[RETENTION] >= 1 - 2 * SLIPS
    recall = {int(r["retention_ms"]): float(r["error_recall"]) for r in fitted if r["participant"] == "sim"}
    assert recall[RETENTION] > recall[8000] and recall[RETENTION] > 0.7


def test_fit_recovers_the_participants_retention(fitted):
    best = {r["participant"]: int(r["retention_ms"]) for r in fitted if r["best"] == "True"}
    assert set(best) == {"sim", "rand", "all"}
    assert abs(GRID.index(best["sim"]) - GRID.index(RETENTION)) <= 1
    assert best["sim"] == RETENTION


# --------------------------------------------------------------------------- the parts


def test_kappa_is_cohens_and_by_query_takes_chance_within_each_kind():
    # Cohen's classic 2x2 example: 20 yes/yes, 5 yes/no, 10 no/yes, 15 no/no: po 0.7, pe 0.5, kappa 0.4
    pairs = ([("q", "yes", "yes")] * 20 + [("q", "yes", "no")] * 5 + [("q", "no", "yes")] * 10
             + [("q", "no", "no")] * 15)
    assert sagat.kappa(pairs) == pytest.approx(0.4)
    assert sagat.kappa(pairs, by_kind=True) == pytest.approx(0.4)
    # two kinds, Cohen's kappa: the chance agreement from the answer frequencies over all 52 pairs
    # (A: 25 yes, 25 no, 1 a, 1 b; B: 30 yes, 20 no, 1 a, 1 b)
    both = pairs + [("r", "a", "a"), ("r", "b", "b")]
    po, pe = 37 / 52, (25 * 30 + 25 * 20 + 1 + 1) / 52 ** 2
    assert sagat.kappa(both) == pytest.approx((po - pe) / (1 - pe))
    # by query: chance agreement per kind (answers to different questions never agree by chance)
    pe_by_kind = (50 / 52) * 0.5 + (2 / 52) * 0.5
    assert sagat.kappa(both, by_kind=True) == pytest.approx((po - pe_by_kind) / (1 - pe_by_kind))
    assert sagat.kappa([("q", "yes", "yes")] * 3) is None          # undefined: chance agreement 1
    assert sagat.kappa([]) is None


def test_metrics_error_precision_and_recall():
    def item(answer, truth, predicted):
        return sagat.Item("p", "d", 1.0, "q(left)", 1, answer, truth, predicted, {})

    items = [item("no", "yes", "no"),    # error predicted and made
             item("yes", "yes", "no"),   # error predicted, not made
             item("no", "yes", "yes"),   # error made, not predicted
             item("yes", "yes", "yes")]  # right, as predicted
    m = sagat.metrics(items)
    assert m["n"] == 4
    assert m["sagat_score"] == 0.5 and m["agreement"] == 0.5
    assert m["error_precision"] == 0.5 and m["error_recall"] == 0.5
    assert m["baseline_agreement"] == 0.5


def test_queries_and_questions():
    assert sagat.split_query("where(v3)") == ("where", ["v3"])
    assert sagat.split_query("at_most(-2,between(a,b))") == ("at_most", ["-2", "between(a,b)"])
    assert sagat.split_query("merge_gap") == ("merge_gap", [])
    assert sagat.normal_answer(" at(-2, behind) ") == "at(-2,behind)"
    assert sagat.normal_answer("") == "unknown"
    questions = sagat.Questions("en", consts={"sagat_behind_cm": 3000})
    assert "within 30 m behind you on the lane to your left" in questions.question("vehicle_behind_within(left)")
    assert questions.question("my_new_query(x)") == "my_new_query(x)?"            # the default template
    with pytest.raises(sagat.SagatError, match="no SAGAT questions"):
        sagat.Questions("xx")
    with pytest.raises(sagat.SagatError):
        sagat.parse_grid(["retention_ms=a,b"])
    assert sagat.grid_points({"a": [1, 2], "b": [3]}, {"c": 0}) == [{"c": 0, "a": 1, "b": 3}, {"c": 0, "a": 2, "b": 3}]


def test_drain_gives_every_query_both_views_or_null():
    f, n, s = clingo.Function, clingo.Number, clingo.String
    model = Model(atoms={"sagat": [
        [f("where", [s("v3")]), n(1), f("world"), f("at", [n(-2), f("behind")])],
        [f("where", [s("v3")]), n(1), f("driver"), f("unknown")],
        [f("between", [s("v3")]), n(2), f("world"), n(1)],
    ]}, assignment={})
    a = drain(model, 0, 0.0, "ego", {})
    assert a.to_dict()["sagat"] == [
        {"query": "between(v3)", "level": 2, "truth": "1", "predicted": None},
        {"query": "where(v3)", "level": 1, "truth": "at(-2,behind)", "predicted": "unknown"},
    ]


@pytest.fixture(scope="module")
def handmade_with_sagat(handmade_records):
    from situ import assess_records
    from situ.config import Config
    return [a.to_dict() for a in assess_records(handmade_records, source="handmade", config=Config(sagat=True))]


def test_sagat_answers_only_when_asked(handmade_assessments, handmade_with_sagat):
    """The default output has no `sagat` key (kb/tasks/sagat.lp is not even ground), Config(sagat=True)
    (situ run --sagat) gives every frame its list; everything else stays the same."""
    from situ.kb import host_statements
    assert all("sagat" not in a for a in handmade_assessments)
    assert all(isinstance(a["sagat"], list) for a in handmade_with_sagat)
    assert sum(len(a["sagat"]) for a in handmade_with_sagat) > 0
    assert [{k: v for k, v in a.items() if k != "sagat"} for a in handmade_with_sagat] == handmade_assessments
    files = {s.location.begin.filename.rsplit("/kb/", 1)[-1] for s in host_statements(False)}
    assert "tasks/sagat.lp" not in files and "tasks/sagat.lp" in \
        {s.location.begin.filename.rsplit("/kb/", 1)[-1] for s in host_statements(True)}
    assert not any("sagat" in str(s) for s in host_statements(False))


def test_situ_run_sagat_flag(tmp_path):
    drive = write_drive(tmp_path / "d.jsonl", takeover_drive(seed=0, duration=1.0, rate=4.0))
    plain, asked = tmp_path / "plain.jsonl", tmp_path / "asked.jsonl"
    assert main(["run", str(drive), "--out", str(plain), "--recycle-every", "0"]) == 0
    assert main(["run", str(drive), "--out", str(asked), "--sagat", "--recycle-every", "0"]) == 0
    plain_rows = [json.loads(x) for x in plain.read_text(encoding="utf-8").splitlines()]
    asked_rows = [json.loads(x) for x in asked.read_text(encoding="utf-8").splitlines()]
    assert len(plain_rows) == len(asked_rows) == 4
    assert all("sagat" not in r for r in plain_rows) and all(r["sagat"] for r in asked_rows)


def test_every_query_of_the_handmade_drive_is_answered_in_both_views(handmade_with_sagat):
    handmade_assessments = handmade_with_sagat
    seen = set()
    for a in handmade_assessments:
        probes = a["sagat"]
        assert [p["query"] for p in probes] == sorted(p["query"] for p in probes)
        for p in probes:
            assert p["truth"] is not None and p["predicted"] is not None
            assert p["level"] in (1, 2, 3)
            seen.add(sagat.query_kind(p["query"]))
    assert seen == {"vehicle_behind_within", "where", "merge_gap", "between", "lane_change_possible",
                    "closest_behind"}
    json.dumps(handmade_assessments[-1])


def test_command_errors_name_the_problem(tmp_path, capsys):
    drive = write_drive(tmp_path / "d.jsonl", takeover_drive(seed=0, duration=1.0, rate=2.0))
    bad = tmp_path / "bad.csv"
    bad.write_text("participant,drive,query,answer\np,d,where(v1),unknown\n", encoding="utf-8")
    assert main(["sagat", "score", str(drive), "--answers", str(bad), "--out", str(tmp_path / "s.csv")]) == 2
    assert "missing: t" in capsys.readouterr().err
    good = tmp_path / "answers.csv"
    good.write_text("participant,drive,t,query,answer\np,d,0.5,where(v1),unknown\n", encoding="utf-8")
    assert main(["sagat", "fit", str(drive), "--answers", str(good), "--grid", "retentio_ms=1,2"]) == 2
    assert "--grid retentio_ms: the knowledge base has no #const retentio_ms; did you mean retention_ms?" \
        in capsys.readouterr().err
    assert main(["sagat", "score", str(drive), "--answers", str(good), "--out", str(tmp_path / "s.csv"),
                 "-c", "retention_ms=x"]) == 2                          # as situ run and situ batch
    assert "situ sagat score: -c retention_ms=x: expected NAME=INTEGER" in capsys.readouterr().err


def test_situ_report_shows_the_sagat_section(study, scored, tmp_path):
    from situ import batch

    out = tmp_path / "results"
    drive = sorted(study["drives"].glob("*.jsonl"))[0]
    batch.write_summary(batch.assess_drive(str(drive), "d", str(out))["rows"], out)
    html = tmp_path / "report.html"
    assert main(["report", str(out), "--out", str(html), "--sagat", str(scored["path"])]) == 0
    text = html.read_text(encoding="utf-8")
    # the table's headers may break at their underscores (<wbr>: the page fits a 1400 px window)
    assert "<h2>SAGAT freeze probes</h2>" in text and "sagat_score" in text.replace("<wbr>", "")
    assert main(["report", str(out), "--out", str(html), "--sagat", str(tmp_path / "none.csv")]) == 2


def test_fit_warns_about_answers_that_match_no_query_as_score_does(tmp_path, capsys):
    drive = write_drive(tmp_path / "d.jsonl", takeover_drive(seed=0, duration=1.0, rate=2.0))
    answers = tmp_path / "answers.csv"
    answers.write_text("participant,drive,t,query,answer\n"
                       "p,d,0.5,no_such_query(v1),yes\n"
                       "p,elsewhere,0.5,where(v1),unknown\n", encoding="utf-8")
    assert main(["sagat", "fit", str(drive), "--answers", str(answers), "--grid", "retention_ms=4000,8000",
                 "--workers", "1", "--no-progress"]) == 0
    err = capsys.readouterr().err
    assert "situ sagat fit: the answers name drives that are no recording: elsewhere" in err
    assert "situ sagat fit: 2 answers match no query of the assessment at any grid point" in err   # as score counts
    assert "no_such_query(v1)" in err


def test_answers_matched_at_some_grid_points_only_are_told_apart():
    def result(queries):
        return {"drive": "d", "freezes": [{"at": 0.5, "scores": {}, "sagat": [
            {"query": q, "level": 1, "truth": "yes", "predicted": "yes"} for q in queries]}]}

    answers = [{"participant": "p", "drive": "d", "t": 0.5, "query": q, "answer": "yes"}
               for q in ("a", "b", "c")]
    found = {(0, "d"): result(["a", "b"]), (1, "d"): result(["a"])}
    never, partly = sagat.unmatched_at_points(answers, found, ["d"], 2)
    assert [a["query"] for a in never] == ["c"] and [a["query"] for a in partly] == ["b"]


# --------------------------------------------------------------------------- a study's own results


@pytest.fixture(scope="module")
def batched(study):
    """The study's drives through `situ batch --sagat` (the KB's default constants, SAGAT answers in
    the assessments, as a study that means to run SAGAT on its results asks for them)."""
    out = study["root"] / "batch"
    assert main(["batch", str(study["drives"]), "--out", str(out), "--workers", "2", "--no-progress",
                 "--sagat"]) == 0
    return out


def _no_assessment(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("a drive was assessed again")
    monkeypatch.setattr(sagat, "_assess_freezes", refuse)


def test_batch_json_records_the_constants_the_drives_ran_with(batched):
    assert json.loads((batched / "batch.json").read_text(encoding="utf-8"))["consts"] == {}


def test_a_batch_output_is_planned_from_its_own_assessments(study, batched, tmp_path, monkeypatch, capsys):
    sheet = tmp_path / "sheet.csv"
    _no_assessment(monkeypatch)
    argv = ["sagat", "plan", str(batched), "--out", str(sheet), "--no-progress"]
    for t in AT:
        argv += ["--at", t]
    assert main(argv) == 0
    assert f"3 drive assessment(s) reused from {batched}, 0 assessed" in capsys.readouterr().err
    # the same sheet as freezing the recordings themselves (assessed here, in this process)
    direct = [sagat.freeze_drive(str(study["drives"] / f"{name}.jsonl"), name, {}, [float(t) for t in AT])
              for name in sorted(study["records"])]
    expected = sagat.sheet_rows(direct, sagat.Questions())
    assert _read(sheet) == [{k: str(v) for k, v in r.items()} for r in expected]


def test_a_batch_output_is_scored_from_its_own_assessments(study, scored, batched, tmp_path, monkeypatch, capsys):
    out = tmp_path / "summary.csv"
    _no_assessment(monkeypatch)
    assert main(["sagat", "score", str(batched), "--answers", str(study["answers"]), "--out", str(out),
                 "--no-progress"]) == 0
    assert f"3 drive assessment(s) reused from {batched}, 0 assessed" in capsys.readouterr().err
    assert _read(out) == scored["rows"]      # as scoring the recordings


def test_fit_on_a_batch_output_assesses_only_the_grid_points_it_did_not_run(study, fitted, batched, tmp_path):
    out = tmp_path / "fit.csv"
    result = sagat.fit([batched], study["answers"], {"retention_ms": GRID}, out=out, workers=2)
    default = GRID.index(sagat.kb_constants()["retention_ms"])          # the batch ran the KB's default
    assert result["provenance"]["reused"] == [f"drive_{s}@{default}" for s in SEEDS]
    assert len(result["provenance"]["assessed"]) == len(SEEDS) * (len(GRID) - 1)
    assert _read(out) == fitted              # as fitting on the recordings


def test_a_batch_without_sagat_answers_says_so_and_assesses_again(batched, tmp_path, capsys):
    import shutil

    bare = tmp_path / "bare"
    shutil.copytree(batched, bare)
    for f in (bare / "drives").glob("*.jsonl"):      # as a batch run without SAGAT answers writes them
        lines = [json.loads(line) for line in f.read_text(encoding="utf-8").splitlines() if line.strip()]
        f.write_text("".join(json.dumps({k: v for k, v in a.items() if k != "sagat"}) + "\n" for a in lines),
                     encoding="utf-8")
    sheets = {}
    for name, results in (("full", batched), ("bare", bare)):
        sheets[name] = tmp_path / f"{name}.csv"
        assert main(["sagat", "plan", str(results), "--only-at", "--at", "3.0", "--out", str(sheets[name]),
                     "--workers", "2", "--no-progress"]) == 0
    err = capsys.readouterr().err
    assert f"situ sagat plan: {bare} has no SAGAT answers (the batch ran without them): assessing 3 drive(s) " \
           "again from the recordings" in err
    assert f"0 drive assessment(s) reused from {bare}, 3 assessed" in err
    assert _read(sheets["bare"]) == _read(sheets["full"]) and _read(sheets["full"])


def test_a_sweep_output_is_frozen_at_the_setting_that_c_names(study, batched, tmp_path, monkeypatch, capsys):
    import shutil

    sweep = tmp_path / "sweep"            # a sweep of retention_ms whose 8000 setting is the batch's drives
    (sweep / "drives").mkdir(parents=True)
    shutil.copytree(batched / "drives", sweep / "drives" / "retention_ms=8000")
    meta = json.loads((batched / "batch.json").read_text(encoding="utf-8"))
    meta.update(sweep={"retention_ms": [2000, 8000]}, settings=["retention_ms=2000", "retention_ms=8000"])
    (sweep / "batch.json").write_text(json.dumps(meta), encoding="utf-8")
    _no_assessment(monkeypatch)
    out = tmp_path / "s.csv"
    argv = ["sagat", "score", str(sweep), "--answers", str(study["answers"]), "--out", str(out), "--no-progress"]
    assert main(argv + ["-c", "retention_ms=4000"]) == 2          # no setting of the sweep
    assert (f"situ sagat score: {sweep} is a sweep of 2 settings (retention_ms=2000; retention_ms=8000): name one "
            "with -c, e.g. -c retention_ms=2000") in capsys.readouterr().err
    for consts in (["-c", "retention_ms=8000"], []):                 # 8000 is the KB's default
        assert main(argv + consts) == 0
        assert "3 drive assessment(s) reused" in capsys.readouterr().err


def test_a_batch_output_is_the_only_input(batched, study, tmp_path, capsys):
    assert main(["sagat", "plan", str(batched), str(study["drives"]), "--out", str(tmp_path / "s.csv")]) == 2
    assert f"{batched}: a `situ batch` output directory is the only input" in capsys.readouterr().err


def test_fit_says_that_grid_points_tie_and_lists_them(tmp_path, monkeypatch, capsys):
    drive = write_drive(tmp_path / "d.jsonl", takeover_drive(seed=0, duration=1.0, rate=2.0))
    answers = tmp_path / "answers.csv"
    answers.write_text("participant,drive,t,query,answer\np,d,0.5,q(a),yes\np,d,0.5,q(b),no\n", encoding="utf-8")

    def same_at_every_point(study, names, grid, times, **kwargs):   # the constants change no answer
        probes = [{"query": "q(a)", "level": 1, "truth": "yes", "predicted": "yes"},
                  {"query": "q(b)", "level": 1, "truth": "yes", "predicted": "no"}]
        return {(k, "d"): {"drive": "d", "error": None, "freezes": [{"at": 0.5, "scores": {}, "sagat": probes}]}
                for k in range(len(grid))}
    monkeypatch.setattr(sagat, "run_freezes", same_at_every_point)
    out = tmp_path / "fit.csv"
    assert main(["sagat", "fit", str(drive), "--answers", str(answers), "--grid", "retention_ms=2000,4000",
                 "--grid", "fixation_threshold=50,60", "--out", str(out), "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert ("p: a tie of 4 grid points (agreement 1.000, kappa 1.000, n 2): retention_ms=2000 fixation_threshold=50; "
            "retention_ms=2000 fixation_threshold=60; retention_ms=4000 fixation_threshold=50; "
            "retention_ms=4000 fixation_threshold=60") in printed
    rows = _read(out)
    assert all(r["tied"] == "True" for r in rows) and sum(r["best"] == "True" for r in rows) == 2  # p and all


def test_the_example_answers_fit_the_bundled_recording():
    """fixtures/sagat/sheet.csv is `situ sagat plan fixtures/handmade_takeover.jsonl` as the KB
    plans it today, and every answer of fixtures/sagat/answers.csv (tools/simulated_answers.py)
    is a question of it: the README's `score` and `fit` commands run on them."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1] / "fixtures"
    result = sagat.freeze_drive(str(root / "handmade_takeover.jsonl"), "handmade_takeover")
    rows = sagat.sheet_rows([result], sagat.Questions())
    assert _read(root / "sagat" / "sheet.csv") == [{k: str(v) for k, v in r.items()} for r in rows]
    answers = sagat.read_answers(root / "sagat" / "answers.csv")
    items, unmatched = sagat.join(answers, [result])
    assert not unmatched and len(items) == 3 * len(rows)
    assert {i.participant for i in items} == {"long_memory", "short_memory", "guesser"}
