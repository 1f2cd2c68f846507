# situ: the two commands a newcomer needs are `make run` and `make test`.
PYTHON_FOR_VENV ?= /usr/bin/python3
VENV := .venv
BIN := $(VENV)/bin
SCENARIO ?= fixtures/default.jsonl

.PHONY: run test bench venv clean

# The venv sees Debian's site-packages, so ROS 1 from Debian (rospy, rosbag) is importable.
$(BIN)/situ: pyproject.toml
	test -x $(BIN)/python || $(PYTHON_FOR_VENV) -m venv --system-site-packages $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[test]'
	touch $@

venv: $(BIN)/situ

run: $(BIN)/situ
	$(BIN)/situ run $(SCENARIO)

test: $(BIN)/situ
	$(BIN)/python -m pytest -q

bench: $(BIN)/situ
	$(BIN)/situ bench

clean:
	rm -rf $(VENV) build *.egg-info host/*.egg-info
