"""``LucidConfig``: the one config object that flows through LUCID."""

from pathlib import PurePosixPath

from pydantic import Field, model_validator

from lucid_core.config.agent import AgentConfig
from lucid_core.config.base import Section
from lucid_core.config.nav import NavConfig
from lucid_core.config.pipeline import PipelineConfig
from lucid_core.config.evaluation import EvalConfig
from lucid_core.config.planner import PlannerConfig
from lucid_core.config.problem import ProblemConfig
from lucid_core.config.radio import RadioConfig
from lucid_core.config.rrm import RrmConfig
from lucid_core.config.scene import SceneConfig
from lucid_core.config.surrogate import SurrogateConfig
from lucid_core.config.tracking import MlflowConfig


class LucidConfig(Section):
    rrm: RrmConfig = Field(default_factory=RrmConfig)
    planner: PlannerConfig = Field(default_factory=PlannerConfig)
    nav: NavConfig = Field(default_factory=NavConfig)
    scene: SceneConfig = Field(default_factory=SceneConfig)
    radio: RadioConfig = Field(default_factory=RadioConfig)
    problem: ProblemConfig = Field(default_factory=ProblemConfig)
    agent: AgentConfig = Field(default_factory=AgentConfig)
    surrogate: SurrogateConfig = Field(default_factory=SurrogateConfig)
    mlflow: MlflowConfig = Field(default_factory=MlflowConfig)
    pipeline: PipelineConfig = Field(default_factory=PipelineConfig)
    eval: EvalConfig = Field(default_factory=EvalConfig)

    @model_validator(mode="after")
    def _derive_paths(self) -> "LucidConfig":
        """Every data path left unset derives from ``pipeline.data_dir`` (one place to move the data:
        ``--set pipeline.data_dir=...`` moves the lake, caches, inbox and MLflow store with it)."""
        root = self.pipeline.data_dir

        def under(*parts: str) -> str:
            return str(PurePosixPath(root, *parts))

        derived = [(self.pipeline, "lake_root", under("lake")), (self.pipeline, "inbox_dir", under("inbox")),
                   (self.radio, "drjit_cache_dir", under("drjit_cache")),
                   (self.scene, "tag_cache_dir", under("cache", "tags")),
                   (self.mlflow, "tracking_uri", "sqlite:///" + under("mlflow.db")),
                   (self.mlflow, "artifact_root", under("mlartifacts"))]
        for section, key, value in derived:
            if getattr(section, key) in (None, ""):
                setattr(section, key, value)
        if not self.mlflow.backend_store_uri:  # the server serves the store the local commands use
            t = self.mlflow.tracking_uri
            self.mlflow.backend_store_uri = "sqlite:///" + under("mlflow.db") if t.startswith(("http:", "https:")) else t
        return self
