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


# ---------------------------------------------------------------------------
# The two tiers (README "Two commands"): `make check` runs `-m "not slow"`, `make test` everything.
# A test is slow when it runs a SUMO simulation, a Dask cluster, a ROS master, a browser, a
# benchmark, a command end to end on a whole recording (a subprocess that imports situ and
# assesses), or times a Ctrl-C: seconds of CPU each, where a unit test takes milliseconds.
# Whole modules here; single slow tests of the other modules carry @pytest.mark.slow themselves.
SLOW_MODULES = {
    "test_sumo", "test_cluster", "test_live_ros", "test_ros_node", "test_live", "test_bench",
    "test_bench_e2e", "test_kb_mutation", "test_newuser_make_run", "test_sweep", "test_sagat",
    "test_batch", "test_faults", "test_isolated", "test_takeover_scenario", "test_report",
    "test_run_sinks", "test_mcap", "test_stream", "test_maps", "test_open_vocabulary",
    "test_design_floors", "test_explain_command", "test_explain_scenario",
    "test_newuser_cli", "test_newuser_files", "test_ros_bags",
}
# Modules whose tests share a ROS master, a cluster or an expensive module-scoped fixture: on one
# xdist worker (make: --dist loadgroup), so the fixture is made once.
GROUPED_MODULES = {
    "test_ros_node", "test_live_ros", "test_cluster", "test_sagat", "test_sweep", "test_batch",
    "test_bench_e2e", "test_report", "test_maps", "test_stream", "test_newuser_cli", "test_newuser_files",
    "test_ros_bags", "test_explain_scenario", "test_formats_doc", "test_open_vocabulary", "test_readme_recipe",
}


def pytest_collection_modifyitems(config, items):
    for item in items:
        module = item.module.__name__.rsplit(".", 1)[-1] if item.module is not None else ""
        if module in SLOW_MODULES:
            item.add_marker(pytest.mark.slow)
        if module in GROUPED_MODULES:
            item.add_marker(pytest.mark.xdist_group(module))
