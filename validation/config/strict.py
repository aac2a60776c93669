"""The one strictness every scenario block shares (config.scenario's and config.operations')."""

from pydantic import BaseModel, ConfigDict


class Strict(BaseModel):
    # strict: `count: true` is not 1 satellite and `duration_days: "1"` is not a number (an int
    # still passes where a float is expected); unknown keys are errors; values are frozen
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, strict=True)
