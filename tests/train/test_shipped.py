"""The shipped checkpoint ``weights/fourrc-tiny`` is the default model, marked trained, and trained."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest
import torch

from fourrc.eval import metrics as M
from fourrc.model import default as default_mod
from fourrc.model.preprocess import normalize
from fourrc.synth import generate_scene
from fourrc.train.config import TrainConfig

SHIPPED = Path(__file__).resolve().parents[2] / "weights" / "fourrc-tiny"


@pytest.fixture(scope="module")
def shipped():
    mp = pytest.MonkeyPatch()
    mp.delenv("FOURRC_CHECKPOINT", raising=False)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)  # the UNTRAINED fallback warns: must not happen
            yield default_mod.load_default_model()
    finally:
        mp.undo()


def test_shipped_checkpoint_loads_as_the_default_and_is_marked_trained(shipped):
    model, info = shipped
    assert default_mod.default_checkpoint_path() == SHIPPED
    assert info.trained is True and info.format == "fourrc" and info.preset == "tiny"
    assert Path(info.path).resolve() == SHIPPED.resolve() and model.checkpoint_hash == info.hash
    assert model.has_motion and not model.training
    cfg = TrainConfig.load(SHIPPED / "train_config.yaml")
    assert info.config.default_resolution == cfg.default_resolution
    summary = json.loads((SHIPPED / "train_summary.json").read_text())
    assert summary["checkpoint_hash"] == info.hash and summary["weights_dtype"] == "float16"
    assert (SHIPPED / "model.safetensors").stat().st_size < 25 * 2**20


def test_shipped_model_predicts_better_depth_than_a_constant(shipped):
    model, info = shipped
    scene = generate_scene(990, 4, 84, 112)  # a held-out seed (< 1_000_000)
    with torch.no_grad():
        latent = model.encode(torch.from_numpy(normalize(scene.rgb)), torch.from_numpy(scene.times))
        depth = model.decode_geometry(latent)["depth"].numpy()
    gt = np.where(scene.object_id >= 0, scene.depth, 0.0)
    ours = M.depth_metrics(depth, gt, alignment="scale")
    const = M.depth_metrics(np.ones_like(depth), gt, alignment="scale")
    assert np.isfinite(depth).all() and ours.abs_rel < 0.8 * const.abs_rel
