"""Every study's config and plan, for the Snakefile: one set of rules runs them all.

A study is a directory of outputs, a config and the plan made from it:

======================  ==============================================  ==================================
directory               config                                          plan
======================  ==============================================  ==================================
``results``             the run's own config (``--configfile``)         :func:`~mastercurve.pipeline.plan.plan_cases`
``results/hertz``       ``config/config.yaml`` + ``config/hertz.yaml``  :func:`~mastercurve.pipeline.plan.plan_cases`
``results/regression``  ``config/config.yaml`` + ``config/regression.yaml``  the same
``results/oblique``     ``config/chung_ooi_2011.yaml``                  :func:`~mastercurve.studies.chung_ooi.plan_impacts`
======================  ==============================================  ==================================

Each study's plan is written to ``<directory>/plan.csv`` and its LIGGGHTS batches run
through the one batch rule, ``<directory>/batches/<batch>/states.csv``.  A config file
on top of ``config/config.yaml`` is merged as ``snakemake --configfile`` merges it
(Snakemake's own loader and ``update_config``), then validated as the run's config is,
so a study's plan is the plan ``snakemake --configfile FILE`` would make.

The run's own config is planned when the Snakefile is parsed.  The other studies are
read and planned the first time a job of the DAG asks for their plan or their batches
(:attr:`Study.plan`): planning the Hertz config takes about 0.5 s, which a run of the
default config does not pay, and a working directory without a study's config file
only fails once that study is asked for.
"""

from __future__ import annotations

import os
import re
from functools import cached_property

from ..pipeline.config import ConfigError, validated_config
from ..pipeline.plan import batch_names, plan_cases


class Study:
    """One study: where its outputs go, its config and its plan (both made when first asked for).

    Parameters
    ----------
    name : str
        For messages (``"hertz"``).
    directory : str
        Directory of its plan, batches and tables, relative to the working directory (``"results/hertz"``).
    read_config : callable
        ``() -> dict``, the study's config (read and validated).
    plan_config : callable
        ``(config) -> DataFrame``, the study's plan (a ``batch`` column among its columns).
    config_file : str, optional
        The study's own config file, an input of its plan job: editing it writes the plan
        again, and so re-runs the study's batches.  ``inputs`` lists it, and any other file
        the plan job is to wait for.
    binary : str, optional
        The LIGGGHTS executable; by default the config's ``liggghts`` key (``$MASTERCURVE_LIGGGHTS`` wins
        in either case, :func:`mastercurve.io.runner.resolve_binary`).
    """

    def __init__(self, name, directory, read_config, plan_config, config_file=None, binary=None):
        self.name = name
        self.directory = directory
        self.config_file = config_file
        self.inputs = [config_file] if config_file is not None else []
        self._read_config = read_config
        self._plan_config = plan_config
        self._binary = binary

    def __repr__(self):
        return f"Study({self.name!r}, {self.directory!r})"

    @cached_property
    def config(self):
        return self._read_config()

    @cached_property
    def plan(self):
        return self._plan_config(self.config)

    @cached_property
    def batches(self):
        """Names of the plan's batches (``b000``, ...)."""
        return batch_names(self.plan)

    @property
    def binary(self):
        return self._binary if self._binary is not None else self.config.get("liggghts")

    def path(self, name):
        """``name`` in the study's directory (``results/hertz/cases.csv``)."""
        return f"{self.directory}/{name}"

    def states(self):
        """The states files of every batch of the plan, in batch order."""
        return [self.path(f"batches/{batch}/states.csv") for batch in self.batches]


def read_config_file(path, base=None, schema=None):
    """The config of ``path`` merged onto ``base``, as ``snakemake --configfile path`` makes it, then validated.

    Parameters
    ----------
    path : str
        The study's config file.
    base : str, optional
        The Snakefile's own ``configfile:`` (``config/config.yaml``); keys of ``path`` win,
        mappings merged key by key (``snakemake.utils.update_config``).
    schema : dict, optional
        The config schema (:func:`mastercurve.pipeline.config.load_schema`); the result is
        ``validated_config`` of it, defaults filled in.

    Raises
    ------
    ConfigError
        If ``path`` is missing, or its config is invalid; the message names the file.
    """
    from snakemake.common.configfile import load_configfile  # Snakemake's loader: the same numbers as a run
    from snakemake.utils import update_config

    if not os.path.exists(path):
        raise ConfigError(f"{path}: no such file (working directory {os.getcwd()})")
    config = load_configfile(base) if base is not None else {}
    update_config(config, load_configfile(path))
    if schema is not None:
        try:
            config.update(validated_config(config, schema))
        except ConfigError as err:
            raise ConfigError(f"{path}: {err}") from None
    return config


def config_study(name, directory, path, base, schema):
    """A master-curve study of its own config file (``config/hertz.yaml``) merged onto ``base``."""
    return Study(name, directory, lambda: read_config_file(path, base, schema), plan_cases, config_file=path)


def run_study(config, directory="results"):
    """The run's own study: ``config`` as Snakemake loaded it, already validated; planned here, at once."""
    study = Study("pipeline", directory, lambda: config, plan_cases)
    study.plan  # noqa: B018 (planned when the Snakefile is parsed: a bad config stops the parse)
    return study


def directory_pattern(studies):
    """A wildcard constraint matching exactly the directories of ``studies`` (a regular expression)."""
    return "|".join(re.escape(study.directory) for study in studies)
