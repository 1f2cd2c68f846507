# situ: the two commands a newcomer needs are `make run` and `make test` (`make check`: the fast tier).
PYTHON_FOR_VENV ?= /usr/bin/python3
# make -C situ run > out.jsonl: no "Entering directory" lines on standard output
MAKEFLAGS += --no-print-directory
VENV := .venv
BIN := $(VENV)/bin
SCENARIO ?= fixtures/default.jsonl
EXTRAS ?= test,ros,sim,studies,gaze

.PHONY: run test check bench fixtures venv clean mutation
# Both tiers run on TEST_WORKERS cores (pytest-xdist); the tests of one module that share a ROS
# master or a cluster stay on one worker (@pytest.mark.xdist_group, --dist loadgroup).
TEST_WORKERS ?= 2
PYTEST_PARALLEL := -n $(TEST_WORKERS) --dist loadgroup

# The venv sees Debian's site-packages, so ROS 1 from Debian (rospy, rosbag) is importable.
# Silent, and everything it prints goes to standard error: `make run > out.jsonl` is JSON lines only.
$(BIN)/situ: pyproject.toml
	@echo "make: building $(VENV) (pip install -e '.[$(EXTRAS)]'; the first time takes a few minutes)" >&2
	@test -x $(BIN)/python || $(PYTHON_FOR_VENV) -m venv --system-site-packages $(VENV) >&2
	@$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[$(EXTRAS)]' >&2
	@touch $@

venv: $(BIN)/situ

# Standard output carries only the assessments (one JSON object per frame); the rest goes to stderr.
run: $(BIN)/situ
	@$(BIN)/situ run $(SCENARIO)

# The complete suite (CI runs it).
test: $(BIN)/situ
	$(BIN)/python -m pytest -q $(PYTEST_PARALLEL)

# The fast tier, after each edit: the KB's fixtures and the unit tests (not the tests marked slow).
check: $(BIN)/situ
	$(BIN)/python -m pytest -q $(PYTEST_PARALLEL) -m "not slow"

bench: $(BIN)/situ
	$(BIN)/situ bench

# Mutation testing of the KB: the share of one-rule mutants of kb/ that the fixtures of kb/tests
# kill (tools/kb_mutation.py; fails below --goal 0.95). E.g. MUTATION_ARGS="--file kb/domain/gaps.lp".
mutation: $(BIN)/situ
	$(BIN)/python tools/kb_mutation.py $(MUTATION_ARGS)

# Regenerate the bundled scenarios (the tests check they are up to date).
fixtures: $(BIN)/situ
	$(BIN)/python tools/make_handmade_takeover.py
	$(BIN)/situ simulate --record fixtures/construction_site.jsonl --profile attentive --seed 1 --rate 10 --no-assess

clean:
	rm -rf $(VENV) build *.egg-info host/*.egg-info
