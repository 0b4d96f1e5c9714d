"""Lake, data folders and Prefect pipeline settings."""

from typing import Optional

from pydantic import Field

from lucid_core.config.base import Section


class PipelineConfig(Section):
    data_dir: str = Field("data", description="the data folder: every path left unset below derives from it")
    lake_root: Optional[str] = Field(None, description="local path or object-store URI of the Delta Lake "
                                     "(unset: <data_dir>/lake)")
    lake_storage_options: dict[str, str] = Field(
        default_factory=dict, description="delta-rs storage options for an object-store lake: AWS_ENDPOINT_URL, "
        "AWS_ACCESS_KEY_ID, AWS_SECRET_ACCESS_KEY, AWS_REGION, AWS_ALLOW_HTTP, ... (docs/storage.md)"
    )
    store_timeout_s: float = Field(10.0, gt=0, description="time-out (s) to reach the object store of an s3:// lake; "
                                   "an unreachable store, refused keys or a missing bucket fail within it")
    inbox_dir: Optional[str] = Field(None, description="USD files dropped here are converted by the batch "
                                     "schedule (unset: <data_dir>/inbox)")
    convert_cron: str = "*/30 * * * *"
    retrain_cron: str = "0 2 * * *"
    report_cron: str = Field("30 3 * * *", description="cron of the nightly `report` flow (after the retrain)")
    server_host: str = "127.0.0.1"
    server_port: int = 4200
    task_retries: int = Field(2, ge=0, description="retries of tasks that can fail transiently")
    task_retry_delay_s: float = Field(2.0, ge=0)
