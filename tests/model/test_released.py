"""The released 4RC design: parity with the official code, its checkpoint layout, its pre-processing.

The parity tests run the official code (``tests/reference.py``: a subprocess in its own venv);
the others need only fourrc.
"""

from __future__ import annotations

import json
import subprocess
import textwrap

import numpy as np
import pytest
import torch
from reference import compare_module, oracle

from fourrc.model import FourRC, ModelConfig, load_checkpoint
from fourrc.model.checkpoint import CheckpointError, save_released_checkpoint
from fourrc.model.preprocess import normalize, processed_size, resize_frame, spec_for


@pytest.fixture(scope="module")
def tiny_released(tmp_path_factory):
    """A seeded random 4rc-tiny written in the released layout."""
    torch.manual_seed(3)
    model = FourRC(ModelConfig(preset="4rc-tiny")).eval()
    with torch.no_grad():  # adaLN-Zero and the like start at zero: give every weight a value
        for p in model.parameters():
            p.add_(0.05 * torch.randn_like(p))
    directory = tmp_path_factory.mktemp("released") / "ckpt"
    save_released_checkpoint(model, directory)
    return model, directory


# ------------------------------------------------------------------------------ the oracle


def test_small_matches_the_official_forward(tmp_path):
    """fourrc on an official-layout checkpoint equals Arc.forward (3 views, non-square, source 1)."""
    ref, py = oracle()
    diffs = compare_module().compare(ref, py, "small", views=3, height=70, width=98, query=1, seed=5, workdir=tmp_path)
    assert set(diffs) == {
        "depth",
        "depth_conf",
        "rays",
        "ray_conf",
        "intrinsics",
        "extrinsics",
        "points",
        "motion",
        "motion_conf",
    }
    assert max(diffs.values()) <= 1e-4, diffs
    ckpt = tmp_path / "checkpoint"
    assert json.loads((ckpt / "config.json").read_text())["motion_decoder_depth"] == 4
    _, info = load_checkpoint(ckpt)
    assert (info.format, info.preset, info.config.camera_encoder) == ("4rc", "4rc-small", False)


_OFFICIAL_LOAD = textwrap.dedent(
    """
    import sys, numpy as np
    sys.path.insert(0, sys.argv[1] + "/upstream")
    from arc.dust3r.utils.image import load_images
    views = load_images(sys.argv[3:], size=int(sys.argv[2]), patch_size=14, verbose=False)
    np.savez(sys.argv[2] + ".npz", *[(v["img"][0].numpy() + 1) / 2 for v in views])
    """
)


def test_preprocessing_equals_the_official_load_images(tmp_path):
    """Pillow resize + centre crop exactly as the official ``load_images(size=512, patch_size=14)``:
    a landscape, a portrait and a square frame (cropped to 4:3), shrunk and enlarged."""
    from PIL import Image

    ref, py = oracle()
    rng = np.random.default_rng(0)
    frames = [rng.integers(0, 256, (h, w, 3), dtype=np.uint8) for h, w in ((300, 500), (700, 400), (600, 600))]
    paths = []
    for k, f in enumerate(frames):
        paths.append(str(tmp_path / f"f{k}.png"))
        Image.fromarray(f).save(paths[-1])
    script = tmp_path / "load.py"
    script.write_text(_OFFICIAL_LOAD)
    size = 512
    subprocess.run([py, str(script), str(ref), str(size), *paths], check=True, cwd=tmp_path, capture_output=True)
    with np.load(tmp_path / f"{size}.npz") as official:
        for k, f in enumerate(frames):
            theirs = official[f"arr_{k}"]
            ours = normalize(resize_frame(f, size, "crop")[None], "unit")[0]
            assert ours.shape == theirs.shape == (3, *processed_size(*f.shape[:2], size, "crop"))
            np.testing.assert_allclose(ours, theirs, atol=1e-6)


# ------------------------------------------------------------------------------ fourrc only


def test_released_layout_round_trips_and_is_recognised(tiny_released):
    model, directory = tiny_released
    keys = json.loads((directory / "config.json").read_text())
    assert keys["track_head_activation"] == "inv_log" and "format" not in keys
    loaded, info = load_checkpoint(directory)
    assert (info.format, info.preset, info.missing_parts) == ("4rc", "4rc-tiny", [])
    x = torch.rand(3, 3, 56, 70)
    a = model(x, [0.0, 0.5, 1.0], motion_source=1)
    b = loaded(x, [0.0, 0.5, 1.0], motion_source=1)
    for k in ("depth", "points", "extrinsics", "motion"):
        torch.testing.assert_close(a[k], b[k], rtol=0, atol=0)
    # the released design has one learned time token: timestamps do not change anything
    c = loaded(x, [0.0, 10.0, 20.0], motion_source=1)
    torch.testing.assert_close(c["motion"], b["motion"], rtol=0, atol=0)


def _copy(directory, tmp_path, edit_weights=None, edit_config=None):
    from safetensors.torch import load_file, save_file

    out = tmp_path / "edited"
    out.mkdir()
    sd = load_file(str(directory / "model.safetensors"))
    cfg = json.loads((directory / "config.json").read_text())
    if edit_weights:
        edit_weights(sd)
    if edit_config:
        edit_config(cfg)
    save_file(sd, str(out / "model.safetensors"))
    (out / "config.json").write_text(json.dumps(cfg))
    return out


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda sd: sd.pop("track_head.scratch.output_conv2.2.weight"),
            "missing keys: track_head.scratch.output_conv2.2.weight",
        ),
        (
            lambda sd: sd.update({"motion_decoder.extra.weight": torch.zeros(2)}),
            "unexpected keys: motion_decoder.extra.weight",
        ),
        (
            lambda sd: sd.update({"cam_dec.fc_t.bias": torch.zeros(4)}),
            "mis-shaped keys: cam_dec.fc_t.bias (4,) (model: (3,))",
        ),
        (lambda sd: sd.update({"backbone.pretrained.cls_token": torch.zeros(1, 1, 200)}), "width 200 with 10 blocks"),
    ],
)
def test_bad_weights_are_errors_that_name_the_key(tiny_released, tmp_path, edit, message):
    bad = _copy(tiny_released[1], tmp_path, edit_weights=edit)
    with pytest.raises(CheckpointError, match=message.replace("(", r"\(").replace(")", r"\)")):
        load_checkpoint(bad)


def test_an_unsupported_released_config_is_an_error(tiny_released, tmp_path):
    bad = _copy(tiny_released[1], tmp_path, edit_config=lambda c: c.update(motion_decoder_depth=2))
    with pytest.raises(CheckpointError, match="motion_decoder_depth=2"):
        load_checkpoint(bad)


def test_hf_spec_reads_the_hub_cache_offline(tiny_released, tmp_path, monkeypatch):
    """``hf:Luo-Yihang/4RC`` with no network: read from huggingface_hub's cache layout
    (models--OWNER--NAME/refs/main -> snapshots/<commit>/)."""
    import shutil

    commit = "a08ca0a" + "0" * 33
    repo = tmp_path / "hub" / "models--Luo-Yihang--4RC"
    snap = repo / "snapshots" / commit
    snap.mkdir(parents=True)
    for name in ("config.json", "model.safetensors"):
        shutil.copy(tiny_released[1] / name, snap / name)
    (repo / "refs").mkdir()
    (repo / "refs" / "main").write_text(commit)
    monkeypatch.setenv("HF_HUB_CACHE", str(tmp_path / "hub"))
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    _, info = load_checkpoint("hf:Luo-Yihang/4RC")
    assert (info.format, info.preset) == ("4rc", "4rc-tiny") and info.path == str(snap)
    with pytest.raises(
        CheckpointError, match="hf:Luo-Yihang/4RC_geofinetune: not reachable and not in the huggingface_hub cache"
    ):
        load_checkpoint("hf:Luo-Yihang/4RC_geofinetune")


def test_preprocessing_rules_per_design():
    released = spec_for(ModelConfig(preset="4rc-small"))
    assert (released.name, released.resize, released.normalization, released.resolution, released.max_frames) == (
        "4rc",
        "crop",
        "unit",
        512,
        30,
    )
    assert spec_for(ModelConfig(preset="tiny", default_resolution=112)).to_dict() == {
        "name": "da3",
        "resize": "round",
        "normalization": "imagenet",
        "resolution": 112,
        "max_frames": None,
    }
    # the official crop: 1080p -> 288x512 -> 280x504; a square frame keeps 3/4 of its height
    assert processed_size(1080, 1920, 512, "crop") == (280, 504)
    assert processed_size(600, 600, 512, "crop") == (378, 504)
    assert processed_size(1080, 1920, 504, "round") == (280, 504)
    x = np.full((1, 28, 28, 3), 255, np.uint8)
    assert normalize(x, "unit").max() == 1.0 and normalize(x, "imagenet").max() > 2.0
