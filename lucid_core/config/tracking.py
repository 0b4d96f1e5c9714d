"""``[mlflow]``: where FastConfigNet runs and registered models live, and the promotion rule.

A section of its own (it used to sit in ``[surrogate]``): the tracking store is infrastructure,
shared by training, the nightly retrain, screening and ``lucid mlflow``, whereas ``[surrogate]``
describes the model itself. Paths left unset derive from ``pipeline.data_dir`` (``LucidConfig``).
"""

from typing import Literal, Optional

from pydantic import Field

from lucid_core.config.base import Section


class MlflowConfig(Section):
    tracking_uri: Optional[str] = Field(None, description="MLflow tracking URI (unset: the SQLite file "
                                        "<pipeline.data_dir>/mlflow.db)")
    artifact_root: Optional[str] = Field(None, description="artifact location of a new experiment, local path or "
                                         "URI (unset: <pipeline.data_dir>/mlartifacts)")
    experiment_name: str = "fastconfignet"
    model_name: str = Field("fastconfignet", description="registered model name")
    alias: str = Field("champion", description="registry alias screening loads: models:/<model_name>@<alias>")
    port: int = Field(5000, ge=1, le=65535, description="`lucid mlflow` UI / server port (on 127.0.0.1)")
    backend_store_uri: Optional[str] = Field(None, description="SQL store of `lucid mlflow --server`: a SQLAlchemy "
                                             "URL (unset: tracking_uri when it is not an http(s) URL, so the server "
                                             "serves the store the local commands use; else the SQLite file "
                                             "<pipeline.data_dir>/mlflow.db)")
    s3_endpoint_url: Optional[str] = Field(None, description="S3 endpoint of an s3:// artifact_root "
                                           "(MLFLOW_S3_ENDPOINT_URL; unset: the lake's AWS_ENDPOINT_URL)")
    timeout_s: float = Field(10.0, gt=0, description="time-out (s) to reach an http(s) tracking server; an "
                             "unreachable server fails within it")
    # the promotion rule sits with the alias it moves, not with training: a retrain only proposes
    promote_metric: Literal["test_loss", "f1", "accuracy", "auroc"] = Field(
        "test_loss", description="a challenger replaces the champion if better on this, on the same test split"
    )
