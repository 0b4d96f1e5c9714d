"""Radio twin: BS layout, Sionna RT path-gain maps per BS, channel gains at robot positions.

``solver`` imports Dr.Jit/Mitsuba/Sionna lazily (after ``setup_drjit`` has set the LLVM library
from the config), so importing this package is cheap.
"""

from lucid_core.radio.bs_layout import auto_bs_layout, bs_layout, parse_bs
from lucid_core.radio.channel import SionnaChannel
from lucid_core.radio.radio_map import RadioMap

__all__ = ["RadioMap", "SionnaChannel", "auto_bs_layout", "bs_layout", "parse_bs"]
