# Set-up and the two main jobs. `make repro` and `make test` work from a clean clone:
# each creates .venv from requirements.lock (the exact versions the tests passed with).
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: repro smoke test lint lock bench clean-venv

$(STAMP): requirements.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/pip install --quiet --disable-pip-version-check --no-deps -e .
	touch $(STAMP)

## Regenerate every table at paper scale (params.yaml).
repro: $(STAMP)
	$(BIN)/dvc repro

## Run the whole test suite (lint included).
test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/pytest

lint: $(STAMP)
	$(BIN)/ruff check . && $(BIN)/ruff format --check .

## Re-pin requirements.lock to what is installed in .venv (after the tests pass).
lock:
	$(BIN)/pip freeze --exclude-editable --disable-pip-version-check | sort -f > requirements.lock

bench: $(STAMP)
	$(BIN)/python benchmarks/env_speed.py

clean-venv:
	rm -rf $(VENV)
