# Two commands (README):  make run   - install what is missing, run the default config
#                         make test  - install what is missing, run the tests
# make regression (in make test): the coefficient regression against tests/golden/ (docs/regression.md)
VENV ?= .venv
PYTHON ?= python3
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)
SNAKEMAKE = $(VENV)/bin/snakemake

.PHONY: install liggghts run test lint paper bench precision regression regression-update clean

install: liggghts $(VENV)/.installed

liggghts:
	@command -v liggghts >/dev/null 2>&1 || { $(SUDO) apt-get update && $(SUDO) apt-get install -y liggghts; }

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
	$(VENV)/bin/python -m pytest -q
	$(SNAKEMAKE) --lint
	$(SNAKEMAKE) --cores 2 regression

bench: install
	$(VENV)/bin/python -m mastercurve.bench --out results/bench.json

precision: install
	$(SNAKEMAKE) --cores 2 precision

regression: install
	$(SNAKEMAKE) --cores 2 regression

regression-update: install
	$(SNAKEMAKE) --cores 2 regression_update

clean:
	rm -rf results/* .snakemake
