"""Prefect tasks: thin wrappers around ``lucid_core`` calls with content-hash cache keys."""
