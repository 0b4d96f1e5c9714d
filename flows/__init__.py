"""App shell: Prefect flows, deployments, schedules and the ``lucid`` CLI."""
