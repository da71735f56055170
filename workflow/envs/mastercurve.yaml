# Software of every rule, for `snakemake --sdm conda`. The default route (README)
# installs the same with pip into .venv and LIGGGHTS from Debian.
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - numpy>=1.24
  - pandas>=2.0
  - matplotlib>=3.7
  - pip
  - pip:
      - -e ../..
