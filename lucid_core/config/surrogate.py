"""FastConfigNet training and screening parameters; MLflow location; sample generation."""

from typing import Literal, Optional

from pydantic import Field

from lucid_core.config.base import Section


class SurrogateConfig(Section):
    # --- MLflow -------------------------------------------------------------------------------
    tracking_uri: Optional[str] = Field(None, description="MLflow tracking URI (unset: the SQLite file "
                                        "<pipeline.data_dir>/mlflow.db)")
    artifact_root: Optional[str] = Field(None, description="artifact location of a new experiment, local path or "
                                         "URI (unset: <pipeline.data_dir>/mlartifacts)")
    experiment_name: str = "fastconfignet"
    model_name: str = "fastconfignet"
    alias: str = Field("champion", description="registry alias screening loads: models:/<model_name>@<alias>")
    mlflow_port: int = Field(5000, ge=1, le=65535, description="`lucid mlflow` UI port (on 127.0.0.1)")
    promote_metric: Literal["test_loss", "f1", "accuracy", "auroc"] = Field(
        "test_loss", description="a challenger replaces the champion if better on this, on the same test split"
    )
    # --- screening ----------------------------------------------------------------------------
    threshold: float = Field(0.5, ge=0, le=1, description="min predicted feasibility to send to the solver")
    screening: bool = Field(True, description="screen the search's candidates when a champion exists")
    # --- training -----------------------------------------------------------------------------
    max_epochs: int = Field(30, ge=1)
    max_steps: int = Field(-1, ge=-1, description="stop after this many optimiser steps (-1 = epochs decide)")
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
    tune_threshold: bool = Field(True, description="choose the P(fail) decision threshold on the validation split (stored in the model)")
    lr_plateau_patience: int = Field(3, ge=0, description="divide the LR by 3.3 after this many epochs without val-loss gain (0 = constant LR)")
    # --- architecture -------------------------------------------------------------------------
    hidden: int = Field(16, ge=2, description="encoder width (16 keeps inference <= 5 ms/candidate)")
    cnn_channels: list[int] = Field(default_factory=lambda: [8, 16])
    gnn_layers: int = Field(2, ge=1)
    head_hidden: int = Field(32, ge=2)
    dropout: float = Field(0.1, ge=0, lt=1)
    global_skip: bool = Field(True, description="direct path from the global features to the logit")
    global_skip_hidden: int = Field(32, ge=0, description="width of the global path's hidden layer (0 = linear)")
    # --- generate_samples (training data) -----------------------------------------------------
    gen_samples: int = Field(200, ge=1, description="candidate points per generate_samples run")
    gen_robots_min: int = Field(4, ge=1)
    gen_robots_max: int = Field(20, ge=1)
    gen_rate_min_mbps: float = Field(3.0, gt=0)
    gen_rate_max_mbps: float = Field(15.0, gt=0)
    gen_planner: Literal["cbs", "ecbs", "wcbs", "wecbs"] = Field(
        "wecbs", description="planner that labels samples (wireless ECBS: same validator, ~10x fewer time-outs than wcbs)")
    gen_time_limit_s: float = Field(
        1.0, gt=0, description="planner time limit per labelling run; a time-out is recorded, never a training label")
    gen_batch: int = Field(25, ge=1, description="candidates per parallel Prefect task")
