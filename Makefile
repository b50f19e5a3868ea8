# Set-up and the two main jobs. `make repro` and `make test` work from a clean clone:
# each creates .venv from requirements.lock (the exact versions the tests passed with).
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# Stage commands (`repro ...` in dvc.yaml) must find the project's console script.
export PATH := $(CURDIR)/$(BIN):$(PATH)
export OMP_NUM_THREADS := 1
# No DVC usage report per dvc command (.dvc/config has core.analytics false too; a
# scratch repository of the tests has no config): each one costs CPU, and the tests run hundreds.
export DVC_NO_ANALYTICS := 1

SMOKE_DIR ?= /tmp/snake-trex-smoke

CALIBRATION_SMOKE_DIR ?= /tmp/snake-trex-calibration-smoke

.PHONY: repro smoke calibrate calibrate-smoke cross-task study study-table store-save store-restore \
	test lint lock bench clean-venv

$(STAMP): requirements.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/pip install --quiet --disable-pip-version-check --no-deps -e .
	touch $(STAMP)

## Regenerate every table at paper scale (params.yaml), two stages at a time, then
## check with a serial `dvc repro` that nothing is left to do; then the README's
## generated sentences from the pages (`repro readme-results`).
repro: $(STAMP)
	$(BIN)/repro run-pipeline --jobs 2
	$(BIN)/dvc repro
	$(BIN)/repro readme-results

## The same DAG with tiny budgets (params/smoke.yaml), in a scratch copy of the repository.
## Fails when a stage fails; the comparison's verdicts on tiny budgets are only reported.
smoke: $(STAMP)
	rm -rf $(SMOKE_DIR) && mkdir -p $(SMOKE_DIR)
	git ls-files -co --exclude-standard | grep -v -e '^dvc.lock$$' -e '^repro/' -e '^calibration/' -e '^$(STORE)/' \
		| tar -cf - -T - | tar -xf - -C $(SMOKE_DIR)
	cd $(SMOKE_DIR) && git init -q && repro params --overlay params/smoke.yaml --out params.yaml \
		&& repro run-pipeline --jobs 2 && dvc repro && repro compare-tables --format markdown --no-fail

## The calibration pipeline (docs/calibration.md): the chain on HalfCheetah-v5, Hopper-v5 and
## Swimmer-v5, T-REX's recipe beside the thesis' set-up, two stages at a time; not part of
## `make repro`. STAGE='*_swimmer*' runs one task (the stages matching it and their upstream).
## Then the README's generated sentences, whose Swimmer block reads the calibration's summary.
calibrate: $(STAMP)
	$(BIN)/repro run-pipeline --jobs 2 --root calibration --timing results/timing.json \
		--logs results/logs $(if $(STAGE),--stage '$(STAGE)')
	cd calibration && $(CURDIR)/$(BIN)/dvc repro $(if $(STAGE),--glob '$(STAGE)')
	$(BIN)/repro readme-results

## The calibration pipeline with tiny budgets (calibration/params/smoke.yaml) in a scratch copy.
calibrate-smoke: $(STAMP)
	rm -rf $(CALIBRATION_SMOKE_DIR) && mkdir -p $(CALIBRATION_SMOKE_DIR)
	git ls-files -co --exclude-standard | grep -v -e '^calibration/dvc.lock$$' -e '^$(STORE)/' \
		-e '^calibration/results/' | tar -cf - -T - | tar -xf - -C $(CALIBRATION_SMOKE_DIR)
	cd $(CALIBRATION_SMOKE_DIR) && git init -q && for f in calibration/params/*_*.yaml; do \
		repro params --base $$f --overlay calibration/params/smoke.yaml --out $$f || exit 2; done \
		&& repro run-pipeline --jobs 2 --root calibration --timing results/timing.json \
		--logs results/logs && cd calibration && dvc repro

## Does ranking quality predict RL success? across HalfCheetah-v5, Hopper-v5, Swimmer-v5 and
## the snake (docs/calibration.md): the cross-task pipeline's one stage, cross_task/dvc.yaml.
## It reads outs of both pipelines, so DVC first runs whatever of them is stale, one stage at
## a time (`make repro` and `make calibrate` first run them two at a time).
cross-task: $(STAMP)
	cd cross_task && $(CURDIR)/$(BIN)/dvc repro

## A study (docs/rl.md "Study 2", "Study 3"; docs/calibration.md "Study 4"): queue each
## declared variant of studies/$(STUDY)/study.yaml as a DVC experiment, run the variants'
## stages on both cores into DVC's run-cache (`repro study-prewarm`, in the foreground:
## hours at paper scale; Ctrl-C stops it, the same repro command resumes), then one queue
## worker records the experiments from the run-cache (`dvc queue status`, `dvc exp show`;
## more workers fail experiments, treeverse/dvc#10673). STUDY=paper_scale (study 2,
## default), remedies (study 3), swimmer (study 4) or swimmer_on_snake (study 5, which
## takes VARIANTS='observation ...': the variants study 4 carried). Commit first: the queue
## runs the checkout's code, so do not edit src/ while it runs (or queue from a clone).
STUDY ?= paper_scale
study: $(STAMP)
	$(BIN)/python studies/$(STUDY)/queue_variants.py $(VARIANTS)
	$(BIN)/repro study-prewarm --study studies/$(STUDY)/study.yaml $(VARIANTS)
	$(BIN)/dvc queue start --jobs 1

## The study table from the finished experiments (every declared variant, the losers and
## the not-yet-run included) into studies/$(STUDY)/results/; a variant this clone has no
## result for is carried from the committed table (column carried_from), if it has one.
## Then the README's generated sentences (its Swimmer block reads studies 4 and 5's tables).
STUDY_SHOW := $(or $(TMPDIR),/tmp)/snake-trex-exp-show.json
STUDY_RESULTS = studies/$(STUDY)/results
study-table: $(STAMP)
	$(BIN)/dvc exp show --json > $(STUDY_SHOW)
	$(BIN)/repro study-table --study studies/$(STUDY)/study.yaml --exp-json $(STUDY_SHOW) \
		--out-dir $(STUDY_RESULTS) \
		$(if $(wildcard $(STUDY_RESULTS)/experiments.json),--previous $(STUDY_RESULTS))
	$(BIN)/repro readme-results

## Finished stages kept in git, for a re-run longer than a machine lives (docs/pipeline.md,
## "Finished stages kept in the repository"). After a run, `make store-save` copies the
## objects and run-cache entries of the DVC cache outside the checkout (DVC_CACHE) into
## dvc-store/, to commit; on a new machine, `make store-restore` fills DVC_CACHE from
## dvc-store/ and points this clone at it, and `repro run-pipeline` then restores every
## finished stage from the run-cache instead of running it.
DVC_CACHE ?= $(abspath $(CURDIR)/../dvc-cache)
STORE := dvc-store
DVC ?= $(BIN)/dvc
# non-empty when directory $(1) holds a DVC cache's files/ and runs/ (the store is one too)
is_cache = $(and $(wildcard $(1)/files/.),$(wildcard $(1)/runs/.))
store-save:
	$(if $(call is_cache,$(DVC_CACHE)),,\
	  $(error store-save: DVC_CACHE=$(DVC_CACHE) is not a DVC cache with finished stages \
	  (no files/ and runs/ in it); name the cache with DVC_CACHE=<dir>))
	mkdir -p $(STORE)
	cp -Rn $(DVC_CACHE)/files $(DVC_CACHE)/runs $(STORE)/
	chmod -R u+w $(STORE)

store-restore:
	$(if $(call is_cache,$(STORE)),,\
	  $(error store-restore: $(STORE)/ holds no finished stages (no files/ and runs/ in it)))
	mkdir -p $(DVC_CACHE)
	cp -Rn $(STORE)/files $(STORE)/runs $(DVC_CACHE)/
	$(DVC) cache dir --local $(DVC_CACHE)

## Run the whole test suite (lint included) on both cores: pytest-xdist, each integration
## pipeline's tests kept on one worker (--dist loadgroup), the 15 slowest tests printed.
test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/pytest -n 2 --dist loadgroup --durations=15

lint: $(STAMP)
	$(BIN)/ruff check . && $(BIN)/ruff format --check .

## Re-pin requirements.lock to what is installed in .venv (after the tests pass).
lock:
	$(BIN)/pip freeze --exclude-editable --disable-pip-version-check | sort -f > requirements.lock

bench: $(STAMP)
	$(BIN)/python benchmarks/env_speed.py

clean-venv:
	rm -rf $(VENV)
