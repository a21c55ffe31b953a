"""The levers of the default model's recipe: dynamic-heavy clips, a motion loss that moving pixels
cannot lose to static ones, a start from the other design's weights, held-out curves."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from fourrc.model import FourRC, ModelConfig, load_checkpoint, save_checkpoint
from fourrc.train.config import DataConfig, LossConfig, TrainConfig
from fourrc.train.data import sample_clip
from fourrc.train.loop import apply_trainable, build_model, build_optimizer, train
from fourrc.train.losses import moving_epe, moving_mask, total_loss
from fourrc.train.targets import build_targets

SMOKE = Path(__file__).resolve().parents[2] / "configs" / "smoke.yaml"


def _moving_share(clip) -> float:
    pos = clip.positions.numpy()
    q = clip.query
    valid = np.isfinite(pos).all(axis=(0, -1))
    moves = np.nan_to_num(np.linalg.norm(pos - pos[q], axis=-1)).max(axis=0) > 1e-6
    return float((moves & valid).mean())


def test_dynamic_heavy_clips_move_more_and_leave_the_other_clips_unchanged():
    base = DataConfig(frames=[3, 3], long_side=[56, 56], min_short_side=28, static_objects_p=0.0)
    heavy = DataConfig(**{**base.__dict__, "dynamic_p": 1.0})
    plain, dyn = [], []
    for step in range(6):
        a, b = sample_clip(base, None, 0, step), sample_clip(heavy, None, 0, step)
        assert not a.info["dynamic"] and b.info["dynamic"] and 1.6 <= b.info["object_scale"] <= 2.4
        assert a.info["scene_seed"] == b.info["scene_seed"] and a.query == b.query  # same draws otherwise
        plain.append(_moving_share(a))
        dyn.append(_moving_share(b))
    assert np.mean(dyn) > 0.2 > np.mean(plain) and np.mean(dyn) > 2 * np.mean(plain), (plain, dyn)
    # dynamic_p 0 (the default) draws exactly the clips it drew before the option existed
    again = sample_clip(base, None, 0, 3)
    assert torch.equal(again.images, sample_clip(DataConfig(**base.__dict__), None, 0, 3).images)


def _zero_motion_loss(cfg: LossConfig, clip, model) -> dict:
    from fourrc.train.forward import forward_train

    with torch.no_grad():
        out = forward_train(model, clip.images, clip.timestamps, clip.query)
    tgt = build_targets(clip, out["reference_view"], out["ray_hw"])
    out["motion"] = torch.zeros_like(out["motion"])  # a model that predicts no motion
    out["motion_conf"] = torch.full_like(out["motion_conf"], 5.0)
    return total_loss(out, tgt, cfg, clip.query, None)[1], tgt, out


def test_split_motion_loss_makes_zero_motion_cost_more_and_the_plain_epe_is_the_moving_mean():
    torch.manual_seed(0)
    model = FourRC(ModelConfig(preset="4rc-tiny"))
    data = DataConfig(frames=[3, 3], long_side=[56, 56], min_short_side=28, static_objects_p=0.0, object_speed=[3, 3])
    clip = sample_clip(data, None, 0, 1)
    paper, _, _ = _zero_motion_loss(LossConfig(), clip, model)
    split, tgt, out = _zero_motion_loss(LossConfig(motion_split=True, motion_epe=1.0, correspondence=1.0), clip, model)
    assert 0.0 < split["correspondence"] < np.log(tgt.matches.shape[1]) + 1.0 and np.isnan(paper["correspondence"])
    assert split["motion"] > paper["motion"] + 0.1, (paper, split)  # the few moving pixels now weigh half
    moving = moving_mask(tgt.motion, tgt.motion_valid)
    share = float(moving.float().mean())
    assert 0.0 < share < 0.5
    gt = tgt.motion[out["targets"]][:, moving]
    assert np.isclose(split["motion_epe"], float(gt.norm(dim=-1).mean()), rtol=1e-5)  # zero motion: mean ‖ΔP‖
    assert np.isnan(paper["motion_epe"])  # weight 0: not computed
    exact = tgt.motion[out["targets"]].clone()
    assert float(moving_epe(exact, tgt.motion, moving, out["targets"])) < 1e-6
    none = torch.zeros_like(moving)
    assert float(moving_epe(exact, tgt.motion, none, out["targets"])) == 0.0


def test_a_motion_only_phase_trains_the_motion_head_alone_on_the_plain_epe(tmp_path):
    cfg = TrainConfig.load(SMOKE)
    cfg.preset, cfg.run_dir, cfg.name, cfg.steps = "4rc-tiny", str(tmp_path), "motion-only", 2
    cfg.data = DataConfig(frames=[3, 3], long_side=[42, 42], min_short_side=28, dynamic_p=1.0)
    cfg.loss = LossConfig(
        depth=0, depth_grad=0, ray=0, cam=0, motion=0, motion_grad=0, motion_epe=1, motion_static_epe=1
    )
    cfg.optim.trainable, cfg.optim.lr, cfg.optim.motion_lr_scale = "motion_head", 1e-3, 2.0
    before = build_model(cfg).state_dict()
    train(cfg, stream=open("/dev/null", "w"))
    after = load_checkpoint(tmp_path / "motion-only" / "final")[0].state_dict()
    changed = {k for k in before if not torch.equal(before[k].half().float(), after[k].float())}
    assert changed and all(k.startswith("motion_head.") for k in changed), sorted(changed)[:5]
    assert any(k.startswith("motion_head.decoder.") for k in changed)
    recs = [json.loads(line) for line in (tmp_path / "motion-only" / "log.jsonl").read_text().splitlines()]
    assert all(r["motion_epe"] >= 0 and r["motion_static_epe"] > 0 and np.isnan(r["depth"]) for r in recs)
    assert any(r["motion_epe"] > 0 for r in recs)  # a clip's objects may all be out of view
    model = build_model(cfg)
    apply_trainable(model, cfg)
    opt, _ = build_optimizer(model, cfg)
    assert {g["initial_lr"] for g in opt.param_groups} == {2e-3}
    assert sum(len(g["params"]) for g in opt.param_groups) == len(list(model.motion_head.parameters()))
    cfg.optim.trainable = "motion_hed"
    with pytest.raises(ValueError, match="motion_hed"):
        apply_trainable(model, cfg)


def test_init_keys_shared_takes_the_other_designs_encoder_and_geometry_head(tmp_path):
    torch.manual_seed(1)
    src = FourRC(ModelConfig(preset="tiny"))  # fourrc's first design
    save_checkpoint(src, tmp_path / "first")
    cfg = TrainConfig.load(SMOKE)
    cfg.preset, cfg.init_from, cfg.run_dir = "4rc-tiny", str(tmp_path / "first"), str(tmp_path)
    fresh = build_model(cfg.__class__.from_dict({**cfg.to_dict(), "init_from": None}))
    try:
        build_model(cfg)
        raise AssertionError("init_keys all must refuse a checkpoint of the other design")
    except ValueError as exc:
        assert "init_keys: shared" in str(exc)
    cfg.init_keys = "shared"
    model = build_model(cfg)
    stored = load_checkpoint(tmp_path / "first")[0]
    for name in ("encoder.blocks.3.attn.qkv.weight", "geometry_head.dpt.scratch.output_conv2.0.weight"):
        assert torch.equal(model.state_dict()[name], stored.state_dict()[name]), name
    # every parameter the other design has with the same shape comes from it (the motion head's
    # DPT too); the rest (the learned time token, the official motion decoder) is the seeded init
    theirs, own, seeded = stored.state_dict(), model.state_dict(), fresh.state_dict()
    shared = {k for k in own if k in theirs and theirs[k].shape == own[k].shape}
    assert "encoder.time_token" not in shared and any(k.startswith("motion_head.decoder.") for k in set(own) - shared)
    for k, v in own.items():
        assert torch.equal(v, theirs[k] if k in shared else seeded[k]), k


def test_reinit_restarts_a_dead_motion_head_and_motion_live_sees_it(tmp_path):
    """A motion head whose last hidden ReLU layer died gives a constant ΔP and no gradient before
    its last conv; ``motion_live`` reads 0 and ``reinit: motion_head`` starts it afresh from the
    seeded init while every other weight still comes from ``init_from``."""
    from fourrc.train.data import sample_batch
    from fourrc.train.forward import forward_clips, motion_dpt_live

    torch.manual_seed(3)
    dead = FourRC(ModelConfig(preset="4rc-tiny"))
    with torch.no_grad():
        dead.motion_head.dpt.scratch.output_conv2[0].bias.fill_(-1e4)
    save_checkpoint(dead, tmp_path / "dead")
    cfg = TrainConfig.load(SMOKE)
    cfg.preset, cfg.init_from, cfg.run_dir = "4rc-tiny", str(tmp_path / "dead"), str(tmp_path)
    cfg.data = DataConfig(frames=[3, 3], long_side=[42, 42], min_short_side=28, dynamic_p=1.0)
    clips = sample_batch(cfg.data, None, 0, 0, 2)

    def motion_and_live(model):
        with torch.no_grad(), motion_dpt_live(model) as live:
            outs = forward_clips(model, clips, cfg.data.ref_view_strategy, dense=False, motion=True)
        return torch.stack([o["motion"] for o in outs]), live["motion"]

    motion, live = motion_and_live(build_model(cfg))
    assert live == 0.0 and torch.allclose(motion, motion.flatten(0, -2)[0].expand_as(motion))
    cfg.reinit = "motion_head"
    model = build_model(cfg)
    motion, live = motion_and_live(model)
    assert live > 0.5 and motion.std() > 0
    seeded = build_model(TrainConfig.from_dict({**cfg.to_dict(), "init_from": None, "reinit": ""})).state_dict()
    stored = load_checkpoint(tmp_path / "dead")[0].state_dict()
    for k, v in model.state_dict().items():
        assert torch.equal(v, seeded[k] if k.startswith("motion_head.") else stored[k]), k
    cfg.reinit = "motion_hed"
    with pytest.raises(ValueError, match="motion_hed"):
        build_model(cfg)


def test_held_out_curves_are_written_during_the_run(tmp_path):
    cfg = TrainConfig.load(SMOKE)
    cfg.run_dir, cfg.name, cfg.steps, cfg.eval_every, cfg.eval_seeds = str(tmp_path), "curves", 3, 1e-9, "0"
    train(cfg, stream=open("/dev/null", "w"))
    recs = [json.loads(line) for line in (tmp_path / "curves" / "eval.jsonl").read_text().splitlines()]
    from fourrc.eval.evaluate import SCENE_SETS

    assert [r["step"] for r in recs] == [s for s in range(4) for _ in SCENE_SETS]  # at the start and after each step
    assert {r["scenes"] for r in recs} == set(SCENE_SETS)
    assert recs[-1]["clips"] == 3 and recs[-1]["train_hours"] > recs[0]["train_hours"] == 0.0
    assert np.isfinite(recs[-1]["summary"]["model"]["abs_rel"]) and "zero_motion" in recs[-1]["summary"]


def test_patch_matches_follow_the_camera_and_the_correspondence_loss_rewards_matching_tokens():
    from fourrc.train.losses import correspondence_loss
    from fourrc.train.targets import patch_matches

    still = DataConfig(frames=[3, 3], long_side=[84, 84], aspect=[1.5, 1.5], min_short_side=28)
    still.static_objects_p = still.static_camera_p = 1.0
    clip = sample_clip(still, None, 0, 0)
    m = patch_matches(clip)
    hw = m.shape[1]
    assert torch.equal(m, torch.arange(hw).expand(3, -1))  # nothing moves: every patch matches itself
    moving = DataConfig(frames=[3, 3], long_side=[84, 84], aspect=[1.5, 1.5], min_short_side=28, camera_speed=[4, 4])
    moving.static_camera_p = 0.0
    clip = sample_clip(moving, None, 0, 2)
    m = patch_matches(clip)
    q = clip.query
    assert torch.equal(m[q], torch.arange(hw))
    others = [k for k in range(3) if k != q]
    assert (m[others] != torch.arange(hw)).any() and (m[others] >= 0).any()
    # tokens that carry their match's code: a small loss (two query patches landing in one patch
    # share it); unrelated tokens: about log(h·w)
    H, W = clip.info["size"]
    h, w = H // 14, W // 14
    onehot = torch.zeros(3, hw, hw)
    for k in range(3):
        onehot[k, torch.arange(hw), torch.arange(hw)] = 1.0
    src = torch.zeros(3, hw, hw)
    src[q] = onehot[q]
    for k in others:  # frame k's patch j carries the code of the query patch that lands in it
        for i in range(hw):
            if m[k, i] >= 0:
                src[k, m[k, i]] = onehot[q, i]
    good = correspondence_loss(src.reshape(3, h, w, hw), m, q, temperature=0.05)
    rand = correspondence_loss(torch.randn(3, h, w, 64, generator=torch.Generator().manual_seed(0)), m, q, 0.1)
    assert float(good) < 0.3 < np.log(hw) - 1.0 < float(rand), (float(good), float(rand))


def test_per_module_clipping_bounds_each_module_and_leaves_small_ones_alone():
    from fourrc.train.config import OptimConfig
    from fourrc.train.loop import clip_gradients, clip_modules

    torch.manual_seed(0)
    model = FourRC(ModelConfig(preset="4rc-tiny"))
    groups = clip_modules(model)
    assert {"encoder", "geometry_head.dpt", "geometry_head.camera", "motion_head.decoder", "motion_head.dpt"} <= set(
        groups
    )
    assert sum(len(ps) for ps in groups.values()) == len(list(model.parameters()))

    def spiky():  # a huge gradient on the motion DPT, a small one everywhere else
        for name, p in model.named_parameters():
            p.grad = torch.full_like(p, 1e3 if name.startswith("motion_head.dpt.") else 1e-6)

    spiky()
    enc_before = model.encoder.blocks[0].attn.qkv.weight.grad.clone()
    total = clip_gradients(model, OptimConfig(grad_clip=1.0, clip="per_module"))
    norm = lambda ps: float(torch.linalg.vector_norm(torch.stack([p.grad.norm() for p in ps])))  # noqa: E731
    assert total > 1e3 and norm(groups["motion_head.dpt"]) <= 1.0 + 1e-4
    assert torch.equal(model.encoder.blocks[0].attn.qkv.weight.grad, enc_before)  # under the bound: untouched
    spiky()
    clip_gradients(model, OptimConfig(grad_clip=1.0, clip="global"))  # the global clip shrinks the encoder too
    assert float(model.encoder.blocks[0].attn.qkv.weight.grad.abs().max()) < 1e-6 * 1e-3
