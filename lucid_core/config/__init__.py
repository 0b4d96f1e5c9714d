"""Every LUCID parameter, validated once (pydantic), loaded from ``conf/lucid.toml``.

Each section has its own module; ``LucidConfig`` composes them. Override any field from the
CLI with ``--set section.key=value`` (values are parsed as TOML, so ``--set rrm.k_init=3`` is an
int and ``--set radio.bs_positions='[[1,2,3]]'`` a list).
"""

from lucid_core.config.loader import DEFAULT_CONFIG_PATH, apply_overrides, load_config
from lucid_core.config.models import LucidConfig

__all__ = ["DEFAULT_CONFIG_PATH", "LucidConfig", "apply_overrides", "load_config"]
