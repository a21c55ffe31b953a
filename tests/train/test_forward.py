"""The differentiable training pass computes what the served model computes."""

from __future__ import annotations

import torch

from fourrc.model import FourRC, ModelConfig, geometry
from fourrc.train.forward import forward_train, init_for_training


def _model(seed: int = 0) -> FourRC:
    torch.manual_seed(seed)
    m = FourRC(ModelConfig(preset="tiny")).eval()
    init_for_training(m)
    with torch.no_grad():  # a non-zero motion head (it is zero-initialised)
        for p in m.motion_head.parameters():
            p.add_(0.02 * torch.randn_like(p))
    return m


def test_forward_train_matches_encode_and_decode():
    m = _model()
    S, H, W = 4, 42, 56
    g = torch.Generator().manual_seed(1)
    images = torch.randn(S, 3, H, W, generator=g)
    ts = torch.arange(S, dtype=torch.float64) / 12
    q = 2
    with torch.no_grad():
        out = forward_train(m, images, ts, q)
    latent = m.encode(images, ts)
    geo = m.decode_geometry(latent)
    assert out["reference_view"] == latent.reference_view
    assert torch.allclose(out["depth"], geo["depth"], atol=1e-5)
    assert torch.allclose(out["rays"], geo["rays"], atol=1e-5)
    ext, K = geometry.pose_encoding_to_extri_intri(out["pose_enc"], (H, W))
    assert torch.allclose(ext, geo["extrinsics"], atol=1e-5) and torch.allclose(K, geo["intrinsics"], atol=1e-4)
    mot = m.decode_motion(latent.select([q] * S), latent)
    assert out["targets"] == [0, 1, 3]
    assert torch.allclose(out["motion"], mot["motion"][out["targets"]], atol=1e-5)
    assert torch.allclose(out["motion_conf"], mot["motion_conf"][out["targets"]], atol=1e-4)
    assert out["motion"].abs().max() > 0


def test_forward_train_is_differentiable_end_to_end():
    m = _model()
    images = torch.randn(3, 3, 28, 42)
    out = forward_train(m, images, torch.arange(3.0), 0)
    (out["depth"].mean() + out["motion"].mean() + out["pose_enc"].sum()).backward()
    assert m.encoder.patch_embed.proj.weight.grad.abs().sum() > 0
    assert m.encoder.time_embed.base_token.grad.abs().sum() > 0  # time token reaches the motion head


def test_camera_decoder_training_init_gives_identity_rotation_and_sane_fov():
    m = _model()
    with torch.no_grad():
        enc = m.geometry_head.camera(torch.randn(5, m.preset.feature_dim))
    ext, K = geometry.pose_encoding_to_extri_intri(enc, (84, 112))
    assert torch.allclose(ext[:, :3, :3], torch.eye(3).expand(5, 3, 3), atol=0.2)
    fov = enc[:, 7:]
    assert (fov > 0.5).all() and (fov < 1.5).all()


def test_a_batched_pass_equals_the_clips_passed_one_by_one():
    from fourrc.train.forward import forward_train_batch

    m = _model()
    B, S, H, W = 2, 3, 28, 42
    g = torch.Generator().manual_seed(2)
    images = torch.randn(B, S, 3, H, W, generator=g)
    ts = torch.arange(S, dtype=torch.float64).expand(B, S) / 12
    queries = [0, 2]
    with torch.no_grad():
        batched = forward_train_batch(m, images, ts, queries)
        single = [forward_train(m, images[b], ts[b], queries[b]) for b in range(B)]
    for got, want in zip(batched, single):
        assert got["targets"] == want["targets"] and got["reference_view"] == want["reference_view"]
        for k in ("depth", "depth_conf", "rays", "ray_conf", "pose_enc", "motion", "motion_conf"):
            torch.testing.assert_close(got[k], want[k], atol=1e-5, rtol=1e-4)
    assert not torch.allclose(batched[0]["motion"], batched[1]["motion"])


def test_heads_train_in_fp32_under_bf16_autocast_as_they_are_served():
    """With ``amp`` (bf16 autocast) the encoder and motion head run in bf16, but the DPT and the
    camera decoder must compute in fp32 as served: they ran in bf16 (pose_enc off by ~1e-3, the
    size of a camera step) because training called them outside GeometryHead.forward's guard."""
    m = _model()
    S, H, W = 3, 28, 42
    images = torch.randn(S, 3, H, W, generator=torch.Generator().manual_seed(2))
    ts = torch.arange(S, dtype=torch.float64) / 12
    with torch.no_grad(), torch.autocast("cpu", dtype=torch.bfloat16):
        out = forward_train(m, images, ts, 1)
        enc = m.encoder(images[None], ts[None], None)
    assert out["depth"].dtype == out["rays"].dtype == out["pose_enc"].dtype == torch.float32
    with torch.no_grad():  # the served heads on the same (bf16-encoded) tokens, outside autocast
        served = m.geometry_head(enc.patch_tokens[0], enc.camera_token[0])
        pose = m.geometry_head.camera(enc.camera_token[0].float())
    assert torch.allclose(out["depth"], served["depth"], rtol=1e-5, atol=1e-6)
    assert torch.allclose(out["pose_enc"], pose, atol=1e-6)
