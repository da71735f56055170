"""Benchmark: our pipeline on the paper grid against the paper's method and against the floor.

``python -m mastercurve.studies.bench`` (``make bench``) measures, in one run on one machine:

1. the pipeline on ``config/paper.yaml`` (``snakemake --cores 2``): wall, CPU
   and peak memory, and where the CPU time went;
2. the paper's method: one LIGGGHTS process per case, the whole 1 m drop and
   rebound at dt = 1e-8 s, on a random sample of the grid, projected to the
   grid from its measured time per time step and per process start;
3. one LIGGGHTS process per case with our short scene (what batching buys);
4. the NumPy replica of LIGGGHTS' scheme and the exact closed form over the grid;
5. LIGGGHTS' stepping floor: seconds per sphere-step in one large segment,
   and what the grid's sphere-steps would cost at that floor on 2 cores.

Timing: one warm-up, then the minimum of ``--repeats`` runs (a run of the
paper's method is measured once, on its first ``PAPER_METHOD_STEPS`` steps).
Writes ``results/bench.json`` and prints the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from ..pipeline.config import coerce_numbers
from ..io.batch import loop_seconds, simulate_batch
from ..io.files import write_text
from ..io.runner import liggghts_version, resolve_binary
from ..physics.integrator import liggghts_verlet
from ..physics.linear import exact_rebound
from ..pipeline.plan import plan_cases

REPO = Path(__file__).resolve().parents[1]
PAPER_CONFIG = REPO / "config" / "paper.yaml"
PAPER_DT_S = 1e-8
PAPER_METHOD_SAMPLE = 4  # cases run the paper's way
PAPER_METHOD_STEPS = 2_000_000  # steps measured per sampled case (of about 9e7 for a whole drop)
ONE_PROCESS_SAMPLE = 16  # cases run one LIGGGHTS process each with our scene
FLOOR_SPHERES = 512
FLOOR_STEPS = 20_000
SEED = 20080101


def _children_rusage():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime, r.ru_maxrss


def _grid_config():
    with open(PAPER_CONFIG) as f:
        return coerce_numbers(yaml.safe_load(f))


def pipeline(workdir, repeats, log):
    """Wall, CPU and peak RSS of ``snakemake --cores 2`` on the paper config, from an empty directory."""
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--cores", "2", "--snakefile", str(REPO / "Snakefile"), "--configfile", str(PAPER_CONFIG),
           "--quiet", "all"]
    subprocess.run(cmd + ["--directory", str(workdir / "warmup"), "--dry-run"], check=True, capture_output=True)
    best = None
    for k in range(repeats):
        run_dir = workdir / f"pipeline{k}"
        shutil.rmtree(run_dir, ignore_errors=True)
        cpu0, _ = _children_rusage()
        start = time.perf_counter()
        subprocess.run(cmd + ["--directory", str(run_dir)], check=True, capture_output=True)
        wall = time.perf_counter() - start
        cpu1, maxrss_kb = _children_rusage()
        print(f"pipeline run {k}: {wall:.1f} s wall, {cpu1 - cpu0:.1f} s CPU", file=log, flush=True)
        if best is None or wall < best["wall_s"]:
            best = {"wall_s": wall, "cpu_s": cpu1 - cpu0, "peak_rss_mb_largest_process": maxrss_kb / 1024.0,
                    "dir": run_dir}
    best.update(_breakdown(best.pop("dir")))
    return best


def _breakdown(run_dir):
    """Where the pipeline's CPU time went, from its logs (seconds, summed over jobs)."""
    results = run_dir / "results"
    cases = int(sum(1 for _ in open(results / "cases.csv")) - 1)
    batch_logs = sorted((results / "logs" / "simulate_batch").glob("*.log"))
    render = liggghts = stepping = parse = 0.0
    for path in batch_logs:
        for line in open(path):
            if " done in " in line:
                parts = line.replace("(", " ").replace(",", " ").split()
                render += float(parts[parts.index("render") + 1])
                liggghts += float(parts[parts.index("LIGGGHTS") + 1])
                stepping += float(parts[parts.index("stepping") + 1])
                parse += float(parts[parts.index("parse") + 1])
    references = float(open(results / "logs" / "references.log").read().split(" in ")[1].split(" s")[0])
    plan = plan_cases(_grid_config())
    return {"cases": cases, "batches": len(batch_logs), "sphere_steps": int(plan["n_steps"].sum()),
            "breakdown_s": {"render_decks": render, "liggghts_process": liggghts, "liggghts_stepping": stepping,
                            "liggghts_startup_setup_and_dump": liggghts - stepping, "parse_dumps": parse,
                            "references_numpy_and_exact": references}}


def liggghts_startup(workdir, repeats):
    """Seconds to start LIGGGHTS and run a one-sphere deck for 0 steps (minimum of repeats)."""
    plan = plan_cases({"groups": [{"name": "s", "kappa": 1e4, "rho": 2500.0, "diameter": 1e-3, "Pi": 0.1}],
                       "min_batches": 1}).assign(n_steps=0)
    best = np.inf
    for k in range(repeats + 1):
        start = time.perf_counter()
        simulate_batch(plan, workdir / "startup")
        if k:  # the first run is the warm-up
            best = min(best, time.perf_counter() - start)
    return best


def paper_method(workdir, startup_s, log):
    """The paper's way (one process per case, whole drop at 1e-8 s), projected to the grid."""
    grid = dict(_grid_config(), timestep={"dt_s": PAPER_DT_S}, dt_bin_ratio=1.0)
    grid["groups"] = [dict(g, full_drop=True) for g in grid["groups"]]
    plan = plan_cases(grid)
    full = plan[plan["scene"] == "full_drop"].reset_index(drop=True)
    rng = np.random.default_rng(SEED)
    sample = full.iloc[rng.choice(len(full), PAPER_METHOD_SAMPLE, replace=False)]
    per_step = []
    for k in range(len(sample)):
        case = sample.iloc[[k]]
        case = case.assign(sphere=1, n_steps=min(int(case["n_steps"].iloc[0]), PAPER_METHOD_STEPS))
        start = time.perf_counter()
        simulate_batch(case, workdir / f"paper{k}")
        wall = time.perf_counter() - start
        per_step.append((wall - startup_s) / int(case["n_steps"].iloc[0]))
        print(f"paper's method, case {k}: {wall:.2f} s for {int(case['n_steps'].iloc[0])} steps", file=log, flush=True)
    seconds_per_step = float(np.median(per_step))
    total_steps = int(full["n_steps"].sum())
    return {"sample": PAPER_METHOD_SAMPLE, "steps_measured_per_case": PAPER_METHOD_STEPS,
            "seconds_per_step": seconds_per_step, "steps_per_case_mean": total_steps / len(full),
            "projected_grid_s": total_steps * seconds_per_step + len(full) * startup_s, "cases": len(full)}


def one_process_per_case(workdir, log):
    """Our short scene, but one LIGGGHTS process per case, projected to the grid."""
    plan = plan_cases(_grid_config())
    rng = np.random.default_rng(SEED + 1)
    sample = plan.iloc[rng.choice(len(plan), ONE_PROCESS_SAMPLE, replace=False)]
    walls = []
    for k in range(len(sample)):
        case = sample.iloc[[k]].assign(sphere=1)
        start = time.perf_counter()
        simulate_batch(case, workdir / f"one{k}")
        walls.append(time.perf_counter() - start)
    mean = float(np.mean(walls))
    print(f"one process per case: {mean:.3f} s per case (mean of {len(walls)})", file=log, flush=True)
    return {"sample": ONE_PROCESS_SAMPLE, "seconds_per_case_mean": mean, "projected_grid_s": mean * len(plan),
            "projected_grid_s_on_2_cores": mean * len(plan) / 2.0, "cases": len(plan)}


def references(repeats):
    """The NumPy replica and the exact closed form over the whole grid (minimum of repeats after a warm-up)."""
    plan = plan_cases(_grid_config())
    args = [plan[c].to_numpy() for c in ("mass", "radius", "kappa", "eta", "z0", "vz0", "dt", "n_steps")]

    def replica(rows=slice(None)):
        return liggghts_verlet(*(a[rows] for a in args))

    def exact(rows=slice(None)):
        return exact_rebound(plan["mass"].to_numpy()[rows], plan["kappa"].to_numpy()[rows],
                             plan["eta"].to_numpy()[rows], plan["impact_speed"].to_numpy()[rows])
    out = {}
    for name, fn in (("numpy_replica", replica), ("exact_closed_form", exact)):
        fn(slice(0, 16))
        best = np.inf
        for _ in range(repeats):
            start = time.perf_counter()
            fn()
            best = min(best, time.perf_counter() - start)
        out[name] = {"grid_s": best, "cases": len(plan)}
    return out


def stepping_floor(workdir, repeats):
    """Seconds per sphere-step of LIGGGHTS' own loop in one segment of ``FLOOR_SPHERES`` spheres."""
    plan = plan_cases({"groups": [{"name": "floor", "kappa": 1e4, "rho": 2500.0, "diameter": 1e-3,
                                   "Pi": {"start": 0.0, "stop": 0.5, "num": FLOOR_SPHERES}}], "min_batches": 1})
    plan = plan.assign(segment=0, sphere=np.arange(1, len(plan) + 1), n_steps=FLOOR_STEPS, batch=0)
    best = np.inf
    for k in range(repeats + 1):
        simulate_batch(plan, workdir / "floor")
        if k:
            best = min(best, loop_seconds(workdir / "floor" / "liggghts.log"))
    return best / (FLOOR_SPHERES * FLOOR_STEPS)


def run(out, repeats=2, log=sys.stdout):
    """Run every measurement and write ``out`` (JSON); return the record."""
    workdir = Path(tempfile.mkdtemp(prefix="mastercurve-bench-"))
    try:
        startup = liggghts_startup(workdir, repeats)
        print(f"LIGGGHTS start-up: {startup:.3f} s", file=log, flush=True)
        floor = stepping_floor(workdir, repeats)
        print(f"stepping floor: {floor * 1e9:.1f} ns per sphere-step", file=log, flush=True)
        refs = references(repeats)
        pipe = pipeline(workdir, repeats, log)
        paper = paper_method(workdir, startup, log)
        single = one_process_per_case(workdir, log)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    floor_grid = pipe["sphere_steps"] * floor
    record = {
        "machine": {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
                    "cpus": os.cpu_count(), "liggghts": liggghts_version(resolve_binary())},
        "timing": f"one warm-up, then the minimum of {repeats} runs; the paper's method: median over "
                  f"{PAPER_METHOD_SAMPLE} cases of the time per step on their first {PAPER_METHOD_STEPS} steps",
        "liggghts_startup_s": startup,
        "pipeline": pipe,
        "paper_method": paper,
        "one_process_per_case": single,
        "references": refs,
        "stepping_floor": {"seconds_per_sphere_step": floor, "grid_sphere_steps": pipe["sphere_steps"],
                           "grid_at_floor_s": floor_grid, "grid_at_floor_s_on_2_cores": floor_grid / 2.0},
        "ratios": {
            "paper_method_over_pipeline": paper["projected_grid_s"] / pipe["wall_s"],
            "one_process_per_case_over_pipeline": single["projected_grid_s_on_2_cores"] / pipe["wall_s"],
            "pipeline_over_floor_on_2_cores": pipe["wall_s"] / (floor_grid / 2.0),
            "pipeline_stepping_over_floor": pipe["breakdown_s"]["liggghts_stepping"] / floor_grid,
        },
    }
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    write_text(json.dumps(record, indent=2, sort_keys=True) + "\n", out)
    return record


def report(record):
    """Short human-readable table of a bench record."""
    p, r = record["pipeline"], record["ratios"]
    lines = [
        f"paper grid ({p['cases']} cases, {p['batches']} LIGGGHTS processes): {p['wall_s']:.1f} s wall, "
        f"{p['cpu_s']:.1f} s CPU, peak RSS {p['peak_rss_mb_largest_process']:.0f} MB (largest process)",
        f"paper's method projected: {record['paper_method']['projected_grid_s'] / 3600:.1f} CPU-hours "
        f"= {r['paper_method_over_pipeline']:.0f} x our wall time",
        f"one process per case (2 cores): {record['one_process_per_case']['projected_grid_s_on_2_cores']:.0f} s "
        f"= {r['one_process_per_case_over_pipeline']:.1f} x our wall time",
        f"stepping floor: {record['stepping_floor']['seconds_per_sphere_step'] * 1e9:.1f} ns/sphere-step; "
        f"grid at the floor on 2 cores {record['stepping_floor']['grid_at_floor_s_on_2_cores']:.1f} s; "
        f"pipeline = {r['pipeline_over_floor_on_2_cores']:.1f} x floor (its stepping: "
        f"{r['pipeline_stepping_over_floor']:.2f} x floor)",
        f"NumPy replica over the grid: {record['references']['numpy_replica']['grid_s']:.2f} s; exact closed form: "
        f"{record['references']['exact_closed_form']['grid_s']:.3f} s",
    ]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/bench.json")
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args(argv)
    print(report(run(args.out, args.repeats)))


if __name__ == "__main__":
    main()
