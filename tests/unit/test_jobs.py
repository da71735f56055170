"""The Snakemake glue of mastercurve.jobs: the studies' configs and plans (plans), the process tuning (speed).

No LIGGGHTS and no Snakemake run: the configs are the repository's own, the
workflow objects handed to :mod:`mastercurve.jobs.speed` are stand-ins with
the one attribute it reads (``dag.needrun_jobs()``).
"""

import gc
import re
import threading
from types import SimpleNamespace

import pytest
import yaml

from mastercurve.jobs import speed
from mastercurve.jobs.plans import Study, config_study, directory_pattern, read_config_file, run_study
from mastercurve.pipeline.config import ConfigError, load_schema, validated_config
from mastercurve.pipeline.plan import batch_names, plan_cases
from mastercurve.plots import warm

from conftest import REPO

BASE = REPO / "config" / "config.yaml"
SCHEMA = load_schema(REPO / "workflow" / "schemas" / "config.schema.yaml")


# --- plans ---------------------------------------------------------------------------

def test_study_file_merges_onto_the_base_as_configfile_does(tmp_path):
    base, study = tmp_path / "base.yaml", tmp_path / "study.yaml"
    base.write_text(yaml.safe_dump({"h0": 1.0, "timestep": {"steps_per_contact": 6144, "dt_s": None},
                                    "groups": [{"name": "a"}], "sweep_groups": ["a"]}))
    study.write_text(yaml.safe_dump({"timestep": {"steps_per_contact": 4096}, "groups": [{"name": "b"}]}))
    merged = read_config_file(str(study), str(base))
    # mappings merge key by key, every other value (lists too) is replaced: snakemake.utils.update_config
    assert merged == {"h0": 1.0, "timestep": {"steps_per_contact": 4096, "dt_s": None}, "groups": [{"name": "b"}],
                      "sweep_groups": ["a"]}


def test_hertz_study_plans_what_its_configfile_run_would():
    """config/hertz.yaml on config/config.yaml, validated: the plan of `snakemake --configfile config/hertz.yaml`."""
    config = yaml.safe_load(BASE.read_text())
    for key, value in yaml.safe_load((REPO / "config" / "hertz.yaml").read_text()).items():
        config[key] = value if not isinstance(value, dict) else {**config.get(key, {}), **value}
    config.update(validated_config(config, SCHEMA))
    study = config_study("hertz", "results/hertz", str(REPO / "config" / "hertz.yaml"), str(BASE), SCHEMA)
    assert study.config == config
    expected = plan_cases(config)
    assert study.plan.equals(expected)  # the same planner on the same config: equal, value by value
    assert study.batches == batch_names(expected)
    assert study.states() == [f"results/hertz/batches/{b}/states.csv" for b in study.batches]
    assert study.binary == config["liggghts"]


def test_a_study_reads_and_plans_only_when_asked(tmp_path):
    calls = []
    study = Study("lazy", "results/lazy", lambda: calls.append("read") or {"liggghts": "my-liggghts"},
                  lambda config: calls.append("plan") or plan_cases(validated_config(yaml.safe_load(BASE.read_text()),
                                                                                     SCHEMA)),
                  config_file="config/lazy.yaml")
    assert (study.inputs, study.path("cases.csv"), calls) == (["config/lazy.yaml"], "results/lazy/cases.csv", [])
    assert study.binary == "my-liggghts" and calls == ["read"]
    study.batches, study.states(), study.plan  # noqa: B018
    assert calls == ["read", "plan"]  # each made once


def test_run_study_is_planned_at_once_and_keeps_its_config():
    config = validated_config(yaml.safe_load(BASE.read_text()), SCHEMA)
    study = run_study(config)
    assert study.directory == "results" and study.inputs == [] and study.config is config
    assert "plan" in vars(study)  # cached_property filled: planned when made


def test_missing_study_config_names_the_file(tmp_path):
    study = config_study("hertz", "results/hertz", str(tmp_path / "hertz.yaml"), str(BASE), SCHEMA)
    with pytest.raises(ConfigError, match=re.escape(f"{tmp_path / 'hertz.yaml'}: no such file")):
        study.batches  # noqa: B018


def test_invalid_study_config_names_the_file_and_the_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("batch_size: -5\n")
    with pytest.raises(ConfigError, match="(?s)" + re.escape(f"{bad}: ") + ".*batch_size: -5"):
        read_config_file(str(bad), str(BASE), SCHEMA)


def test_directory_pattern_matches_exactly_the_studies():
    studies = [Study(n, d, dict, plan_cases) for n, d in
               [("run", "results"), ("hertz", "results/hertz"), ("oblique", "results/oblique")]]
    pattern = re.compile(directory_pattern(studies))
    assert [bool(pattern.fullmatch(d)) for d in ("results", "results/hertz", "results/oblique")] == [True] * 3
    for other in ("results/regression", "results/hertz/batches", "resultsXhertz", "", "old/results"):
        assert not pattern.fullmatch(other), other


# --- speed ---------------------------------------------------------------------------

def workflow_with(*rule_names):
    jobs = [SimpleNamespace(rule=SimpleNamespace(name=name)) for name in rule_names]
    return SimpleNamespace(dag=SimpleNamespace(needrun_jobs=lambda: iter(jobs)))


@pytest.fixture
def fresh_process_state(monkeypatch):
    monkeypatch.setattr(warm, "_requested", False)
    gc.unfreeze()
    yield
    gc.unfreeze()


def test_snakemake_has_the_dag_call_speed_reads():
    import snakemake.api  # noqa: F401 (imports snakemake.dag in the order its modules need)
    from snakemake.dag import DAG

    # without it the figures job still works, only loads matplotlib itself, late: this guards the speed-up
    assert callable(getattr(DAG, "needrun_jobs", None))


def test_start_running_freezes_and_asks_for_plotting_when_figures_are_drawn(fresh_process_state):
    speed.start_running(workflow_with("simulate_batch", speed.FIGURES_RULE))
    assert gc.get_freeze_count() > 0 and warm._requested


def test_start_running_without_figures_or_without_dag_call(fresh_process_state):
    speed.start_running(workflow_with("simulate_batch", "cases"))
    assert not warm._requested
    no_dag_call = SimpleNamespace(dag=SimpleNamespace())
    assert speed.rules_to_run(no_dag_call) == set()
    speed.start_running(no_dag_call)
    assert not warm._requested and gc.get_freeze_count() > 0


def test_end_without_waiting_cancels_pending_timers(fresh_process_state):
    fired = []
    timer = threading.Timer(60.0, fired.append, [1])
    timer.start()
    speed.end_without_waiting()
    timer.join(timeout=5.0)  # a cancelled Timer ends at once; 5 s only bounds a failure
    assert not timer.is_alive() and fired == [] and timer.finished.is_set()
    assert gc.get_freeze_count() > 0
