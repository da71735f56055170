"""Running LIGGGHTS: the environment it gets inside a Slurm job step, and the caller's work while it runs."""

import pytest

from mastercurve.io.runner import SINGLETON_MCA, liggghts_env, singleton_env


def test_singleton_env_drops_job_step_and_pmi():
    # what `srun --mpi=pmi2` puts around a task (seen on slurm-wlm 22.05)
    environ = {"PATH": "/usr/bin", "HOME": "/root", "SLURM_JOB_ID": "7", "SLURM_CPUS_ON_NODE": "2",
               "SLURM_STEP_ID": "0", "SLURM_STEPID": "0", "PMI_FD": "11", "PMI_RANK": "0", "PMIX_RANK": "0",
               "OMPI_MCA_btl": "self"}
    env = singleton_env(environ)
    assert env == {"PATH": "/usr/bin", "HOME": "/root", "SLURM_JOB_ID": "7", "SLURM_CPUS_ON_NODE": "2",
                   "OMPI_MCA_btl": "self"}
    assert "SLURM_STEP_ID" in environ  # the caller's mapping is left alone


def test_singleton_env_defaults_to_process_environment(monkeypatch):
    monkeypatch.setenv("SLURM_STEP_ID", "3")
    monkeypatch.setenv("MASTERCURVE_TEST_MARK", "kept")
    env = singleton_env()
    assert "SLURM_STEP_ID" not in env and env["MASTERCURVE_TEST_MARK"] == "kept"


def test_liggghts_env_adds_singleton_settings_the_user_has_not_set():
    env = liggghts_env({"PATH": "/usr/bin", "SLURM_STEP_ID": "0", "OMPI_MCA_btl": "self,vader"})
    assert env["OMPI_MCA_btl"] == "self,vader"  # the user's value wins
    assert "SLURM_STEP_ID" not in env and env["PATH"] == "/usr/bin"
    for key, value in SINGLETON_MCA.items():
        if key != "OMPI_MCA_btl":
            assert env[key] == value


def test_each_run_gets_an_open_mpi_session_directory_of_its_own_unless_the_user_set_one():
    from mastercurve.io.runner import SESSION_DIR_MCA

    assert liggghts_env({"PATH": "/usr/bin"}, session_dir="/tmp/ompiX")[SESSION_DIR_MCA] == "/tmp/ompiX"
    assert liggghts_env({SESSION_DIR_MCA: "/scratch"}, session_dir="/tmp/ompiX")[SESSION_DIR_MCA] == "/scratch"
    assert SESSION_DIR_MCA not in liggghts_env({"PATH": "/usr/bin"})


def _fake_liggghts(tmp_path, body):
    """A stand-in for the binary (it takes run_liggghts' arguments and ignores them): ``body`` in sh."""
    fake = tmp_path / "fake_liggghts"
    fake.write_text("#!/bin/sh\n" + body)
    fake.chmod(0o755)
    deck = tmp_path / "any.in"
    deck.write_text("units si\n")
    return fake, deck


@pytest.mark.parametrize("concurrent", [True, False])
def test_while_running_runs_while_the_process_runs_unless_switched_off(tmp_path, monkeypatch, concurrent):
    """The process waits (up to 2 s) for a file that while_running writes: it sees it only if while_running
    runs while the process runs (runner.CONCURRENT); with the switch off while_running runs after its exit."""
    from mastercurve.io import runner

    monkeypatch.delenv("MASTERCURVE_LIGGGHTS", raising=False)
    monkeypatch.setattr(runner, "CONCURRENT", concurrent)
    fake, deck = _fake_liggghts(tmp_path, "i=0\nwhile [ ! -f go ] && [ $i -lt 200 ]; do sleep 0.01; i=$((i+1)); done\n"
                                          "if [ -f go ]; then echo saw > seen; else echo timeout > seen; fi\n")
    calls = []
    timings = {}
    runner.run_liggghts(deck, tmp_path, tmp_path / "log", binary=str(fake), label="fake",
                        while_running=lambda: calls.append((tmp_path / "go").write_text("1")), timings=timings)
    assert len(calls) == 1
    assert (tmp_path / "seen").read_text().strip() == ("saw" if concurrent else "timeout")
    assert timings["process"] > 0.0 and (timings["overlap"] > 0.0) == concurrent


def test_an_error_while_running_kills_the_process(tmp_path, monkeypatch):
    """while_running raises: the error comes out and no LIGGGHTS is left running (the process was killed and
    reaped, not waited for: it would sleep 60 s)."""
    import os

    from mastercurve.io import runner

    monkeypatch.delenv("MASTERCURVE_LIGGGHTS", raising=False)
    fake, deck = _fake_liggghts(tmp_path, "echo $$ > pid\nexec sleep 60\n")

    def fail():
        while not (tmp_path / "pid").exists():  # the process has started its sleep
            pass
        raise ValueError("replica failed")

    with pytest.raises(ValueError, match="replica failed"):
        runner.run_liggghts(deck, tmp_path, tmp_path / "log", binary=str(fake), label="fake", while_running=fail)
    with pytest.raises(ProcessLookupError):
        os.kill(int((tmp_path / "pid").read_text()), 0)
