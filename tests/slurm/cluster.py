"""A real single-node Slurm on this machine, for tests: start it, use it, stop it.

Debian's ``munge`` and ``slurm-wlm`` packages, nothing mocked.  Everything lives in
one temporary directory: a private MUNGE key and socket, ``slurm.conf`` (this
machine as the only node, accounting off, a long ``MinJobAge`` so finished jobs
stay visible to ``squeue --states=all``), spool, state and logs, and free TCP
ports, so a system Slurm, if any, is neither used nor disturbed.  Clients find
this cluster through ``SLURM_CONF`` (`SlurmCluster.env`).

`SlurmCluster.start` raises `SlurmUnavailable` with the reason when Slurm cannot
be started here (not root, packages missing, a daemon dies); `SlurmCluster.stop`
cancels the cluster's jobs and stops the daemons it started, by their pid.  Use it
as a context manager, or stop it in a fixture finalizer; an ``atexit`` hook stops
it too if the interpreter exits first, and the daemons get SIGTERM from the kernel
if the process that started them dies without either (``PR_SET_PDEATHSIG``).

Run a command inside a throwaway cluster (measurements, debugging)::

    python tests/slurm/cluster.py [--partition NAME] -- COMMAND [ARG ...]
"""
import argparse
import atexit
import ctypes
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# Binaries needed: the daemons and the clients the Snakemake executor calls.
REQUIRED = ("munged", "slurmctld", "slurmd", "sinfo", "sbatch", "squeue", "scancel", "scontrol", "srun")
# Seconds for the node to come up idle (a probe saw a few seconds).
STARTUP_TIMEOUT_S = 60
# Seconds a daemon gets to exit after SIGTERM before SIGKILL.
STOP_TIMEOUT_S = 10
# MiB of the machine's memory left out of the node's RealMemory.
MEMORY_MARGIN_MB = 1024
# Seconds finished jobs stay in slurmctld (squeue --states=all shows them); the
# Slurm executor falls back to sacct when this is below 3x its check interval.
MIN_JOB_AGE_S = 86400
# prctl(2) option: a signal for the child when its parent exits (linux/prctl.h).
PR_SET_PDEATHSIG = 1

SLURM_CONF = """\
# Written by tests/slurm/cluster.py: a throwaway single-node cluster.
ClusterName=mastercurve-test
SlurmctldHost={host}
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/log/slurmctld.log
SlurmdLogFile={root}/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# no cgroups in a sandbox
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
# accounting off
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MinJobAge={min_job_age}
ReturnToService=2
SlurmdTimeout=300
InactiveLimit=0
KillWait=5
NodeName={host} NodeAddr=127.0.0.1 {topology} RealMemory={memory_mb} State=UNKNOWN
PartitionName={partition} Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""


def _die_with_parent():
    """In the child before exec: SIGTERM when the parent dies, even by SIGKILL (Linux)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
    except (OSError, AttributeError):
        pass


class SlurmUnavailable(RuntimeError):
    """Slurm cannot be started on this machine; the message says why."""


def _free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _node_hardware():
    """This machine as ``slurmd -C`` sees it: topology keys and RealMemory (MiB)."""
    out = subprocess.run(["slurmd", "-C"], capture_output=True, text=True, timeout=30)
    if out.returncode != 0:
        raise SlurmUnavailable(f"`slurmd -C` failed: {out.stderr.strip()}")
    fields = dict(item.split("=", 1) for item in out.stdout.split() if "=" in item)
    keys = ("CPUs", "Boards", "SocketsPerBoard", "CoresPerSocket", "ThreadsPerCore")
    topology = " ".join(f"{key}={fields[key]}" for key in keys if key in fields)
    return topology, int(fields["RealMemory"])


class SlurmCluster:
    """A single-node Slurm (munged, slurmctld, slurmd) in a temporary directory.

    Parameters
    ----------
    partition : str
        Name of the one partition (the default partition).
    """

    def __init__(self, partition="debug"):
        self.partition = partition
        self.host = socket.gethostname().split(".")[0]
        self.root = None
        self.env = None
        self._procs = {}  # name -> Popen, in start order

    # -- life cycle ---------------------------------------------------------------------------
    def start(self):
        """Start munged, slurmctld and slurmd; return once the node is idle."""
        missing = [name for name in REQUIRED if shutil.which(name) is None]
        if missing:
            raise SlurmUnavailable(f"Slurm is not installed (missing {', '.join(missing)}): "
                                   "apt-get install munge slurm-wlm, or `make slurm`")
        if os.geteuid() != 0:
            raise SlurmUnavailable("slurmd must run as root to launch jobs; run the tests as root")
        atexit.register(self.stop)
        try:
            self._start()
        except BaseException:
            self.stop()
            raise
        return self

    def _start(self):
        self.root = Path(tempfile.mkdtemp(prefix="slurm-"))
        for sub in ("munge", "state", "spool", "log"):
            (self.root / sub).mkdir(mode=0o700)
        munge_socket = self._start_munge()
        topology, memory_mb = _node_hardware()
        conf = self.root / "slurm.conf"
        conf.write_text(SLURM_CONF.format(
            host=self.host, root=self.root, munge_socket=munge_socket, ctld_port=_free_port(),
            slurmd_port=_free_port(), min_job_age=MIN_JOB_AGE_S, topology=topology,
            memory_mb=max(memory_mb - MEMORY_MARGIN_MB, memory_mb // 2), partition=self.partition))
        self.env = {**os.environ, "SLURM_CONF": str(conf),
                    "PATH": f"{self._srun_wrapper(conf)}{os.pathsep}{os.environ.get('PATH', '')}"}
        # -D: stay in the foreground, so the pid is the Popen's; -i: ignore any old state
        self._spawn("slurmctld", ["slurmctld", "-D", "-i", "-f", str(conf)])
        self._spawn("slurmd", ["slurmd", "-D", "-f", str(conf)])
        self._wait_idle()

    def _srun_wrapper(self, conf):
        """A directory with an ``srun`` that sets ``SLURM_CONF`` and runs the real one.

        The Slurm executor's job step (snakemake-executor-plugin-slurm-jobstep) runs
        the rule through a nested ``srun`` with every ``SLURM_*`` variable but the
        job's identity removed, ``SLURM_CONF`` included; on a real cluster that srun
        reads /etc/slurm/slurm.conf, which this private cluster does not write.
        """
        bindir = self.root / "bin"
        bindir.mkdir()
        wrapper = bindir / "srun"
        wrapper.write_text("#!/bin/sh\n"
                           f"SLURM_CONF='{conf}'; export SLURM_CONF\n"
                           f"exec '{shutil.which('srun')}' \"$@\"\n")
        wrapper.chmod(0o755)
        return bindir

    def _start_munge(self):
        key = self.root / "munge" / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        sock = self.root / "munge" / "munge.socket"
        self._spawn("munged", ["munged", "--foreground", "--force", f"--socket={sock}", f"--key-file={key}",
                               f"--pid-file={self.root / 'munge' / 'munged.pid'}",
                               f"--log-file={self.root / 'log' / 'munged.log'}",
                               f"--seed-file={self.root / 'munge' / 'munged.seed'}"])
        deadline = time.monotonic() + STARTUP_TIMEOUT_S
        while not sock.exists():
            self._check_alive()
            if time.monotonic() > deadline:
                raise SlurmUnavailable(f"munged did not create its socket:\n{self._log_tail('munged')}")
            time.sleep(0.1)
        return sock

    def _spawn(self, name, cmd):
        log = open(self.root / "log" / f"{name}.out", "wb")
        self._procs[name] = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                                             env=self.env, start_new_session=True,
                                             preexec_fn=_die_with_parent)
        log.close()

    def _wait_idle(self):
        deadline = time.monotonic() + STARTUP_TIMEOUT_S
        state = ""
        while time.monotonic() < deadline:
            self._check_alive()
            out = subprocess.run(["sinfo", "--noheader", "--Node", "--format=%N %T"], capture_output=True,
                                 text=True, env=self.env, timeout=30)
            state = (out.stdout + out.stderr).strip()
            if out.returncode == 0 and state == f"{self.host} idle":
                return
            time.sleep(0.5)
        raise SlurmUnavailable(f"node not idle after {STARTUP_TIMEOUT_S} s (sinfo: {state!r}):\n"
                               f"{self._log_tail('slurmctld')}\n{self._log_tail('slurmd')}")

    def _check_alive(self):
        for name, proc in self._procs.items():
            if proc.poll() is not None:
                raise SlurmUnavailable(f"{name} exited with status {proc.returncode}:\n{self._log_tail(name)}")

    def _log_tail(self, name, lines=15):
        text = ""
        for path in (self.root / "log" / f"{name}.out", self.root / "log" / f"{name}.log"):
            if path.exists():
                text += path.read_text(errors="replace")
        return f"--- {name} ---\n" + "\n".join(text.splitlines()[-lines:])

    def stop(self):
        """Cancel the cluster's jobs, stop the daemons by pid (newest first), remove the directory."""
        atexit.unregister(self.stop)
        if self._procs.get("slurmctld") and self._procs["slurmctld"].poll() is None:
            subprocess.run(["scancel", "--full", "--user", str(os.geteuid())], env=self.env,
                           capture_output=True, timeout=30)
        for name, proc in reversed(list(self._procs.items())):
            if proc.poll() is None:
                os.kill(proc.pid, signal.SIGTERM)
                try:
                    proc.wait(STOP_TIMEOUT_S)
                except subprocess.TimeoutExpired:
                    os.kill(proc.pid, signal.SIGKILL)
                    proc.wait()
        self._procs.clear()
        if self.root is not None:
            shutil.rmtree(self.root, ignore_errors=True)
            self.root = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()

    # -- queries ------------------------------------------------------------------------------
    def jobs(self):
        """Every job slurmctld remembers (finished ones for `MIN_JOB_AGE_S`).

        Returns
        -------
        list of dict
            ``id``, ``name``, ``state``, ``comment``, ``nodes``, ``partition``, one per job, by id.
        """
        out = subprocess.run(["squeue", "--states=all", "--noheader", "--format=%i|%j|%T|%k|%N|%P"],
                             capture_output=True, text=True, env=self.env, timeout=30, check=True)
        keys = ("id", "name", "state", "comment", "nodes", "partition")
        rows = [dict(zip(keys, line.split("|"))) for line in out.stdout.splitlines() if line.strip()]
        return sorted(rows, key=lambda row: int(row["id"]))


def main(argv=None):
    parser = argparse.ArgumentParser(description="Run COMMAND with SLURM_CONF set to a throwaway "
                                                 "single-node Slurm; print the jobs it submitted.")
    parser.add_argument("--partition", default="debug", help="name of the partition (default: %(default)s)")
    parser.add_argument("command", nargs=argparse.REMAINDER, help="-- COMMAND [ARG ...]")
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no COMMAND given")
    try:
        with SlurmCluster(args.partition) as cluster:
            print(f"slurm up: node {cluster.host}, partition {cluster.partition}", file=sys.stderr)
            status = subprocess.run(command, env=cluster.env).returncode
            jobs = cluster.jobs()
            print(f"slurm jobs: {len(jobs)}", file=sys.stderr)
            for job in jobs:
                print(f"  {job['id']} {job['state']} {job['comment']} on {job['nodes']}", file=sys.stderr)
    except SlurmUnavailable as err:
        print(f"slurm unavailable: {err}", file=sys.stderr)
        return 2
    return status


if __name__ == "__main__":
    sys.exit(main())
