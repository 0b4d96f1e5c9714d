"""FastConfigNet training and screening parameters; MLflow location."""

from pydantic import Field

from lucid_core.config.base import Section


class SurrogateConfig(Section):
    tracking_uri: str = "sqlite:///data/mlflow.db"
    model_name: str = "fastconfignet"
    threshold: float = Field(0.5, ge=0, le=1, description="min predicted feasibility to send to the solver")
    max_epochs: int = Field(30, ge=1)
    batch_size: int = Field(64, ge=1)
    learning_rate: float = Field(1e-3, gt=0)
    seed: int = 0
