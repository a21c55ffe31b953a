"""The deployment-wide figures /metrics reads from the shared stores at scrape time."""

from __future__ import annotations

from types import SimpleNamespace

from prometheus_client import CollectorRegistry, generate_latest

from fourrc.server.metrics import SharedStateCollector


def _scrape(snapshot) -> str:
    registry = CollectorRegistry()
    registry.register(SharedStateCollector(SimpleNamespace(shared_snapshot=snapshot)))
    return generate_latest(registry).decode()


def test_a_counter_that_could_not_be_read_is_absent_not_zero():
    """Prometheus takes a counter that drops to 0 for a reset: while Redis is down the
    deployment-wide encoder counter must be left out, not reported as 0."""
    assert "fourrc_encoder_runs_total 42.0" in _scrape({"encoder_runs": 42, "queue_depth": 1})
    down = _scrape({})
    assert "fourrc_encoder_runs" not in down and "fourrc_queue_depth" not in down
