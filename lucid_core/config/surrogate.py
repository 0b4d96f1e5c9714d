"""``[surrogate]``: FastConfigNet screening, with ``[surrogate.model]`` (architecture),
``[surrogate.train]`` (training) and ``[surrogate.samples]`` (``generate_samples``, the training
data). The MLflow store and the promotion rule are ``[mlflow]`` (``lucid_core.config.tracking``).

An old file with the flat ``[surrogate]`` keys fails with one line that names, for each old key,
the key to write instead (``LEGACY_KEYS``); the values mean what they meant.
"""

from typing import Annotated, Any, Literal, Optional

from pydantic import Field, model_validator

from lucid_core.config.base import Section, none_for


class SurrogateModelConfig(Section):
    """Architecture sizes (``lucid_core.surrogate.model.ModelHParams``)."""

    hidden: int = Field(16, ge=2, description="encoder width (16 keeps inference <= 5 ms/candidate)")
    cnn_channels: list[int] = Field(default_factory=lambda: [8, 16])
    gnn_layers: int = Field(2, ge=1)
    head_hidden: int = Field(32, ge=2)
    dropout: float = Field(0.1, ge=0, lt=1)
    global_skip: bool = Field(True, description="direct path from the global features to the logit")
    # 0 is a real architecture here (a linear global path), not "none"
    global_skip_hidden: int = Field(32, ge=0, description="width of the global path's hidden layer (0 = linear)")


class SurrogateTrainConfig(Section):
    """Training (Lightning), the stable hash split and the decision threshold's tuning."""

    max_epochs: int = Field(30, ge=1)
    max_steps: Annotated[Optional[int], none_for(-1)] = Field(
        None, ge=1, description="stop after this many optimiser steps; None (unset; -1 in an old file means the "
                                "same) = max_epochs decides")
    patience: int = Field(5, ge=1, description="early stopping: epochs without a val-loss improvement")
    batch_size: int = Field(64, ge=1)
    learning_rate: float = Field(1e-3, gt=0)
    weight_decay: float = Field(1e-5, ge=0)
    val_frac: float = Field(0.15, gt=0, lt=0.5)
    test_frac: float = Field(0.15, gt=0, lt=0.5)
    split_seed: int = Field(0, description="salt of the stable hash split; keep it fixed across retrains")
    min_samples: int = Field(20, ge=4, description="fewer labelled rows than this: no training")
    torch_threads: int = Field(2, ge=1, description="torch intra-op threads (the CI machine has 2 cores)")
    seed: int = 0
    tune_threshold: bool = Field(True, description="choose the P(fail) decision threshold on the validation split "
                                                   "(stored in the model)")
    # 0 is a real schedule here (a constant learning rate), not "none"
    lr_plateau_patience: int = Field(3, ge=0, description="divide the LR by 3.3 after this many epochs without "
                                                          "val-loss gain (0 = constant LR)")


class SurrogateSamplesConfig(Section):
    """``generate_samples``: random operating points labelled by the planner (training data)."""

    count: int = Field(200, ge=1, description="candidate points per generate_samples run")
    robots_min: int = Field(4, ge=1)
    robots_max: int = Field(20, ge=1)
    rate_min_mbps: float = Field(3.0, gt=0)
    rate_max_mbps: float = Field(15.0, gt=0)
    planner: Literal["cbs", "ecbs", "wcbs", "wecbs"] = Field(
        "wecbs", description="planner that labels samples (wireless ECBS: same validator, ~10x fewer time-outs than wcbs)")
    time_limit_s: float = Field(
        1.0, gt=0, description="planner time limit per labelling run; a time-out is recorded, never a training label")
    batch: int = Field(25, ge=1, description="candidates per parallel Prefect task")


# old flat [surrogate] key -> the key that replaces it (same meaning, same units)
LEGACY_KEYS: dict[str, str] = {
    **{k: f"mlflow.{k}" for k in ("tracking_uri", "artifact_root", "experiment_name", "model_name", "alias",
                                  "promote_metric")},
    "mlflow_port": "mlflow.port",
    **{k: f"surrogate.train.{k}" for k in SurrogateTrainConfig.model_fields},
    **{k: f"surrogate.model.{k}" for k in SurrogateModelConfig.model_fields},
    "gen_samples": "surrogate.samples.count",
    **{f"gen_{k}": f"surrogate.samples.{k}" for k in SurrogateSamplesConfig.model_fields if k != "count"},
}


class SurrogateConfig(Section):
    threshold: float = Field(0.5, ge=0, le=1, description="min predicted feasibility to send to the solver")
    screening: bool = Field(True, description="screen the search's candidates when a champion exists")
    model: SurrogateModelConfig = Field(default_factory=SurrogateModelConfig)
    train: SurrogateTrainConfig = Field(default_factory=SurrogateTrainConfig)
    samples: SurrogateSamplesConfig = Field(default_factory=SurrogateSamplesConfig)

    @model_validator(mode="before")
    @classmethod
    def _no_flat_keys(cls, data: Any) -> Any:
        # Why an error and not a silent mapping: [mlflow] is another section, and a file that sets
        # both the old and the new key would need a precedence rule nobody can see in the file.
        if isinstance(data, dict):
            old = [k for k in data if k in LEGACY_KEYS]
            if old:
                moved = ", ".join(f"surrogate.{k} -> {LEGACY_KEYS[k]}" for k in old)
                raise ValueError(f"[surrogate] was split; write instead: {moved} (docs/surrogate.md)")
        return data
