"""RRM validator parameters (paper Sec. III-A, Alg. 1). Units: Hz, W/Hz, bit/s."""

from typing import Literal

from pydantic import Field

from lucid_core.config.base import Section


class RrmConfig(Section):
    bandwidth_hz: float = Field(20e6, gt=0, description="B: bandwidth of each BS, Hz")
    rho_max: float = Field(1e-8, gt=0, description="PSD cap per robot, W/Hz (1e-8 W/Hz = 23 dBm over 20 MHz)")
    noise_psd: float = Field(2e-20, gt=0, description="N0: noise PSD incl. noise figure, W/Hz (-167 dBm/Hz)")
    k_init: int = Field(5, ge=0, description="random-restart association seeds besides the strongest-link one")
    l_max: int = Field(50, ge=0, description="maximum one-user reassignment moves")
    method: Literal["alternating", "paper"] = Field(
        "alternating",
        description="'paper': seeds judged on equal bandwidth as Alg. 1 writes; "
        "'alternating': alternate Lambert-W bandwidth and power steps before declaring a seed infeasible",
    )
    seed: int = 0
