# The README's two commands: `make reproduce` (main job on the embedded default) and
# `make test`. Both create the virtual environment on first use and are idempotent.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= 2
# One line per finished job on the console (the logger plugin in
# snakemake_logger_plugin_hrc_console/); Snakemake's full log stays in .snakemake/log/.
# scripts/run-pipeline makes a killed run resume without manual steps.
SNAKEMAKE := SNAKEMAKE_BIN=$(BIN)/snakemake scripts/run-pipeline --cores $(CORES) --logger hrc-console

.PHONY: reproduce test env lint dry-run ci-run check-reproducible check-browser check-slurm check-shapes jb-table bench bench-motion \
  bench-fits bench-sessions clean

$(STAMP): pyproject.toml requirements.lock
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --constraint requirements.lock --editable '.[dev,ann]' \
	  --config-settings editable_mode=compat  # the project root on sys.path: plugins are found
	touch $(STAMP)

env: $(STAMP)  ## create or update the virtual environment

reproduce: $(STAMP)  ## every table, the ledger and the report, on config/config.yaml
	$(SNAKEMAKE) --configfile config/config.yaml
	@$(BIN)/hrc-pipeline summary

test: $(STAMP)  ## the test suite, a file per worker on $(CORES) cores (pytest-xdist)
	$(BIN)/pytest -q -n $(CORES) --dist loadfile

lint: $(STAMP)
	$(BIN)/snakemake --lint

dry-run: $(STAMP)  ## the jobs a run would do now, and why
	$(BIN)/snakemake --cores $(CORES) --logger hrc-console -n --configfile config/config.yaml

ci-run: $(STAMP)  ## a real run on the small test config (an overlay of config/config.yaml)
	$(SNAKEMAKE) --configfile config/test.yaml

# The second run is SIGKILLed in the middle of a fit and resumed by the same command.
check-reproducible: $(STAMP)  ## the test config twice from scratch (one killed and resumed): manifests must be identical
	$(MAKE) --no-print-directory clean
	$(SNAKEMAKE) --configfile config/test.yaml
	cp reports/manifest.sha256 .manifest.first-run
	$(MAKE) --no-print-directory clean
	scripts/kill-and-resume $(SNAKEMAKE) --configfile config/test.yaml
	diff .manifest.first-run reports/manifest.sha256
	@echo "two runs from scratch, the second killed and resumed: identical manifests ($$(wc -l < reports/manifest.sha256) files)"
	rm -f .manifest.first-run

# Needs root and apt (a CI machine or a container): a one-node Slurm from Debian's packages
# (scripts/slurm-single-node), the test config run locally and then through Slurm with the
# executor plugin installed under the lock, the two manifests compared, Slurm stopped.
check-slurm: $(STAMP)  ## the test config locally and on a one-node Slurm: manifests must be identical (root)
	$(BIN)/python -m pip install --quiet --constraint requirements.lock --editable '.[dev,ann,slurm]' \
	  --config-settings editable_mode=compat
	scripts/slurm-single-node start
	$(MAKE) --no-print-directory clean
	start=$$(date +%s) && $(SNAKEMAKE) --configfile config/test.yaml && \
	  echo $$(( $$(date +%s) - start )) > .seconds.local
	cp reports/manifest.sha256 .manifest.local
	$(MAKE) --no-print-directory clean
	start=$$(date +%s) && { SNAKEMAKE_BIN=$(BIN)/snakemake scripts/run-pipeline --profile profiles/slurm-local \
	  --logger hrc-console --configfile config/test.yaml || { scripts/slurm-single-node stop; exit 1; }; } && \
	  echo $$(( $$(date +%s) - start )) > .seconds.slurm
	scripts/slurm-single-node stop
	diff .manifest.local reports/manifest.sha256
	@echo "the test config locally and through Slurm: identical manifests ($$(wc -l < reports/manifest.sha256) files);" \
	  "$$(cat .seconds.local) s locally, $$(cat .seconds.slurm) s through Slurm"
	rm -f .manifest.local .seconds.local .seconds.slurm

check-shapes: $(STAMP)  ## every HRC dataset shape (6-40 per experiment, car task or not, an experiment left out) to the report
	$(BIN)/python scripts/check_shapes.py --cores $(CORES)

jb-table: $(STAMP)  ## regenerate the Jarque-Bera critical values and their errors (about 50 minutes on two cores)
	OMP_NUM_THREADS=1 $(BIN)/python scripts/make_jb_table.py --jobs $(CORES)

bench: $(STAMP)  ## dnf_core field-steps per second against a plain COSIVINA port (about 1 minute)
	$(BIN)/python -m benchmarks.bench_field_steps

# COSIVINA and cosivina_python are not dependencies: give their checkouts (Octave runs the first)
bench-cosivina: $(STAMP)  ## dnf_core against COSIVINA under Octave and cosivina_python with numba
	$(BIN)/python -m benchmarks.bench_cosivina --cosivina "$(COSIVINA_DIR)" \
	  --cosivina-python "$(COSIVINA_PYTHON_DIR)"

bench-motion: $(STAMP)  ## time, memory and disk size of the full synthetic motion cohort
	$(BIN)/python -m benchmarks.bench_motion_cohort

bench-fits: $(STAMP)  ## scoring a population (policy, layer); the GA beside IPOP-CMA-ES at equal evaluations
	$(BIN)/python -m benchmarks.bench_policy_fit
	$(BIN)/python -m benchmarks.bench_optimisers

bench-sessions: $(STAMP)  ## closed-loop sessions batched against one at a time
	$(BIN)/python -m benchmarks.bench_sessions

# Debian's headless Chromium is installed when it is missing and make runs as root (CI,
# a container); otherwise the check says it was skipped and how to install it.
check-browser: $(STAMP)  ## reports/report.html in headless Chromium: errors, images, links, first screen
	@command -v chromium-headless-shell > /dev/null || command -v chromium > /dev/null || \
	  { [ "$$(id -u)" = 0 ] && command -v apt-get > /dev/null && \
	    { DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends chromium-headless-shell > /dev/null 2>&1 || \
	      { apt-get update -q > /dev/null 2>&1 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends chromium-headless-shell > /dev/null 2>&1; }; }; } || true
	$(BIN)/python -m pipeline check-browser reports/report.html --screenshot reports/first_screen.png

clean:  ## remove generated outputs (not the environment)
	rm -rf reports/tables reports/figures reports/comparison reports/ledger.csv reports/claims.csv reports/ledger.md \
	  reports/report.html reports/first_screen.png reports/manifest.sha256 results logs data/raw/synthetic data/raw/closed_loop data/raw/shapes
