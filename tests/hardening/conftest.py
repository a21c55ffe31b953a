"""Fixtures of the hardening tests (issue 7): auth and tenants, limits, faults, fuzzing."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # hardening_support

from support import write_synthetic_video


@pytest.fixture(scope="session")
def short_video(tmp_path_factory) -> Path:
    """3 frames at 12 fps (0.17 s), 96 x 128."""
    return write_synthetic_video(tmp_path_factory.mktemp("short") / "short.mp4", seed=11, frames=3)
