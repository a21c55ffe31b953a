"""Checkpoints: our format round trip (fp32 / fp16), DA3 any-view format (key layout with the
`model.` prefix and the de-duplicated shared aux LayerNorm), strict key errors, default model."""

from __future__ import annotations

import json
import warnings

import pytest
import torch
from safetensors.torch import load_file, save_file

from fourrc.model import CheckpointError, FourRC, ModelConfig, MotionUnavailableError, load_checkpoint, save_checkpoint
from fourrc.model import default as default_mod
from fourrc.model.checkpoint import convert_da3_state_dict

H, W = 28, 42
TS = torch.tensor([0.0, 0.5, 1.0], dtype=torch.float64)
AUX_LN = "geometry_head.dpt.scratch.output_conv2_aux.{}.2.weight"


def _randomise(model: torch.nn.Module, seed: int) -> torch.nn.Module:
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        seen = set()
        for _, p in model.named_parameters():  # shared parameters once
            if id(p) not in seen:
                seen.add(id(p))
                p.add_(0.05 * torch.randn(p.shape, generator=g))
    return model.eval()


@pytest.fixture(scope="module")
def images() -> torch.Tensor:
    return torch.randn(3, 3, H, W, generator=torch.Generator().manual_seed(0))


@pytest.fixture(scope="module")
def tiny() -> FourRC:
    torch.manual_seed(0)
    return _randomise(FourRC(ModelConfig(preset="tiny", default_resolution=252)), 1)


# ---------------------------------------------------------------------------------- our format


def test_round_trip_identical_outputs_and_stable_hash(tmp_path, tiny, images):
    saved = save_checkpoint(tiny, tmp_path / "ck")
    meta = json.loads((tmp_path / "ck" / "config.json").read_text())
    assert meta["format"] == "fourrc" and meta["version"] == 1 and meta["model"]["preset"] == "tiny"
    stored = load_file(str(tmp_path / "ck" / "model.safetensors"))
    # the shared aux LayerNorm is stored once, under level 0's name (like DA3's files)
    assert AUX_LN.format(0) in stored and AUX_LN.format(3) not in stored
    model, info = load_checkpoint(tmp_path / "ck")
    assert info.format == "fourrc" and info.preset == "tiny" and info.missing_parts == [] and info.trained
    assert info.config.default_resolution == 252
    assert info.hash == saved.hash == load_checkpoint(tmp_path / "ck")[1].hash and len(info.hash) == 64
    assert model.checkpoint_hash == info.hash and not model.training
    a = tiny(images, TS, motion_source=0)
    b = model(images, TS, motion_source=0)
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert model.encode(images, TS).model_hash == info.hash
    # other weights -> other hash
    other = _randomise(FourRC(ModelConfig(preset="tiny", default_resolution=252)), 2)
    assert save_checkpoint(other, tmp_path / "other").hash != info.hash


def _rewrite_header(src, dst, metadata: dict) -> None:
    """``src`` with its header's tensor entries in reverse order and other ``__metadata__``: the
    same tensors, other bytes (what two writers, or two saves of the same weights, produce)."""
    import shutil
    import struct

    raw = (src / "model.safetensors").read_bytes()
    (size,) = struct.unpack("<Q", raw[:8])
    header = json.loads(raw[8 : 8 + size])
    header.pop("__metadata__", None)
    new = json.dumps({"__metadata__": metadata, **dict(reversed(list(header.items())))}).encode()
    new += b" " * (-len(new) % 8)
    shutil.copytree(src, dst)
    (dst / "model.safetensors").write_bytes(struct.pack("<Q", len(new)) + new + raw[8 + size :])


def test_hash_is_of_the_tensors_not_the_file_header(tmp_path, tiny):
    saved = save_checkpoint(tiny, tmp_path / "ck")
    _rewrite_header(tmp_path / "ck", tmp_path / "reordered", {"written_by": "another tool"})
    a = (tmp_path / "ck" / "model.safetensors").read_bytes()
    b = (tmp_path / "reordered" / "model.safetensors").read_bytes()
    assert a != b
    assert load_checkpoint(tmp_path / "reordered")[1].hash == saved.hash
    # one changed value is another hash
    stored = load_file(str(tmp_path / "ck" / "model.safetensors"))
    name = sorted(stored)[0]
    stored[name] = stored[name].clone()
    stored[name].view(-1)[0] += 1.0
    (tmp_path / "changed").mkdir()
    (tmp_path / "changed" / "config.json").write_text((tmp_path / "ck" / "config.json").read_text())
    save_file(stored, str(tmp_path / "changed" / "model.safetensors"))
    assert load_checkpoint(tmp_path / "changed")[1].hash != saved.hash


def test_fp16_storage_loads_into_fp32(tmp_path, tiny, images):
    s32 = save_checkpoint(tiny, tmp_path / "f32")
    s16 = save_checkpoint(tiny, tmp_path / "f16", dtype=torch.float16)
    size = lambda d: (tmp_path / d / "model.safetensors").stat().st_size  # noqa: E731
    assert size("f16") < 0.55 * size("f32")
    assert load_file(str(tmp_path / "f16" / "model.safetensors"))["encoder.pos_embed"].dtype == torch.float16
    model, info = load_checkpoint(tmp_path / "f16")
    assert info.hash == s16.hash != s32.hash
    assert all(p.dtype == torch.float32 for p in model.parameters())
    # exactly the fp16-rounded weights
    ref = tiny.state_dict()
    for k, v in model.state_dict().items():
        assert torch.equal(v, ref[k].half().float()), k
    torch.testing.assert_close(model(images, TS)["depth"], tiny(images, TS)["depth"], rtol=2e-2, atol=0)


def test_strict_keys_give_clear_errors(tmp_path, tiny):
    save_checkpoint(tiny, tmp_path / "ck")
    weights = tmp_path / "ck" / "model.safetensors"
    sd = load_file(str(weights))
    bad = dict(sd)
    del bad["encoder.blocks.3.attn.qkv.weight"]
    bad["encoder.blocks.3.attn.extra"] = torch.zeros(1)
    save_file(bad, str(weights))
    with pytest.raises(CheckpointError) as err:
        load_checkpoint(tmp_path / "ck")
    msg = str(err.value)
    assert (
        "missing keys: encoder.blocks.3.attn.qkv.weight" in msg
        and "unexpected keys: encoder.blocks.3.attn.extra" in msg
    )
    # a config that does not match the weights (no motion head built) -> the motion keys are unexpected
    save_file(sd, str(weights))
    meta = json.loads((tmp_path / "ck" / "config.json").read_text())
    meta["model"]["motion_head"] = False
    (tmp_path / "ck" / "config.json").write_text(json.dumps(meta))
    with pytest.raises(CheckpointError, match="unexpected keys: motion_head"):
        load_checkpoint(tmp_path / "ck")


def test_unreadable_checkpoints(tmp_path):
    with pytest.raises(CheckpointError, match="directory"):
        load_checkpoint(tmp_path)
    (tmp_path / "config.json").write_text('{"hello": 1}')
    save_file({"x": torch.zeros(1)}, str(tmp_path / "model.safetensors"))
    with pytest.raises(CheckpointError, match="neither"):
        load_checkpoint(tmp_path)
    (tmp_path / "config.json").write_text('{"format": "fourrc", "version": 99, "model": {"preset": "tiny"}}')
    with pytest.raises(CheckpointError, match="version"):
        load_checkpoint(tmp_path)


# ---------------------------------------------------------------------------------- DA3 format


@pytest.fixture(scope="module")
def da3_small(tmp_path_factory):
    """A random da3-small network written exactly in DA3's layout: `model.` prefix, DA3's module
    names, and without the `.1.2/.2.2/.3.2` copies of the shared aux LayerNorm."""
    torch.manual_seed(3)
    src = _randomise(FourRC(ModelConfig(preset="small", time_token=False, motion_head=False)), 4)
    rename = {
        "encoder.": "model.backbone.pretrained.",
        "geometry_head.dpt.": "model.head.",
        "geometry_head.camera.": "model.cam_dec.",
        "camera_encoder.": "model.cam_enc.",
    }
    sd = {}
    for k, v in src.state_dict().items():
        if any(f"output_conv2_aux.{i}.2." in k for i in (1, 2, 3)):
            continue
        prefix = next(p for p in rename if k.startswith(p))
        sd[rename[prefix] + k[len(prefix) :]] = v.contiguous()
    d = tmp_path_factory.mktemp("da3") / "DA3-SMALL"
    d.mkdir()
    save_file(sd, str(d / "model.safetensors"))
    (d / "config.json").write_text(json.dumps({"model_name": "da3-small"}))
    return src, d, sd


def test_da3_checkpoint_loads_and_reproduces_the_source_model(da3_small, images, caplog):
    src, d, sd = da3_small
    assert (
        "model.head.scratch.output_conv2_aux.0.2.weight" in sd
        and "model.head.scratch.output_conv2_aux.3.2.weight" not in sd
    )
    with caplog.at_level("WARNING", logger="fourrc.model"):
        model, info = load_checkpoint(d)
    assert info.format == "da3" and info.preset == "small"
    assert info.missing_parts == ["time_token", "motion_head"]
    assert "time_token / motion_head" in caplog.text and "motion queries are refused" in caplog.text
    assert model.encoder.time_embed is None and model.motion_head is None and model.camera_encoder is not None
    # the shared LayerNorm (only level 3 is used) got level 0's weights
    torch.testing.assert_close(
        model.state_dict()[AUX_LN.format(3)], sd["model.head.scratch.output_conv2_aux.0.2.weight"]
    )
    a = src(images, TS)
    b = model(images, TS)
    assert all(torch.equal(a[k], b[k]) for k in a)
    with pytest.raises(MotionUnavailableError):
        model(images, TS, motion_source=0)


def test_da3_loader_errors_and_skips(da3_small, tmp_path):
    _, d, sd = da3_small
    # the giant's 3DGS head is skipped; anything else unknown is an error
    conv, skipped = convert_da3_state_dict(
        {"model.gs_head.projects.0.weight": torch.zeros(1), **{k: sd[k] for k in list(sd)[:2]}}
    )
    assert skipped == ["model.gs_head.projects.0.weight"] and len(conv) == 2
    with pytest.raises(CheckpointError, match="outside the network fourrc builds: model.da3_metric.x"):
        convert_da3_state_dict({"model.da3_metric.x": torch.zeros(1)})
    # a missing DA3 key
    bad = tmp_path / "bad"
    bad.mkdir()
    part = dict(sd)
    del part["model.cam_dec.fc_t.weight"]
    save_file(part, str(bad / "model.safetensors"))
    (bad / "config.json").write_text(json.dumps({"model_name": "da3-small"}))
    with pytest.raises(CheckpointError, match="missing keys: geometry_head.camera.fc_t.weight"):
        load_checkpoint(bad)
    # mono / metric DA3 models are not any-view models
    (bad / "config.json").write_text(json.dumps({"model_name": "da3mono-large"}))
    with pytest.raises(CheckpointError, match="not supported"):
        load_checkpoint(bad)


# ---------------------------------------------------------------------------------- default model


def test_default_checkpoint_resolution(tmp_path, monkeypatch, tiny, images):
    monkeypatch.delenv("FOURRC_CHECKPOINT", raising=False)
    monkeypatch.setattr(default_mod, "SHIPPED", tmp_path / "nowhere")
    assert default_mod.default_checkpoint_path() is None
    with pytest.warns(RuntimeWarning, match="UNTRAINED"):
        m1, i1 = default_mod.load_default_model()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m2, i2 = default_mod.load_default_model()
    assert i1.trained is False and i1.format == "random" and i1.preset == "tiny"
    assert i1.hash == i2.hash and m1.checkpoint_hash == i1.hash  # seeded: the same weights every time
    assert torch.equal(m1.encoder.pos_embed, m2.encoder.pos_embed)
    # the shipped directory, found relative to the package
    save_checkpoint(tiny, tmp_path / "shipped")
    monkeypatch.setattr(default_mod, "SHIPPED", tmp_path / "shipped")
    assert default_mod.default_checkpoint_path() == tmp_path / "shipped"
    # $FOURRC_CHECKPOINT wins
    other = _randomise(FourRC(ModelConfig(preset="tiny")), 5)
    env_info = save_checkpoint(other, tmp_path / "env")
    monkeypatch.setenv("FOURRC_CHECKPOINT", str(tmp_path / "env"))
    model, info = default_mod.load_default_model()
    assert info.hash == env_info.hash and info.trained
