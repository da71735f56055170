# Validate the config, then plan: the batches are known before any job runs.
import glob
import os

from mastercurve.pipeline.config import ConfigError, load_schema, validated_config
from mastercurve.pipeline.plan import batch_names, plan_cases

SCHEMA = os.path.join(workflow.basedir, "workflow/schemas/config.schema.yaml")
try:
    config.update(validated_config(config, load_schema(SCHEMA)))
    PLAN = plan_cases(config)
except ConfigError as err:
    raise WorkflowError(f"invalid config: {err}") from None
BATCHES = batch_names(PLAN)
# every template (scene skeletons, contact decks, batch driver, included decks and meshes): editing any re-runs
# the batches
TEMPLATES = sorted(
    glob.glob(os.path.join(workflow.basedir, "liggghts_templates", "*.in"))
    + glob.glob(os.path.join(workflow.basedir, "liggghts_templates", "*.stl"))
)


def batch_states(wildcards):
    return expand("results/batches/{batch}/states.csv", batch=BATCHES)
