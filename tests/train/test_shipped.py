"""The shipped checkpoint ``weights/fourrc-tiny`` is the default model, marked trained, and trained."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest
import torch
from support import readme_block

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


EVAL_JSON = SHIPPED / "eval.json"


def test_model_card_eval_table_is_the_shipped_checkpoints_evaluation(shipped):
    """The model card's table is ``fourrc eval``'s table of ``eval.json``, which belongs to this
    checkpoint and covers at least 20 held-out scenes."""
    from fourrc.eval.evaluate import markdown_table

    _, info = shipped
    result = json.loads(EVAL_JSON.read_text())
    assert result["checkpoint"]["hash"] == info.hash and result["checkpoint"]["path"] == "weights/fourrc-tiny"
    seeds = result["settings"]["seeds"]
    assert len(seeds) >= 20 and max(seeds) < 1_000_000  # held out: training scene seeds are >= 1e6
    assert markdown_table(result) in readme_block("eval-table", "weights/fourrc-tiny/README.md")


def test_shipped_evaluation_reproduces_on_a_scene(shipped):
    """Re-running the evaluation of one scene gives eval.json's numbers for it (the table is not stale)."""
    from fourrc.eval.evaluate import EvalSettings, evaluate

    model, _ = shipped
    result = json.loads(EVAL_JSON.read_text())
    s = result["settings"]
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # eval.json was made with --threads 1 (float sums depend on the split)
    seed = s["seeds"][0]
    try:
        again = evaluate(
            model,
            EvalSettings(
                seeds=[seed],
                frames=s["frames"],
                resolution=s["resolution"],
                tracks=s["tracks"],
                ransac_seed=s["ransac_seed"],
                methods=("model",),
                scene_options=s["scene_options"],
            ),
        )
    finally:
        torch.set_num_threads(threads)
    recorded = result["scenes"][0]["model"]
    fresh = again["scenes"][0]["model"]
    # The depth family's scale is CUT3R's Weiszfeld L1 fit, whose 1/|residual| weights amplify
    # float-level differences between CPU kernels: 1.3e-3 relative in sq_rel (8e-4 in the scale)
    # on an AVX2-only machine against the one that wrote eval.json.  A stale table is off by far more.
    rel = {"depth": 1e-2, "pose": 1e-3, "sparse_global": 1e-3, "dense_global": 1e-3}
    for family, tol in rel.items():
        for key, value in recorded[family].items():
            if isinstance(value, float) and np.isfinite(value):
                assert fresh[family][key] == pytest.approx(value, rel=tol, abs=1e-6), (family, key)


@pytest.mark.parametrize(
    "committed, shipped_as", [("tiny-s1", "stage1"), ("tiny-s2", "stage2"), ("tiny-s3", "stage3"), ("tiny", "train")]
)
def test_committed_configs_are_the_configs_the_shipped_stages_ran(committed, shipped_as):
    """configs/ reproduces the shipped checkpoint: each stage's committed config equals the config it
    ran with, but for the run name and the init_from path (the runs were named differently)."""
    from dataclasses import asdict

    ran = asdict(TrainConfig.load(SHIPPED / f"{shipped_as}_config.yaml"))
    ours = asdict(TrainConfig.load(SHIPPED.parents[1] / "configs" / f"{committed}.yaml"))
    assert ours["name"] == committed
    assert (ours["init_from"] is None) == (ran["init_from"] is None)
    for d in (ran, ours):
        d.pop("name"), d.pop("init_from")
    assert ours == ran
    summary = json.loads((SHIPPED / f"{shipped_as}_summary.json").read_text())
    assert summary["steps"] == ran["steps"] and summary["skipped_steps"] == 0
