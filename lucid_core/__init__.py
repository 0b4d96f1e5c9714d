"""LUCID core library: plain Python (numpy, scipy, torch); never imports Prefect.

Packages, in data-flow order: ``config``, ``scene``, ``radio``, ``nav``, ``rrm``,
``planning``, ``problem``, ``agent``, ``lake``, ``surrogate``, ``eval``.
"""

__version__ = "0.1.0"
