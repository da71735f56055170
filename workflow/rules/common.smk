# Validate the config, then plan: the batches are known before any job runs.
import os

from mastercurve.config import load_schema, validated_config
from mastercurve.plan import ConfigError, batch_names, plan_cases

SCHEMA = os.path.join(workflow.basedir, "workflow/schemas/config.schema.yaml")
try:
    config.update(validated_config(config, load_schema(SCHEMA)))
    PLAN = plan_cases(config)
except ConfigError as err:
    raise WorkflowError(f"invalid config: {err}") from None
BATCHES = batch_names(PLAN)
TEMPLATES = [
    os.path.join(workflow.basedir, "liggghts_templates", name)
    for name in (
        "drop_linear.in",
        "drop_hertz.in",
        "drop_hertz_stiffness.in",
        "batch.in",
    )
]


def batch_states(wildcards):
    return expand("results/batches/{batch}/states.csv", batch=BATCHES)
