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

.PHONY: all venv serve test test-fast bench clean

all: test

$(STAMP): pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[service,test]"
	@touch $(STAMP)

venv: $(STAMP)

serve: $(STAMP)
	$(VSS) serve --host $(HOST) --port $(PORT)

# the load tests run on their own, after the rest (their latency would not mean much beside it)
test: $(STAMP)
	$(PY) -m pytest -n 2 --dist loadgroup -m "not load" $(PYTEST_ARGS)
	$(PY) -m pytest -p no:xdist -m load $(PYTEST_ARGS)

test-fast: $(STAMP)
	$(PY) -m pytest -x -q -m "not slow" $(PYTEST_ARGS)

bench: $(STAMP)
	$(PY) benchmarks/bench_statics.py
	$(PY) benchmarks/bench_compile.py
	$(PY) benchmarks/bench_workspace.py
	$(PY) benchmarks/bench_service.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info
