"""Bad configs through the real entry point: ``snakemake --dry-run --configfile bad.yaml``.

Every input of tests/fixtures/bad_configs.yaml must make Snakemake exit non-zero
before any job runs, print a message naming the key, and create no ``results/``.
All of them go through Snakemake's command line (``snakemake.cli.main``, what
the ``snakemake`` executable calls) in one Python process, which saves the
~2 s start-up per input; a few go through the ``snakemake`` executable itself.
"""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import REPO

BAD = yaml.safe_load((REPO / "tests" / "fixtures" / "bad_configs.yaml").read_text())
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
GOOD = {"timestep": {"steps_per_contact": 64}, "sweep_groups": [],
        "groups": [{"name": "g", "kappa": 1.0e4, "rho": 2500, "diameter": 0.001, "Pi": [0.0, 0.5]}]}

# Runs `snakemake <args>` for each entry of a JSON list in one process; prints exit code and output.
DRIVER = """
import contextlib, io, json, sys
from snakemake.cli import main
results = []
for args in json.load(open(sys.argv[1])):
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        try:
            main(args)
            code = 0
        except SystemExit as exit:
            code = exit.code
    results.append({"code": code, "output": out.getvalue()})
json.dump(results, sys.stdout)
"""


def dry_run_args(workdir, configfile):
    return ["--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--dry-run", "--cores", "1",
            "--configfile", str(configfile)]


def write_case(tmp_path, name, config):
    case = tmp_path / name
    case.mkdir()
    configfile = case / "config.yaml"
    configfile.write_text(yaml.safe_dump(config))
    return case / "run", configfile


@pytest.fixture(scope="module")
def cli_results(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("bad_configs")
    runs = [write_case(tmp, b["id"], b["config"]) for b in BAD] + [write_case(tmp, "good_control", GOOD)]
    argfile = tmp / "args.json"
    argfile.write_text(json.dumps([dry_run_args(w, c) for w, c in runs]))
    proc = subprocess.run([sys.executable, "-c", DRIVER, str(argfile)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    results = json.loads(proc.stdout)
    return {name: dict(r, workdir=w) for name, r, (w, _) in zip([b["id"] for b in BAD] + ["good_control"], results,
                                                                 runs)}


@pytest.mark.parametrize("bad", BAD, ids=[b["id"] for b in BAD])
def test_snakemake_refuses_before_any_job(cli_results, bad):
    result = cli_results[bad["id"]]
    assert result["code"] not in (0, None), result["output"][-2000:]
    assert "invalid config" in result["output"]
    assert re.search(bad["message"], result["output"]), result["output"][-2000:]
    assert not (result["workdir"] / "results").exists()
    assert "Job stats" not in result["output"]  # no DAG of jobs was built


def test_valid_control_passes(cli_results):
    # the same process accepts a good config afterwards: the refusals are not an artefact of the driver
    result = cli_results["good_control"]
    assert result["code"] == 0 and "simulate_batch" in result["output"], result["output"][-2000:]


@pytest.mark.parametrize("name", ["kappa_negative", "reversed_range", "liggghts_path_with_newline"])
def test_snakemake_executable_refuses(tmp_path, name):
    bad = next(b for b in BAD if b["id"] == name)
    workdir, configfile = write_case(tmp_path, name, bad["config"])
    proc = subprocess.run([str(SNAKEMAKE), *dry_run_args(workdir, configfile)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode != 0
    assert re.search(bad["message"], proc.stdout + proc.stderr), proc.stderr[-2000:]
    assert not (workdir / "results").exists()
