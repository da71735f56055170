"""The pipeline's one exception (its own module, so that the planner does not import the schema validator)."""


class ConfigError(ValueError):
    """A config value the pipeline refuses; the message names the key and what is valid."""
