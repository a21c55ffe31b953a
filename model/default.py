"""The default model: the shipped checkpoint, or an UNTRAINED seeded ``tiny`` model until one ships.

``default_checkpoint_path()``: ``$FOURRC_CHECKPOINT`` if set, else ``<repo>/weights/fourrc-tiny``
(located relative to this source file) if it exists, else None.
"""

from __future__ import annotations

import logging
import os
import warnings
from pathlib import Path

import torch

log = logging.getLogger("fourrc.model")

ENV_VAR = "FOURRC_CHECKPOINT"
SHIPPED = Path(__file__).resolve().parents[1] / "weights" / "fourrc-tiny"
RANDOM_SEED = 0
UNTRAINED_WARNING = (
    f"fourrc: no trained checkpoint found (not at {SHIPPED}: a wheel install carries none; set "
    "FOURRC_CHECKPOINT to a checkpoint folder, e.g. a checkout's weights/fourrc-tiny); "
    "using a 'tiny' model with seeded RANDOM weights. It is UNTRAINED: its depth, cameras and "
    "motion are meaningless."
)


def default_checkpoint_path() -> Path | None:
    env = os.environ.get(ENV_VAR)
    if env:
        return Path(env)
    return SHIPPED if SHIPPED.is_dir() else None


def random_model(preset: str = "tiny", seed: int = RANDOM_SEED):
    """A model with seeded random weights (same weights on every machine for a seed) and its
    ``CheckpointInfo`` (format "random", ``trained=False``)."""
    from .checkpoint import CheckpointInfo, missing_parts, state_hash
    from .config import ModelConfig
    from .fourrc import FourRC

    devices = []  # fork_rng without touching CUDA state
    with torch.random.fork_rng(devices=devices):
        torch.manual_seed(seed)
        config = ModelConfig(preset=preset)
        model = FourRC(config).eval()
    info = CheckpointInfo(
        hash=state_hash(model, config),
        format="random",
        preset=preset,
        config=config,
        missing_parts=missing_parts(config),
        path=None,
        trained=False,
    )
    model.checkpoint_hash = info.hash
    return model, info


def load_default_model(device: str | torch.device = "cpu"):
    """``(FourRC, CheckpointInfo)``: the checkpoint at :func:`default_checkpoint_path`, else the
    seeded random ``tiny`` model with a loud warning (``info.trained is False``)."""
    from .checkpoint import load_checkpoint

    path = default_checkpoint_path()
    if path is not None:
        return load_checkpoint(path, device=device)
    log.warning(UNTRAINED_WARNING)
    warnings.warn(UNTRAINED_WARNING, RuntimeWarning, stacklevel=2)
    model, info = random_model()
    return model.to(device), info
