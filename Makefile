# Two commands (README):  make run   - install what is missing, run the default config
#                         make test  - install what is missing, run the tests
# make regression (in make test): the coefficient regression against tests/golden/ (docs/regression.md)
# CI (.ci/run) also runs `make slurm`: Debian's munge and slurm-wlm, and .venv-slurm, for the Slurm test.
VENV ?= .venv
# The Slurm route's own environment (docs/cluster.md): the Slurm executor plugin stays out of
# $(VENV), because it calls `scontrol` when Snakemake imports it and that waits about 9 s
# wherever Slurm's client is installed and no controller answers.
SLURM_VENV ?= .venv-slurm
PYTHON ?= python3
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)
SNAKEMAKE = $(VENV)/bin/snakemake

.PHONY: install liggghts slurm slurm-packages run test lint paper bench bench-check precision regression regression-update report clean

install: liggghts $(VENV)/.installed

# liggghts-doc: its tutorial decks (cohesion/in.cohesion) are decks check is tested on (tests/e2e/test_check_cohesion.py)
LIGGGHTS_TUTORIAL = /usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public/cohesion/in.cohesion
liggghts:
	@command -v liggghts >/dev/null 2>&1 || { $(SUDO) apt-get update && $(SUDO) apt-get install -y liggghts; }
	@[ -f $(LIGGGHTS_TUTORIAL) ] || { $(SUDO) apt-get update && $(SUDO) apt-get install -y liggghts-doc; }

# make slurm: what the Slurm route and its test need.  The Slurm test (tests/e2e/test_slurm.py)
# starts its own throwaway cluster from these packages and runs $(SLURM_VENV)/bin/snakemake;
# without them it is skipped.  Daemons live in /usr/sbin.
SLURM_BINARIES = munged slurmctld slurmd sbatch squeue
slurm: slurm-packages $(SLURM_VENV)/.installed

slurm-packages:
	@missing=0; for b in $(SLURM_BINARIES); do PATH="$$PATH:/usr/sbin" command -v $$b >/dev/null 2>&1 || missing=1; done; \
	if [ $$missing -eq 1 ]; then $(SUDO) apt-get update && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y munge slurm-wlm; fi

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
# (a .venv built before the Slurm route had its own environment still holds the plugin)
	$(VENV)/bin/pip install --quiet -e '.[test]'
	$(VENV)/bin/pip uninstall --quiet --yes snakemake-executor-plugin-slurm snakemake-executor-plugin-slurm-jobstep
	touch $@

$(SLURM_VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(SLURM_VENV)
	$(SLURM_VENV)/bin/pip install --quiet --upgrade pip
	$(SLURM_VENV)/bin/pip install --quiet -e '.[slurm]'
	touch $@

run: install
	$(SNAKEMAKE) --cores 2

paper: install
	$(SNAKEMAKE) --cores 2 --configfile config/paper.yaml

# snakefmt: the Snakemake community's formatter (fix with `.venv/bin/snakefmt Snakefile workflow/`)
test: install
	$(VENV)/bin/python -m pytest -q -rs
	$(SNAKEMAKE) --lint
	$(VENV)/bin/snakefmt --check Snakefile workflow/
	$(SNAKEMAKE) --cores 2 regression

bench: install
	$(VENV)/bin/python -m mastercurve.studies.bench --out results/bench.json

# what `mastercurve check` costs beside LIGGGHTS, per test deck (docs/check.md#what-a-check-costs)
bench-check: install
	$(VENV)/bin/python scripts/check_speed.py

precision: install
	$(SNAKEMAKE) --cores 2 precision

regression: install
	$(SNAKEMAKE) --cores 2 regression

# every figure of the pipeline and the studies (rule figures: all, precision, hertz), then the report
report: install
	$(SNAKEMAKE) --cores 2 figures
	$(SNAKEMAKE) --report results/report.html figures

regression-update: install
	$(SNAKEMAKE) --cores 2 regression_update

clean:
	rm -rf results/* .snakemake
