"""Fixtures of the export tests: tiny FourRC models with randomised heads, exported ONCE per session.

Exports are slow (dynamo tracing takes tens of seconds per head on 2 cores), so every export is a
session-scoped fixture written under pytest's tmp dirs:

- ``fp32_export``: the full tiny model (geometry, camera, motion) through ``ensure_export``;
- ``fp16_export``: the same model, ``fp16=True``, through ``ensure_export`` (same cache);
- ``da3_export``: a geometry-only (DA3-style: no time token, no motion head) checkpoint saved to
  disk and exported with the ``fourrc heads`` command.

Head weights: the default initialisation plus seeded N(0, 0.05) noise on *every* parameter, so the
zero-initialised adaLN-Zero modulation / gates and the zeroed ΔP rows of the motion head are
non-zero and the time conditioning is really exercised; the camera decoder's FoV bias is set to
1.2 rad so that the decoded focal lengths are in a realistic range (a ReLU-clamped FoV of 0 gives
focal lengths of ~1e7 px).  Outputs then have magnitudes ~0.1-40 (see ``test_parity``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

torch.set_num_threads(2)

NOISE_STD = 0.05
FOV_BIAS = 1.2
SEED = 1234


def randomise_heads(model, seed: int = SEED, std: float = NOISE_STD) -> None:
    gen = torch.Generator().manual_seed(seed)
    heads = [model.geometry_head] + ([model.motion_head] if model.motion_head is not None else [])
    with torch.no_grad():
        for head in heads:
            for p in head.parameters():
                p.add_(torch.randn(p.shape, generator=gen) * std)
        model.geometry_head.camera.fc_fov[0].bias.fill_(FOV_BIAS)


def build_model(motion: bool = True, seed: int = SEED):
    """A tiny ``FourRC`` (``motion=False``: DA3-style, geometry only) and its ``CheckpointInfo``."""
    from fourrc.model import CheckpointInfo, FourRC, ModelConfig
    from fourrc.model.checkpoint import missing_parts, state_hash

    torch.manual_seed(seed)
    config = ModelConfig(preset="tiny", time_token=motion, motion_head=motion)
    model = FourRC(config).eval()
    randomise_heads(model, seed)
    info = CheckpointInfo(
        hash=state_hash(model, config),
        format="random",
        preset="tiny",
        config=config,
        missing_parts=missing_parts(config),
        trained=False,
    )
    return model, info


@pytest.fixture(scope="session")
def tiny_model():
    return build_model(motion=True)


@pytest.fixture(scope="session")
def export_cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("export-cache")


@pytest.fixture(scope="session")
def fp32_export(tiny_model, export_cache) -> Path:
    from fourrc.export import ensure_export

    model, info = tiny_model
    return ensure_export(model, info, export_cache)


@pytest.fixture(scope="session")
def fp16_export(tiny_model, export_cache) -> Path:
    from fourrc.export import ensure_export

    model, info = tiny_model
    return ensure_export(model, info, export_cache, fp16=True)


@pytest.fixture(scope="session")
def heads(fp32_export, tiny_model):
    from fourrc.export import load_heads

    return load_heads(fp32_export, checkpoint_hash=tiny_model[1].hash, threads=2)


@pytest.fixture(scope="session")
def da3_checkpoint(tmp_path_factory):
    """A geometry-only checkpoint on disk: ``(path, model as loaded, CheckpointInfo)``."""
    from fourrc.model.checkpoint import load_checkpoint, save_checkpoint

    model, _ = build_model(motion=False, seed=SEED + 1)
    path = tmp_path_factory.mktemp("da3-ckpt") / "ckpt"
    save_checkpoint(model, path)
    loaded, info = load_checkpoint(path)
    return path, loaded, info


@pytest.fixture(scope="session")
def da3_export(da3_checkpoint, tmp_path_factory) -> Path:
    from fourrc.cli import main

    path, _, _ = da3_checkpoint
    out = tmp_path_factory.mktemp("da3-export") / "heads"
    assert main(["heads", "--checkpoint", str(path), "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="session")
def heads16(fp16_export, tiny_model):
    from fourrc.export import load_heads

    return load_heads(fp16_export, checkpoint_hash=tiny_model[1].hash, threads=2)


@pytest.fixture(scope="session")
def make_latents():
    return latents


def latents(batch: int, h: int, w: int, feature_dim: int = 384, seed: int = 0) -> dict[str, np.ndarray]:
    """Seeded standard-normal stand-ins for cached latent records (fp32); the ``make_latents``
    fixture."""
    rng = np.random.default_rng(seed)
    f = lambda *s: rng.standard_normal(s).astype(np.float32)  # noqa: E731
    return {
        "patch_tokens": f(batch, 4, h, w, feature_dim),
        "camera_token": f(batch, feature_dim),
        "target_tokens": f(batch, 4, h, w, feature_dim),
        "target_time_token": f(batch, 4, feature_dim),
    }
