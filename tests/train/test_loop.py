"""The training loop: it learns on a fixed batch, resumes exactly, exports a loadable model."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
import torch

from fourrc.cli import main
from fourrc.model import load_checkpoint
from fourrc.train.config import TrainConfig
from fourrc.train.data import sample_clip
from fourrc.train.forward import forward_train
from fourrc.train.loop import build_model, build_optimizer, lr_factor, train
from fourrc.train.losses import total_loss
from fourrc.train.targets import build_targets

SMOKE = Path(__file__).resolve().parents[2] / "configs" / "smoke.yaml"


def _cfg(tmp_path, name="run", steps=3) -> TrainConfig:
    cfg = TrainConfig.load(SMOKE)
    cfg.run_dir, cfg.name, cfg.steps = str(tmp_path), name, steps
    cfg.data.frames = [2, 3]
    cfg.data.long_side = [28, 42]
    cfg.data.min_short_side = 28
    return cfg


def test_a_few_steps_decrease_the_loss_on_a_fixed_batch(tmp_path):
    cfg = _cfg(tmp_path)
    cfg.optim.lr, cfg.optim.warmup_steps = 1e-3, 1
    torch.set_num_threads(1)
    model = build_model(cfg)
    opt, _ = build_optimizer(model, cfg)
    clip = sample_clip(cfg.data, None, cfg.seed, 0)
    losses = []
    for _ in range(8):
        out = forward_train(model, clip.images, clip.timestamps, clip.query)
        tgt = build_targets(clip, out["reference_view"], out["ray_hw"])
        loss, _ = total_loss(out, tgt, cfg.loss, clip.query, None)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < 0.7 * losses[0], losses


def test_resume_reproduces_the_uninterrupted_run(tmp_path):
    full = _cfg(tmp_path, "full", steps=3)
    train(full, stream=open("/dev/null", "w"))
    part = _cfg(tmp_path, "part", steps=3)
    part.checkpoint_every = 2
    # interrupted after step 2: run 2 steps of the same 3-step schedule, then resume
    two = _cfg(tmp_path, "part", steps=3)
    two.checkpoint_every = 2
    from fourrc.train import loop

    model = build_model(two)
    opt, sched = build_optimizer(model, two)
    (two.directory).mkdir(parents=True)
    (two.directory / "config.yaml").write_text(two.to_yaml())
    for step in range(2):
        loop.train_step(model, opt, sched, two, step)
    loop.save_state(two.directory / loop.CHECKPOINT, model, opt, sched, 2, 0.0, two)
    with pytest.raises(FileExistsError):
        train(part, resume=False, stream=open("/dev/null", "w"))
    other = _cfg(tmp_path, "part", steps=3)
    other.checkpoint_every, other.optim.lr = 2, 1e-2
    with pytest.raises(ValueError, match="optim"):
        train(other, resume=True, stream=open("/dev/null", "w"))
    # it may resume with other hardware settings (threads, device too; they change floats by
    # rounding only): a loader worker changes nothing
    part.workers = 1
    train(part, resume=True, stream=open("/dev/null", "w"))
    a = torch.load(full.directory / loop.CHECKPOINT, weights_only=False)
    b = torch.load(part.directory / loop.CHECKPOINT, weights_only=False)
    assert a["step"] == b["step"] == 3
    for k, v in a["model"].items():
        assert torch.equal(v, b["model"][k]), k
    # both exported a loadable fp16 model with the run's config and summary beside it
    model_a, info = load_checkpoint(full.directory / "final")
    assert info.trained and info.config.default_resolution == full.default_resolution
    summary = json.loads((full.directory / "final" / "train_summary.json").read_text())
    assert summary["steps"] == 3 and summary["checkpoint_step"] == 3
    assert TrainConfig.load(full.directory / "final" / "train_config.yaml").to_dict() == full.to_dict()


def test_time_limit_stops_as_an_interruption_that_resume_continues(tmp_path, capsys):
    full = _cfg(tmp_path, "full", steps=3)
    train(full, stream=open("/dev/null", "w"))
    cut = _cfg(tmp_path, "cut", steps=3)
    path = tmp_path / "cut.yaml"
    path.write_text(cut.to_yaml())
    # a limit of 0 s is past after the first step: checkpoint and final/ hold step 1 of 3
    assert main(["train", "--config", str(path), "--time-limit", "0"]) == 0
    assert "time limit of 0 s reached after step 1 of 3" in capsys.readouterr().out
    from fourrc.train import loop

    assert torch.load(cut.directory / loop.CHECKPOINT, weights_only=False)["step"] == 1
    summary = json.loads((cut.directory / "final" / "train_summary.json").read_text())
    assert summary["checkpoint_step"] == 1 and summary["steps"] == 1
    load_checkpoint(cut.directory / "final")
    # resuming finishes the same run: the weights of the uninterrupted one
    assert main(["train", "--config", str(path), "--resume"]) == 0
    a = torch.load(full.directory / loop.CHECKPOINT, weights_only=False)
    b = torch.load(cut.directory / loop.CHECKPOINT, weights_only=False)
    assert b["step"] == 3
    for k, v in a["model"].items():
        assert torch.equal(v, b["model"][k]), k
    assert json.loads((cut.directory / "final" / "train_summary.json").read_text())["checkpoint_step"] == 3


def test_lr_schedule_warms_up_then_decays():
    cfg = TrainConfig(steps=100)
    cfg.optim.warmup_steps, cfg.optim.min_lr_ratio = 10, 0.1
    f = [lr_factor(s, cfg) for s in range(100)]
    assert f[0] == pytest.approx(0.1) and f[9] == pytest.approx(1.0) and f[10] == pytest.approx(1.0)
    assert all(a >= b for a, b in zip(f[10:], f[11:])) and f[-1] == pytest.approx(0.1, abs=1e-3)


def test_config_rejects_unknown_keys(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: x\ndata:\n  framez: [2, 3]\n")
    with pytest.raises(ValueError, match="framez"):
        TrainConfig.load(p)


def test_cli_trains_and_exports(tmp_path, capsys):
    cfg = _cfg(tmp_path, "cli", steps=2)
    path = tmp_path / "cfg.yaml"
    path.write_text(cfg.to_yaml())
    assert main(["train", "--config", str(path), "--device", "cpu", "--workers", "1"]) == 0
    out = capsys.readouterr().out
    assert "step 2/2" in out and "clips/s" in out and "depth" in out and "motion_grad" in out
    assert "device cpu" in out and "1 data worker(s)" in out
    assert main(["train", "--config", str(path), "--export", str(tmp_path / "w")]) == 0
    _, info = load_checkpoint(tmp_path / "w")
    assert info.format == "fourrc" and info.trained


def test_init_from_a_checkpoint_with_a_camera_encoder_drops_it(tmp_path):
    from fourrc.model import FourRC, ModelConfig, save_checkpoint

    torch.manual_seed(0)
    src = FourRC(ModelConfig(preset="tiny", camera_encoder=True))
    save_checkpoint(src, tmp_path / "with-cam")
    cfg = _cfg(tmp_path)
    cfg.init_from = str(tmp_path / "with-cam")
    model = build_model(cfg)
    assert model.camera_encoder is None and model.config.default_resolution == cfg.default_resolution
    assert torch.equal(model.encoder.pos_embed, src.encoder.pos_embed)
    assert torch.equal(
        model.motion_head.dpt.scratch.output_conv2[0].weight, src.motion_head.dpt.scratch.output_conv2[0].weight
    )


def test_resume_takes_every_weight_from_the_checkpoint_not_init_from(tmp_path):
    """A resumed run of an ``init_from`` + ``camera_reinit`` recipe needs only its checkpoint:
    ``init_from`` may be gone (shipped weights are replaced by the stage they produced) and the
    run still equals the uninterrupted one."""
    import shutil

    from fourrc.model import FourRC, ModelConfig, save_checkpoint
    from fourrc.train import loop

    torch.manual_seed(1)
    save_checkpoint(FourRC(ModelConfig(preset="tiny")), tmp_path / "start")

    def cfg(name):
        c = _cfg(tmp_path, name, steps=2)
        c.init_from, c.camera_reinit, c.checkpoint_every = str(tmp_path / "start"), True, 1
        return c

    null = open("/dev/null", "w")
    train(cfg("full"), stream=null)
    part = cfg("part")
    model = build_model(part)
    opt, sched = build_optimizer(model, part)
    part.directory.mkdir(parents=True)
    (part.directory / "config.yaml").write_text(part.to_yaml())
    loop.train_step(model, opt, sched, part, 0)
    loop.save_state(part.directory / loop.CHECKPOINT, model, opt, sched, 1, 0.0, part)
    shutil.rmtree(tmp_path / "start")
    train(part, resume=True, stream=null)
    a = torch.load(tmp_path / "full" / loop.CHECKPOINT, weights_only=False)["model"]
    b = torch.load(part.directory / loop.CHECKPOINT, weights_only=False)["model"]
    assert all(torch.equal(v, b[k]) for k, v in a.items())


def test_position_signal_adds_the_sincos_table_to_the_patch_slots_only(tmp_path):
    from fourrc.train.forward import sincos_position_table

    cfg = _cfg(tmp_path)
    plain = build_model(cfg)
    cfg.position_signal = 0.5
    signed = build_model(cfg)
    enc = plain.encoder
    table = sincos_position_table(enc.grid, enc.embed_dim)
    assert table.shape == (enc.grid * enc.grid, enc.embed_dim)
    # distinct positions get distinct codes (no two patches of the grid share one)
    assert torch.cdist(table, table).add(torch.eye(len(table)) * 1e9).min() > 1e-3
    assert torch.equal(signed.encoder.pos_embed[0, 0], plain.encoder.pos_embed[0, 0])  # cls slot untouched
    torch.testing.assert_close(signed.encoder.pos_embed[0, 1:] - plain.encoder.pos_embed[0, 1:], 0.5 * table)


def test_config_reads_exponent_floats_without_a_dot(tmp_path):
    p = tmp_path / "lr.yaml"
    p.write_text("name: x\noptim:\n  lr: 3e-4\n")  # YAML 1.1 gives the string '3e-4'
    assert TrainConfig.load(p).optim.lr == pytest.approx(3e-4)
    p.write_text("name: x\noptim:\n  lr: fast\n")
    with pytest.raises(ValueError, match="optim.lr"):
        TrainConfig.load(p)
    # also inside lists (they stayed strings, and the first step failed on them)
    p.write_text("name: x\naugment:\n  blur_sigma: [1e-1, 1.5]\nloss:\n  sparse_fraction: [2e-1, 3e-1]\n")
    cfg = TrainConfig.load(p)
    assert cfg.augment.blur_sigma == [0.1, 1.5] and cfg.loss.sparse_fraction == [0.2, 0.3]


def test_camera_reinit_revives_a_dead_camera_decoder_and_touches_nothing_else(tmp_path):
    from fourrc.train.forward import camera_trunk_live
    from fourrc.train.loop import camera_tokens_of_clips

    cfg = _cfg(tmp_path)
    torch.set_num_threads(1)
    model = build_model(cfg)
    cam = model.geometry_head.camera
    with torch.no_grad():  # kill every trunk unit, as a too-fast learning rate does
        cam.backbone[0].bias.fill_(-1e4)
    toks = camera_tokens_of_clips(model, cfg, n=4)
    assert camera_trunk_live(model, toks) == 0.0
    dead_pose = cam(toks)
    assert torch.allclose(dead_pose, dead_pose[:1].expand_as(dead_pose))  # constant: ignores the video

    cfg.camera_reinit = True
    revived = build_model(cfg)
    assert revived.geometry_head.camera.backbone[0].bias.abs().max() < 1e3
    assert camera_trunk_live(revived, camera_tokens_of_clips(revived, cfg, n=4)) > 0.5
    h1 = revived.geometry_head.camera.backbone[:2](toks)  # each first-layer unit on ~half the tokens
    assert 0.3 < float((h1 > 0).float().mean()) < 0.7
    pose = revived.geometry_head.camera(camera_tokens_of_clips(revived, cfg, n=4))
    assert (pose.std(0) > 0).all()  # depends on the token again
    torch.testing.assert_close(
        pose.mean(0), torch.tensor([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0]), atol=0.05, rtol=0
    )
    fresh = build_model(TrainConfig.from_dict({**cfg.to_dict(), "camera_reinit": False}))
    for (name, a), (_, b) in zip(revived.state_dict().items(), fresh.state_dict().items()):
        if not name.startswith("geometry_head.camera."):
            assert torch.equal(a, b), name
    again = build_model(cfg)  # seeded
    assert torch.equal(again.geometry_head.camera.backbone[0].weight, revived.geometry_head.camera.backbone[0].weight)


def test_camera_lr_scale_slows_only_the_camera_decoder(tmp_path):
    cfg = _cfg(tmp_path)
    cfg.optim.lr, cfg.optim.camera_lr_scale = 1e-3, 0.1
    model = build_model(cfg)
    opt, sched = build_optimizer(model, cfg)
    cam_ids = {id(p) for p in model.geometry_head.camera.parameters()}
    lrs = {}
    for g in opt.param_groups:
        for p in g["params"]:
            lrs[id(p)] = g["initial_lr"]
    assert len(lrs) == sum(1 for p in model.parameters() if p.requires_grad)
    assert all(lrs[i] == pytest.approx(1e-4) for i in cam_ids)
    assert all(v == pytest.approx(1e-3) for i, v in lrs.items() if i not in cam_ids)
    assert opt.param_groups[0]["initial_lr"] == pytest.approx(1e-3)  # the group the log reports
    cfg.optim.camera_lr_scale = 0.0
    with pytest.raises(ValueError, match="camera_lr_scale"):
        cfg.validate()


def test_progress_line_flags_a_dead_camera_decoder():
    import io

    from fourrc.train.loop import TERMS, Progress

    def rec(step, live):
        return {"step": step, "loss": 1.0, **{k: 0.5 for k in TERMS}, "lr": 1e-4, "sec": 0.5, "cam_live": live}

    for live, dead in ((0.5, False), (0.0, True)):
        out = io.StringIO()
        p = Progress(total=4, every=2, stream=out)
        for s in range(2):
            p.update(rec(s, live))
        line = out.getvalue()
        assert f"cam_live {live:.2f}" in line and ("CAMERA DECODER DEAD" in line) == dead
        assert "step 2/4" in line and "2.000 clips/s" in line
        assert "motion_live" not in line  # a run whose motion head does not run
    out = io.StringIO()
    p = Progress(total=2, every=2, stream=out)
    for s in range(2):
        p.update({**rec(s, 0.5), "motion_live": 0.0})
    assert "motion_live 0.00 (MOTION HEAD DEAD" in out.getvalue()


def test_zero_weighted_heads_are_skipped_and_the_camera_loss_is_unchanged(tmp_path):
    """A camera-only phase (depth, ray and motion weights 0) runs neither the DPT nor the motion
    head (no gradient reaches them), logs their terms as NaN, and its camera term and gradient on
    the encoder are those of the full pass with the same weights."""
    from fourrc.train import loop

    cfg = _cfg(tmp_path, steps=1)
    for k in ("depth", "depth_grad", "ray", "motion", "motion_grad"):
        setattr(cfg.loss, k, 0.0)
    model = build_model(cfg)
    clip = sample_clip(cfg.data, None, cfg.seed, 0)

    full = forward_train(model, clip.images, clip.timestamps, clip.query)
    tgt = build_targets(clip, full["reference_view"], full["ray_hw"])
    assert full["ray_hw"] == tuple(full["rays"].shape[1:3])
    loss_full, terms_full = total_loss(full, tgt, cfg.loss, clip.query, None)
    loss_full.backward()
    grad_full = model.encoder.patch_embed.proj.weight.grad.clone()
    model.zero_grad(set_to_none=True)

    cam = forward_train(model, clip.images, clip.timestamps, clip.query, dense=False, motion=False)
    assert not {"depth", "rays", "motion"} & set(cam)
    loss_cam, terms_cam = total_loss(cam, tgt, cfg.loss, clip.query, None)
    loss_cam.backward()
    assert torch.allclose(loss_cam, loss_full) and terms_cam["cam"] == pytest.approx(terms_full["cam"])
    assert all(terms_cam[k] != terms_cam[k] for k in ("depth", "depth_grad", "ray", "motion", "motion_grad"))
    assert torch.allclose(model.encoder.patch_embed.proj.weight.grad, grad_full, atol=1e-6)
    model.zero_grad(set_to_none=True)

    opt, sched = build_optimizer(model, cfg)
    rec = loop.train_step(model, opt, sched, cfg, 0)
    assert rec["depth"] != rec["depth"] and rec["cam"] > 0
    line = io.StringIO()
    loop.Progress(1, 1, line).update(rec)
    assert "cam " in line.getvalue() and "depth" not in line.getvalue() and "motion" not in line.getvalue()
    assert all(p.grad is None for p in model.geometry_head.dpt.parameters())
    assert all(p.grad is None for p in model.motion_head.parameters())
    assert model.geometry_head.camera.fc_t.weight.grad is not None


def test_batched_run_with_loader_workers_equals_the_in_process_run(tmp_path):
    """batch_size 2: both clips reach the loss and the log; prefetching them in a worker process
    gives the same weights as rendering them in the training process."""
    runs = {}
    for workers in (0, 1):
        cfg = _cfg(tmp_path, f"w{workers}", steps=2)
        cfg.batch_size, cfg.workers, cfg.device = 2, workers, "cpu"
        train(cfg, stream=open("/dev/null", "w"))
        runs[workers] = torch.load(cfg.directory / "checkpoint.pt", weights_only=False)["model"]
        recs = [json.loads(line) for line in (cfg.directory / "log.jsonl").read_text().splitlines()]
        assert [r["clips"] for r in recs] == [2, 2] and all(len(r["batch"]) == 2 for r in recs)
        assert recs[0]["batch"][0]["scene_seed"] == recs[0]["scene_seed"] != recs[0]["batch"][1]["scene_seed"]
    for k, v in runs[0].items():
        assert torch.equal(v, runs[1][k]), k
    single = _cfg(tmp_path, "b1", steps=2)
    train(single, stream=open("/dev/null", "w"))
    b1 = torch.load(single.directory / "checkpoint.pt", weights_only=False)["model"]
    assert not torch.equal(b1["encoder.patch_embed.proj.weight"], runs[0]["encoder.patch_embed.proj.weight"])


def test_device_and_batch_settings_are_checked():
    from fourrc.train.loop import resolve_device

    for bad in ({"batch_size": 0}, {"workers": -1}, {"device": "tpu"}, {"device": "cuda:x"}):
        cfg = TrainConfig.from_dict(bad)
        with pytest.raises(ValueError):
            cfg.validate()
    TrainConfig.from_dict({"device": "cuda:1"}).validate()
    assert resolve_device("cpu").type == "cpu"
    assert resolve_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    if not torch.cuda.is_available():
        with pytest.raises(ValueError, match="CUDA is not available"):
            resolve_device("cuda")


def test_bf16_autocast_step_stays_close_to_fp32(tmp_path):
    from fourrc.train import loop

    recs = {}
    for amp in (False, True):
        cfg = _cfg(tmp_path, f"amp{amp}", steps=1)
        cfg.amp = amp
        model = build_model(cfg)
        opt, sched = build_optimizer(model, cfg)
        recs[amp] = loop.train_step(model, opt, sched, cfg, 0)
    assert not recs[True]["skipped"]
    assert recs[True]["loss"] != recs[False]["loss"]  # autocast took effect (bf16 rounds differently)
    assert recs[True]["loss"] == pytest.approx(recs[False]["loss"], rel=0.05, abs=0.05)
    assert recs[True]["cam"] == pytest.approx(recs[False]["cam"], rel=0.05)
