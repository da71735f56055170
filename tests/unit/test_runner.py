"""Running LIGGGHTS: the environment it gets inside a Slurm job step."""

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
