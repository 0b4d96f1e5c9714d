"""A backend defined outside lucid_core, for the registry test: always asks for 7 robots at 3 Mbit/s."""

from __future__ import annotations


class SevenParser:
    name = "seven"

    @classmethod
    def from_config(cls, cfg_agent):
        return cls()

    def parse(self, text, state, repair=None):
        return {"schema": "check_point", "robots": 7, "rate_mbps": 3.0, "searched": None, "bounds": None,
                "relaxation_priority": ["reroute"], "scene": None, "scene_changed": False, "ambiguous": False,
                "conflicting": False, "injection_suspected": False, "explanation": "always seven"}
