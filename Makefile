# situ: the two commands a newcomer needs are `make run` and `make test`.
PYTHON_FOR_VENV ?= /usr/bin/python3
VENV := .venv
BIN := $(VENV)/bin
SCENARIO ?= fixtures/default.jsonl
EXTRAS ?= test,ros,sim,studies

.PHONY: run test bench fixtures venv clean

# The venv sees Debian's site-packages, so ROS 1 from Debian (rospy, rosbag) is importable.
$(BIN)/situ: pyproject.toml
	test -x $(BIN)/python || $(PYTHON_FOR_VENV) -m venv --system-site-packages $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[$(EXTRAS)]'
	touch $@

venv: $(BIN)/situ

run: $(BIN)/situ
	@$(BIN)/situ run $(SCENARIO)

test: $(BIN)/situ
	$(BIN)/python -m pytest -q

bench: $(BIN)/situ
	$(BIN)/situ bench

# Regenerate the bundled scenarios (the tests check they are up to date).
fixtures: $(BIN)/situ
	$(BIN)/python tools/make_handmade_takeover.py
	$(BIN)/situ simulate --record fixtures/construction_site.jsonl --profile attentive --seed 1 --rate 10 --no-assess

clean:
	rm -rf $(VENV) build *.egg-info host/*.egg-info
