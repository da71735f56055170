"""End to end: `make report`'s two commands build results/report.html with every figure inside.

In a scratch working directory (the pipeline on tests/e2e/tiny.yaml; the studies on
their own configs: the work-precision study on the paper grid's definition and the
Hertz study on a copy of config/hertz.yaml), `snakemake --cores 2 figures`, then
`snakemake --report results/report.html figures`.  Every PNG the run wrote, the
Hertz study's included (one DAG, no nested run), must be embedded in the report whole (its bytes, base64, as Snakemake
embeds them), and the figures named in README are among them.  About 2 minutes on
2 cores: the studies run for real.
"""

import base64
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO

TINY = Path(__file__).with_name("tiny.yaml")
# The figures of the pipeline (rule all) and of the studies (precision, hertz).
FIGURES = {"master_curve.png", "sweeps.png", "parity.png", "work_precision.png", "master_curve_hertz.png"}

pytestmark = pytest.mark.liggghts


def snakemake(workdir, *args):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--configfile", str(TINY),
           *args]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-4000:]
    return proc


@pytest.fixture(scope="module")
def report(tmp_path_factory, liggghts):
    work = tmp_path_factory.mktemp("report")
    (work / "config").mkdir()
    shutil.copy(REPO / "config" / "hertz.yaml", work / "config" / "hertz.yaml")
    snakemake(work, "--cores", "2", "figures")
    snakemake(work, "--report", "results/report.html", "figures")
    return work


def test_every_figure_is_in_the_report(report):
    html = (report / "results" / "report.html").read_text()
    figures = sorted((report / "results").rglob("*.png"))
    assert FIGURES <= {f.name for f in figures}
    missing = [str(f.relative_to(report)) for f in figures if base64.b64encode(f.read_bytes()).decode() not in html]
    assert not missing, f"figures not embedded in results/report.html: {missing}"


def test_every_figure_has_its_caption(report):
    html = (report / "results" / "report.html").read_text()
    # one phrase of each caption in workflow/report/, as rendered
    for phrase in ("paper Fig. 2", "paper Fig. 3", "Fig. 1", "its own loop time", "a Pi group of their own"):
        assert phrase in html, phrase
