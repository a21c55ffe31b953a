"""The worker's encoder: FOURRC_DEVICE and the checkpoint's pre-processing (on this CPU machine)."""

from __future__ import annotations

import numpy as np
import pydantic
import pytest
import torch

from fourrc.model import FourRC, ModelConfig
from fourrc.model.checkpoint import CheckpointInfo
from fourrc.model.latent import FrameLatent
from fourrc.model.preprocess import normalize
from fourrc.server.encode.encoder import ModelEncoder, resolve_device
from fourrc.server.settings import Settings


@pytest.fixture(scope="module")
def released_tiny():
    torch.manual_seed(0)
    config = ModelConfig(preset="4rc-tiny")
    return FourRC(config).eval(), CheckpointInfo(hash="h", format="random", preset="4rc-tiny", config=config)


@pytest.mark.skipif(torch.cuda.is_available(), reason="checks the CPU-only behaviour")
def test_device_auto_is_the_cpu_here_and_cuda_is_a_clear_error():
    assert resolve_device("auto") == "cpu" and resolve_device("cpu") == "cpu"
    with pytest.raises(RuntimeError, match="FOURRC_DEVICE=cuda, but torch sees no CUDA device"):
        resolve_device("cuda")
    assert Settings().device == "auto"
    with pytest.raises(pydantic.ValidationError):
        Settings(device="gpu")


def test_encoder_uses_the_released_preprocessing(released_tiny):
    model, info = released_tiny
    enc = ModelEncoder(model, info, device="auto")
    assert enc.device == "cpu" and enc.autocast is None
    assert (enc.preprocessing.resize, enc.preprocessing.normalization) == ("crop", "unit")
    rng = np.random.default_rng(0)
    raw = rng.integers(0, 256, (96, 128, 3), dtype=np.uint8)
    frame = enc.frame_transform(112)(raw)
    assert frame.shape == (84, 112, 3)
    frames = np.stack([frame, frame[::-1].copy()])
    encoded = enc.encode(frames, np.array([0.0, 0.5]), dtype="float32")
    first = FrameLatent.from_bytes(encoded.frames[0])
    assert first.time_token.shape == (4, 384) and first.image_size == (84, 112)
    # the pixels entered the network in [0, 1], as the released model expects
    direct = model.encode(torch.from_numpy(normalize(frames, "unit")), [0.0, 0.5])
    np.testing.assert_allclose(first.patch_tokens, direct.patch_tokens[0].numpy(), rtol=0, atol=0)
