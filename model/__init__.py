"""fourrc.model: the 4RC network in PyTorch, the latent F, checkpoints, pre-processing, ``predict``.

Names are exported lazily (module ``__getattr__``) so that ``import fourrc.model.latent`` or
``fourrc.model.presets`` does not import torch::

    from fourrc.model import FourRC, ModelConfig, PRESETS, load_checkpoint, save_checkpoint
"""

from __future__ import annotations

import importlib
from typing import Any

# public name -> submodule that defines it
_EXPORTS: dict[str, str] = {
    "FourRC": "fourrc",
    "MotionUnavailableError": "fourrc",
    "ModelConfig": "config",
    "PRESETS": "presets",
    "Preset": "presets",
    "get_preset": "presets",
    "load_checkpoint": "checkpoint",
    "save_checkpoint": "checkpoint",
    "CheckpointInfo": "checkpoint",
    "CheckpointError": "checkpoint",
    "load_default_model": "default",
    "default_checkpoint_path": "default",
    "preprocess_frames": "preprocess",
    "processed_size": "preprocess",
    "FrameLatent": "latent",
    "VideoLatent": "latent",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    mod = _EXPORTS.get(name)
    if mod is None:
        raise AttributeError(f"module 'fourrc.model' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{mod}"), name)
    globals()[name] = value  # cache
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
