# Two commands on a fresh machine (Python 3.11+ is all it needs):
#   make serve   - the main job
#   make test    - the test suite
# `make` creates and fills its own virtual environment in .venv on first use.

PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
VSS     = $(VENV)/bin/vss
STAMP   = $(VENV)/.installed-stamp
PYTEST_ARGS ?=
HOST ?= 127.0.0.1
PORT ?= 8000

.PHONY: all venv bytecode serve test test-fast bench clean

all: test

$(STAMP): pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[service,test]"
	@touch $(STAMP)

venv: $(STAMP)

# the project's own bytecode, kept current (0.1 s when it is): pip compiles what it installs into
# site-packages, not an editable project, and where PYTHONDONTWRITEBYTECODE is set (containers,
# some CI machines) every process would compile planner/ and api/ from source again, 0.15-0.3 s
# of each `vss` start and of each worker the service spawns. Python checks each file against its
# source, so a stale one is compiled afresh, never used.
bytecode: $(STAMP)
	@$(PY) -m compileall -q planner api >/dev/null

serve: bytecode
	$(VSS) serve --host $(HOST) --port $(PORT)

# the load tests run on their own, after the rest (their latency would not mean much beside it)
test: bytecode
	$(PY) -m pytest -n 2 --dist loadgroup -m "not load" $(PYTEST_ARGS)
	$(PY) -m pytest -p no:xdist -m load $(PYTEST_ARGS)

test-fast: bytecode
	$(PY) -m pytest -x -q -m "not slow" $(PYTEST_ARGS)

bench: bytecode
	$(PY) benchmarks/bench_statics.py
	$(PY) benchmarks/bench_compile.py
	$(PY) benchmarks/bench_workspace.py
	$(PY) benchmarks/bench_service.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info
	find planner api -name __pycache__ -prune -exec rm -rf {} +
