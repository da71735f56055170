"""Benchmark: our pipeline on the paper grid against the paper's method and against the floor.

``python -m mastercurve.studies.bench`` (``make bench``) measures, in one run on one machine:

1. the pipeline on ``config/paper.yaml`` (``snakemake --cores 2``): wall, CPU
   and peak memory, and where the CPU time went;
2. the paper's method: one LIGGGHTS process per case, the whole 1 m drop and
   rebound at dt = 1e-8 s, on a random sample of the grid, projected to the
   grid from its measured time per time step and per process start;
3. one LIGGGHTS process per case with our short scene (what batching buys);
4. the NumPy replica of LIGGGHTS' scheme and the exact closed form over the grid;
5. LIGGGHTS' stepping floor: seconds per sphere-step in one segment (the fastest
   of four sizes, measured before and after the pipeline's runs: the machine is
   shared), and what the grid's sphere-steps would cost at that floor on 2 cores;
6. where the pipeline's wall time goes (``wall_breakdown``): Snakemake's start-up,
   parse and DAG with the plan computed at parse time (``snakemake -n``), the plan
   alone, the Python start-up of one script job (the LIGGGHTS batches; the plan, the
   references and the tail run inside Snakemake's process), and the run's timeline from
   its output files' modification times (plan written, batches and references done, tail);
7. scaling: the grid at 1x, 2x and 4x its cases (``SCALES``: the grid's Pi values
   multiplied), wall time and peak memory of each run.

Timing: one warm-up, then the minimum of ``--repeats`` runs (a run of the
paper's method is measured once, on its first ``PAPER_METHOD_STEPS`` steps).
Writes ``results/bench.json`` and prints the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from ..models import COMPANION_SCENES
from ..pipeline.config import coerce_numbers
from ..io.batch import loop_seconds, simulate_batch
from ..io.files import write_text
from ..io.runner import liggghts_version, resolve_binary
from ..physics.integrator import liggghts_verlet
from ..physics.linear import exact_rebound
from ..physics.paper import PAPER_DT_S
from ..pipeline.plan import plan_cases

# The repository whose pipeline is measured (Snakefile, config/, workflow/): the checkout of an editable
# install (make bench).  An installed wheel has no repository around it: main() says so.
REPO = Path(__file__).resolve().parents[2]
PAPER_CONFIG = REPO / "config" / "paper.yaml"
PAPER_METHOD_SAMPLE = 4  # cases run the paper's way
PAPER_METHOD_STEPS = 2_000_000  # steps measured per sampled case (of about 9e7 for a whole drop)
ONE_PROCESS_SAMPLE = 16  # cases run one LIGGGHTS process each with our scene
FLOOR_SPHERES = (64, 128, 256, 512)  # segment sizes tried for the floor: the fastest per sphere-step is the floor
# A floor segment runs as the pipeline runs its spheres: to the contact end (plus the planner's margin), so
# ~96 % of its sphere-steps are in contact, as the grid's are.  FREE_FLIGHT_STEPS runs 512 spheres 3x longer,
# most steps in free flight (no contact force): the floor of earlier versions, kept beside it (it is cheaper
# than any step the grid needs, so it is not the grid's floor).
FREE_FLIGHT_STEPS = 20_000
SEED = 20080101
SCALES = (1, 2, 4)  # the grid's number of Pi values multiplied by these for the scaling table
# Runs a command and prints its children's CPU seconds and peak RSS (KiB) as JSON, so each
# pipeline run is measured on its own (RUSAGE_CHILDREN of this process would keep the maximum).
_MEASURE = ("import json, resource, subprocess, sys\n"
            "code = subprocess.run(sys.argv[1:], capture_output=True).returncode\n"
            "r = resource.getrusage(resource.RUSAGE_CHILDREN)\n"
            "print(json.dumps({'code': code, 'cpu_s': r.ru_utime + r.ru_stime, 'maxrss_kb': r.ru_maxrss}))")
# What one Snakemake script job imports before its own work (snakemake's script wrapper, the package).
_JOB_IMPORTS = "import snakemake.script, mastercurve.pipeline.cases, mastercurve.io.batch"


def _grid_config():
    with open(PAPER_CONFIG) as f:
        return coerce_numbers(yaml.safe_load(f))


def _pipeline_cmd(configfile):
    exe = Path(sys.executable).with_name("snakemake")
    return [str(exe), "--cores", "2", "--snakefile", str(REPO / "Snakefile"), "--configfile", str(configfile),
            "--quiet", "all"]


def _measured_run(cmd):
    """``(wall s, CPU s, peak RSS MB of the largest process)`` of ``cmd``, run on its own."""
    epoch = time.time()
    start = time.perf_counter()
    # from the repository, so that Snakemake reads its profiles/default (and no other directory's)
    proc = subprocess.run([sys.executable, "-c", _MEASURE, *cmd], capture_output=True, text=True, check=True,
                          cwd=REPO)
    wall = time.perf_counter() - start
    usage = json.loads(proc.stdout.strip().splitlines()[-1])
    if usage["code"] != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed with exit code {usage['code']}")
    return wall, usage["cpu_s"], usage["maxrss_kb"] / 1024.0, epoch


def pipeline(workdir, repeats, log, configfile=PAPER_CONFIG, timeline=True):
    """Wall, CPU and peak RSS of ``snakemake --cores 2`` on ``configfile``, from an empty directory."""
    cmd = _pipeline_cmd(configfile)
    subprocess.run(cmd + ["--directory", str(workdir / "warmup"), "--dry-run"], check=True, capture_output=True,
                   cwd=REPO)
    best = None
    for k in range(repeats):
        run_dir = workdir / f"pipeline{k}"
        shutil.rmtree(run_dir, ignore_errors=True)
        wall, cpu, maxrss_mb, epoch = _measured_run(cmd + ["--directory", str(run_dir)])
        print(f"pipeline run {k} ({Path(configfile).name}): {wall:.1f} s wall, {cpu:.1f} s CPU, "
              f"peak RSS {maxrss_mb:.0f} MB", file=log, flush=True)
        if best is None or wall < best["wall_s"]:
            best = {"wall_s": wall, "cpu_s": cpu, "peak_rss_mb_largest_process": maxrss_mb, "dir": run_dir,
                    "epoch": epoch}
    run_dir, epoch = best.pop("dir"), best.pop("epoch")
    best.update(_breakdown(run_dir, configfile))
    if timeline:
        best["timeline_s"] = _timeline(run_dir, epoch, best["wall_s"])
    return best


def _timeline(run_dir, epoch, wall_s):
    """Seconds from the start of a pipeline run until each stage's last output was written (file mtimes)."""
    results = run_dir / "results"

    def at(paths):
        return max(p.stat().st_mtime for p in paths) - epoch

    batches = sorted(results.glob("batches/*/states.csv"))
    plan_done, refs_done, batches_done = at([results / "plan.csv"]), at([results / "references.csv"]), at(batches)
    return {"plan_written": plan_done, "references_written": refs_done,
            "first_batch_done": min(p.stat().st_mtime for p in batches) - epoch, "last_batch_done": batches_done,
            "cases_written": at([results / "cases.csv"]), "fit_written": at([results / "fit.json"]),
            "figures_written": at(results.glob("*.png")), "end": wall_s,
            "tail_after_batches_and_references": wall_s - max(batches_done, refs_done)}


def start_up(workdir, repeats):
    """Fixed costs: Snakemake's dry run of the paper grid (start-up, parse with the plan, DAG), the plan
    alone (what parsing computes), and the Python start-up of one script job (minimum of repeats)."""
    from ..pipeline.config import load_schema, validated_config

    cmd = _pipeline_cmd(PAPER_CONFIG) + ["--directory", str(workdir / "dry"), "--dry-run"]
    subprocess.run(cmd, check=True, capture_output=True, cwd=REPO)  # warm-up
    dry = plan = job = np.inf
    schema = load_schema(REPO / "workflow" / "schemas" / "config.schema.yaml")
    with open(REPO / "config" / "config.yaml") as f:
        default = coerce_numbers(yaml.safe_load(f))
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True, cwd=REPO)
        dry = min(dry, time.perf_counter() - start)
        start = time.perf_counter()
        plan_cases(validated_config(dict(default, **_grid_config()), schema))
        plan = min(plan, time.perf_counter() - start)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", _JOB_IMPORTS], check=True, capture_output=True)
        job = min(job, time.perf_counter() - start)
    return {"snakemake_dry_run_s": dry, "plan_s": plan, "python_job_startup_s": job,
            "job_imports": _JOB_IMPORTS}


def scaled_config(factor, directory):
    """The paper config with ``factor`` times the grid's Pi values (the sweeps as they are), as a file."""
    config = _grid_config()
    config["groups"] = [dict(g, Pi=dict(g["Pi"], num=g["Pi"]["num"] * factor)) if g["name"] == "grid" else g
                        for g in config["groups"]]
    path = Path(directory) / f"paper_x{factor}.yaml"
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return path


def scaling(workdir, first, log, scales=SCALES):
    """Wall time and peak memory of the pipeline at each of ``scales`` (``first``: the 1x run, reused)."""
    rows = []
    for factor in scales:
        if factor == 1:
            run = first
        else:
            run = pipeline(workdir / f"x{factor}", 1, log, scaled_config(factor, workdir), timeline=False)
        rows.append({"scale": factor, "cases": run["cases"], "batches": run["batches"],
                     "sphere_steps": run["sphere_steps"], "wall_s": run["wall_s"], "cpu_s": run["cpu_s"],
                     "peak_rss_mb_largest_process": run["peak_rss_mb_largest_process"]})
    return rows


def _breakdown(run_dir, configfile=PAPER_CONFIG):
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
    with open(configfile) as f:
        plan = plan_cases(coerce_numbers(yaml.safe_load(f)))
    jobs = len(list((results / "logs").rglob("*.log")))  # every job but the target rule writes one
    # every job of the pipeline is a run: job (inside Snakemake's process): none starts a Python of its own
    return {"cases": cases, "batches": len(batch_logs), "sphere_steps": int(plan["n_steps"].sum()), "jobs": jobs,
            "script_jobs": 0,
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
    full = plan[plan["scene"] == COMPANION_SCENES["full_drop"].name].reset_index(drop=True)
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


def stepping_floor(workdir, repeats, n_spheres, n_steps=None):
    """Seconds per sphere-step of LIGGGHTS' own loop in one segment of ``n_spheres`` spheres (minimum of repeats).

    ``n_steps=None``: the segment's own run length, as the planner sets it
    (the longest sphere's contact plus the margin), so the steps are contact
    steps like the grid's; a number runs that many steps instead.
    """
    plan = plan_cases({"groups": [{"name": "floor", "kappa": 1e4, "rho": 2500.0, "diameter": 1e-3,
                                   "Pi": {"start": 0.0, "stop": 0.5, "num": n_spheres}}], "min_batches": 1})
    steps = int(plan["n_steps"].max()) if n_steps is None else int(n_steps)
    plan = plan.assign(segment=0, sphere=np.arange(1, len(plan) + 1), n_steps=steps, batch=0)
    best = np.inf
    for k in range(repeats + 1):
        simulate_batch(plan, workdir / "floor")
        if k:
            best = min(best, loop_seconds(workdir / "floor" / "liggghts.log"))
    return best / (n_spheres * steps)


def run(out, repeats=3, log=sys.stdout):
    """Run every measurement and write ``out`` (JSON); return the record."""
    workdir = Path(tempfile.mkdtemp(prefix="mastercurve-bench-"))
    load_before = os.getloadavg()
    try:
        startup = liggghts_startup(workdir, repeats)
        print(f"LIGGGHTS start-up: {startup:.3f} s", file=log, flush=True)
        by_size = {n: stepping_floor(workdir, repeats, n) for n in FLOOR_SPHERES}
        free_flight = stepping_floor(workdir, repeats, FLOOR_SPHERES[-1], FREE_FLIGHT_STEPS)
        print("stepping floor: " + ", ".join(f"{n} spheres {t * 1e9:.1f}" for n, t in by_size.items())
              + f" ns per sphere-step in contact (512 spheres with 2/3 of the steps in free flight: "
              f"{free_flight * 1e9:.1f})", file=log, flush=True)
        refs = references(repeats)
        fixed = start_up(workdir, repeats)
        print(f"snakemake -n on the paper grid: {fixed['snakemake_dry_run_s']:.2f} s; plan {fixed['plan_s']:.2f} s; "
              f"one job's Python start-up {fixed['python_job_startup_s']:.2f} s", file=log, flush=True)
        pipe = pipeline(workdir, repeats, log)
        # the floor again after the pipeline's runs: the machine is shared, and the floor is the fastest it stepped
        by_size = {n: min(t, stepping_floor(workdir, repeats, n)) for n, t in by_size.items()}
        floor = min(by_size.values())
        print("stepping floor after the pipeline runs, fastest of both: " + ", ".join(
            f"{n} spheres {t * 1e9:.1f}" for n, t in by_size.items()) + " ns per sphere-step", file=log, flush=True)
        scale_rows = scaling(workdir, pipe, log)
        paper = paper_method(workdir, startup, log)
        single = one_process_per_case(workdir, log)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    floor_grid = pipe["sphere_steps"] * floor
    tl = pipe["timeline_s"]
    wall_breakdown = {
        "what": "seconds of the pipeline's wall time (the best run); stages overlap, so they do not add up",
        "snakemake_start_parse_dag_and_plan_dry_run": fixed["snakemake_dry_run_s"],
        "of_which_plan_at_parse": fixed["plan_s"],
        "until_plan_written": tl["plan_written"],
        "batches_and_references_after_plan": max(tl["last_batch_done"], tl["references_written"]) - tl["plan_written"],
        "tail_cases_fit_figures": tl["tail_after_batches_and_references"],
        "references_job": pipe["breakdown_s"]["references_numpy_and_exact"],
        "python_job_startup_one_job": fixed["python_job_startup_s"],
        "python_job_startup_all_script_jobs_cpu": fixed["python_job_startup_s"] * pipe["script_jobs"],
        "liggghts_stepping_on_2_cores": pipe["breakdown_s"]["liggghts_stepping"] / 2.0,
        "stepping_floor_on_2_cores": floor_grid / 2.0,
    }
    record = {
        "machine": {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
                    "cpus": os.cpu_count(), "liggghts": liggghts_version(resolve_binary()),
                    # 1, 5 and 15 minute load averages: other work on the machine inflates every wall time
                    "load_average_before": list(load_before), "load_average_after": list(os.getloadavg())},
        "timing": f"one warm-up, then the minimum of {repeats} runs; the paper's method: median over "
                  f"{PAPER_METHOD_SAMPLE} cases of the time per step on their first {PAPER_METHOD_STEPS} steps",
        "liggghts_startup_s": startup,
        "pipeline": pipe,
        "start_up": fixed,
        "wall_breakdown": wall_breakdown,
        "scaling": scale_rows,
        "paper_method": paper,
        "one_process_per_case": single,
        "references": refs,
        "stepping_floor": {"seconds_per_sphere_step": floor, "grid_sphere_steps": pipe["sphere_steps"],
                           "grid_at_floor_s": floor_grid, "grid_at_floor_s_on_2_cores": floor_grid / 2.0,
                           "what": "the fastest of one segment of 64, 128, 256 or 512 spheres run to their contact "
                                   "end, as the pipeline runs them (contact steps, as the grid's are)",
                           "seconds_per_sphere_step_by_segment_size": {str(n): t for n, t in by_size.items()},
                           "seconds_per_sphere_step_mostly_free_flight": free_flight,
                           "mostly_free_flight_steps": FREE_FLIGHT_STEPS},
        "ratios": {
            "paper_method_over_pipeline": paper["projected_grid_s"] / pipe["wall_s"],
            "one_process_per_case_over_pipeline": single["projected_grid_s_on_2_cores"] / pipe["wall_s"],
            "pipeline_over_floor_on_2_cores": pipe["wall_s"] / (floor_grid / 2.0),
            # CPU against the floor's CPU: less sensitive than wall time to other work on the machine
            "pipeline_cpu_over_floor": pipe["cpu_s"] / floor_grid,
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
        f"load average before {record['machine']['load_average_before'][0]:.2f}, after "
        f"{record['machine']['load_average_after'][0]:.2f} (1 min; {record['machine']['cpus']} CPUs)",
        f"paper grid ({p['cases']} cases, {p['batches']} LIGGGHTS processes): {p['wall_s']:.1f} s wall, "
        f"{p['cpu_s']:.1f} s CPU, peak RSS {p['peak_rss_mb_largest_process']:.0f} MB (largest process)",
        f"paper's method projected: {record['paper_method']['projected_grid_s'] / 3600:.1f} CPU-hours "
        f"= {r['paper_method_over_pipeline']:.0f} x our wall time",
        f"one process per case (2 cores): {record['one_process_per_case']['projected_grid_s_on_2_cores']:.0f} s "
        f"= {r['one_process_per_case_over_pipeline']:.1f} x our wall time",
        f"stepping floor: {record['stepping_floor']['seconds_per_sphere_step'] * 1e9:.1f} ns/sphere-step; "
        f"grid at the floor on 2 cores {record['stepping_floor']['grid_at_floor_s_on_2_cores']:.1f} s; "
        f"pipeline = {r['pipeline_over_floor_on_2_cores']:.2f} x floor (its stepping: "
        f"{r['pipeline_stepping_over_floor']:.2f} x floor)",
        f"NumPy replica over the grid: {record['references']['numpy_replica']['grid_s']:.2f} s; exact closed form: "
        f"{record['references']['exact_closed_form']['grid_s']:.3f} s",
        "wall time: " + ", ".join(f"{k} {v:.2f} s" for k, v in record["wall_breakdown"].items() if k != "what"),
        "scaling: " + "; ".join(f"{row['scale']}x {row['cases']} cases {row['wall_s']:.1f} s "
                                f"{row['peak_rss_mb_largest_process']:.0f} MB" for row in record["scaling"]),
    ]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/bench.json")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    if not (REPO / "Snakefile").is_file():
        parser.error(f"the benchmark measures the repository's pipeline, and {REPO} holds no Snakefile: run it "
                     "from a checkout with the package installed editable (make bench), not from a wheel")
    print(report(run(args.out, args.repeats)))


if __name__ == "__main__":
    main()
