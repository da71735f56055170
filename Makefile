# Two commands (README):  make run   - install what is missing, run the default config
#                         make test  - install what is missing, run the tests
# make regression (in make test): the coefficient regression against tests/golden/ (docs/regression.md)
# CI (.ci/run) also runs `make slurm`: Debian's munge and slurm-wlm for the Slurm test.
VENV ?= .venv
PYTHON ?= python3
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)
SNAKEMAKE = $(VENV)/bin/snakemake

.PHONY: install liggghts slurm run test lint paper bench precision regression regression-update clean

install: liggghts $(VENV)/.installed

liggghts:
	@command -v liggghts >/dev/null 2>&1 || { $(SUDO) apt-get update && $(SUDO) apt-get install -y liggghts; }

# The Slurm test (tests/e2e/test_slurm.py) starts its own throwaway cluster from these
# packages; without them it is skipped.  Daemons live in /usr/sbin.
SLURM_BINARIES = munged slurmctld slurmd sbatch squeue
slurm:
	@missing=0; for b in $(SLURM_BINARIES); do PATH="$$PATH:/usr/sbin" command -v $$b >/dev/null 2>&1 || missing=1; done; \
	if [ $$missing -eq 1 ]; then $(SUDO) apt-get update && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y munge slurm-wlm; fi

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[test]'
	touch $@

run: install
	$(SNAKEMAKE) --cores 2

paper: install
	$(SNAKEMAKE) --cores 2 --configfile config/paper.yaml

test: install
	$(VENV)/bin/python -m pytest -q -rs
	$(SNAKEMAKE) --lint
	$(SNAKEMAKE) --cores 2 regression

bench: install
	$(VENV)/bin/python -m mastercurve.studies.bench --out results/bench.json

precision: install
	$(SNAKEMAKE) --cores 2 precision

regression: install
	$(SNAKEMAKE) --cores 2 regression

regression-update: install
	$(SNAKEMAKE) --cores 2 regression_update

clean:
	rm -rf results/* .snakemake
