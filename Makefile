# Two commands do all the set-up on a fresh machine with python3 >= 3.11 and make:
#   make demo   -> create .venv, install pinned dependencies, run the main job (planar3 default)
#   make test   -> same environment, run the test suite
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test lint typecheck bench clean install

$(BIN)/python:
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "python3 >= 3.11 is required, found " + sys.version.split()[0])'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): $(BIN)/python pyproject.toml requirements.lock
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[dev]'
	@# bytecode of the editable sources, also where PYTHONDONTWRITEBYTECODE is set (a cold
	@# `tango plan` otherwise compiles ~80 modules, ~0.2 CPU s, on every run)
	$(BIN)/python -m compileall -q src
	@# the collision kernels compiled once (numba's cache, ~12 CPU s), not by the first query
	$(BIN)/python tools/warm_kernels.py
	@touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/tango demo

test: $(STAMP)
	OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 $(BIN)/python tools/run_tests.py

lint: $(STAMP)
	$(BIN)/ruff check src tests
	$(BIN)/mypy

bench: $(STAMP)
	$(BIN)/tango bench robots

clean:
	rm -rf $(VENV) build *.egg-info src/*.egg-info .pytest_cache .mypy_cache .ruff_cache
