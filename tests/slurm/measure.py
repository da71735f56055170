"""Wall time and job count of one config: local ``--cores 2`` against the Slurm route.

Each run starts from an empty working directory.  The Slurm runs go through a
throwaway single-node cluster (`cluster.SlurmCluster`) with the committed profile
workflow/profiles/slurm and the flags of the Slurm test; the number of Slurm jobs
of a run is counted from slurmctld (its Snakemake run uuid is the job name).
Every run's results/cases.csv must be byte-identical to the first local run's.

Run it with the Slurm route's environment (``make slurm``), whose snakemake has the plugin::

    .venv-slurm/bin/python tests/slurm/measure.py --configfile config/config.yaml --repeats 3
    .venv-slurm/bin/python tests/slurm/measure.py --configfile config/paper.yaml --repeats 1 --init-seconds 2 40
"""
import argparse
import re
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import yaml

from cluster import SlurmCluster

REPO = Path(__file__).resolve().parents[2]
PROFILE = REPO / "workflow" / "profiles" / "slurm"
# accounting is off on the test cluster: status through squeue, no account
SLURM_ARGS = ["--slurm-status-command", "squeue", "--slurm-no-account"]


def run(workdir, configfile, args, env=None):
    """Run the workflow in ``workdir``; return (wall seconds, Snakemake jobs run)."""
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
           "--configfile", str(configfile), *args]
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr[-3000:]}")
    steps = re.findall(r"(\d+) of (\d+) steps \(100%\) done", proc.stderr)
    return seconds, int(steps[-1][1]) if steps else 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configfile", type=Path, default=REPO / "config" / "config.yaml")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--init-seconds", type=int, nargs="+", default=[2],
                        help="values of --slurm-init-seconds-before-status-checks (plugin default: 40)")
    args = parser.parse_args(argv)
    configfile = args.configfile.resolve()
    rows = []
    with tempfile.TemporaryDirectory(prefix="measure-") as tmp:
        tmp = Path(tmp)
        reference = None
        for i in range(args.repeats):
            workdir = tmp / f"local{i}"
            seconds, steps = run(workdir, configfile, ["--cores", "2"])
            reference = reference or (workdir / "results" / "cases.csv").read_bytes()
            rows.append(("local --cores 2", seconds, steps, 0))
            print(f"local: {seconds:.1f} s, {steps} Snakemake jobs", file=sys.stderr)
        partition = yaml.safe_load((PROFILE / "config.yaml").read_text())["default-resources"]["slurm_partition"]
        with SlurmCluster(partition) as cluster:
            for init in args.init_seconds:
                for i in range(args.repeats):
                    workdir = tmp / f"slurm{init}_{i}"
                    before = Counter(job["name"] for job in cluster.jobs())
                    seconds, steps = run(workdir, configfile, ["--executor", "slurm", "--workflow-profile",
                                                               str(PROFILE), *SLURM_ARGS,
                                                               "--slurm-init-seconds-before-status-checks",
                                                               str(init)], env=cluster.env)
                    new = Counter(job["name"] for job in cluster.jobs()) - before
                    assert len(new) == 1, new  # one run uuid
                    if (workdir / "results" / "cases.csv").read_bytes() != reference:
                        raise RuntimeError(f"{workdir}: cases.csv differs from the local run")
                    label = f"slurm, first status check after {init} s"
                    rows.append((label, seconds, steps, sum(new.values())))
                    print(f"{label}: {seconds:.1f} s, {steps} Snakemake jobs, {sum(new.values())} Slurm jobs",
                          file=sys.stderr)
    print(f"\n{configfile.relative_to(REPO)}, {args.repeats} runs each (cases.csv identical in all)\n")
    print("| route | wall s (min) | wall s (all) | Snakemake jobs | Slurm jobs |")
    print("| --- | --- | --- | --- | --- |")
    for label in dict.fromkeys(row[0] for row in rows):
        mine = [row for row in rows if row[0] == label]
        times = ", ".join(f"{row[1]:.1f}" for row in mine)
        print(f"| {label} | {min(row[1] for row in mine):.1f} | {times} | {mine[0][2]} | {mine[0][3]} |")


if __name__ == "__main__":
    main()
