"""Lake, data folders and Prefect pipeline settings."""

from pydantic import Field

from lucid_core.config.base import Section


class PipelineConfig(Section):
    data_dir: str = "data"
    lake_root: str = Field("data/lake", description="local path or object-store URI of the Delta Lake")
    inbox_dir: str = "data/inbox"
    convert_cron: str = "*/30 * * * *"
    retrain_cron: str = "0 2 * * *"
    server_host: str = "127.0.0.1"
    server_port: int = 4200
