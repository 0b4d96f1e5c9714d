"""``LucidConfig``: the one config object that flows through LUCID."""

from pydantic import Field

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


class LucidConfig(Section):
    rrm: RrmConfig = Field(default_factory=RrmConfig)
    planner: PlannerConfig = Field(default_factory=PlannerConfig)
    nav: NavConfig = Field(default_factory=NavConfig)
    scene: SceneConfig = Field(default_factory=SceneConfig)
    radio: RadioConfig = Field(default_factory=RadioConfig)
    problem: ProblemConfig = Field(default_factory=ProblemConfig)
    agent: AgentConfig = Field(default_factory=AgentConfig)
    surrogate: SurrogateConfig = Field(default_factory=SurrogateConfig)
    pipeline: PipelineConfig = Field(default_factory=PipelineConfig)
    eval: EvalConfig = Field(default_factory=EvalConfig)
