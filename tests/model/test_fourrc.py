"""The composed FourRC: end-to-end outputs, per-frame latent round trip, motion rules, batching,
pose conditioning, autocast.  Tiny preset, 28 x 42 images."""

from __future__ import annotations

import pytest
import torch

from fourrc.model import FourRC, ModelConfig, MotionUnavailableError
from fourrc.model.latent import FrameLatent, VideoLatent
from fourrc.model.world_frame import rebase_extrinsics, rebase_points, rebase_rays, rebase_vectors

H, W = 28, 42
S = 3


def _randomise_motion_head(model: FourRC, seed: int = 0) -> None:
    """The motion head is zero-initialised (adaLN-Zero gates, ΔP output rows): give those random
    values so that the time conditioning and the ΔP output are exercised."""
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for blk in model.motion_head.blocks:
            lin = blk.adaLN_modulation[-1]
            lin.weight.copy_(0.2 * torch.randn(lin.weight.shape, generator=g))
            lin.bias.copy_(0.2 * torch.randn(lin.bias.shape, generator=g))
        last = model.motion_head.dpt.scratch.output_conv2[-1]
        last.weight.copy_(0.2 * torch.randn(last.weight.shape, generator=g))
        last.bias.copy_(0.1 * torch.randn(last.bias.shape, generator=g))


@pytest.fixture(scope="module")
def model() -> FourRC:
    torch.manual_seed(0)
    m = FourRC(ModelConfig(preset="tiny")).eval()
    _randomise_motion_head(m)
    return m


@pytest.fixture(scope="module")
def images() -> torch.Tensor:
    return torch.randn(S, 3, H, W, generator=torch.Generator().manual_seed(1))


TS = torch.tensor([0.0, 0.2, 0.5], dtype=torch.float64)


def test_end_to_end_shapes_and_determinism(model, images):
    out = model(images, TS, motion_source=1)
    expected = {
        "depth": (S, H, W),
        "depth_conf": (S, H, W),
        "rays": (S, 16, 24, 6),
        "ray_conf": (S, 16, 24),
        "extrinsics": (S, 3, 4),
        "intrinsics": (S, 3, 3),
        "points": (S, H, W, 3),
        "motion": (S, H, W, 3),
        "motion_conf": (S, H, W),
        "reference_view": (),
    }
    assert {k: tuple(v.shape) for k, v in out.items()} == expected
    assert all(v.dtype == torch.float32 for k, v in out.items() if k != "reference_view")
    assert torch.isfinite(out["depth"]).all() and (out["depth"] > 0).all()
    again = model(images, TS, motion_source=1)
    assert all(torch.equal(out[k], again[k]) for k in out)


def test_encode_returns_the_latent_contract(model, images):
    lat = model.encode(images, TS, frame_indices=[10, 11, 12])
    assert isinstance(lat, VideoLatent) and len(lat) == S
    assert tuple(lat.patch_tokens.shape) == (S, 4, 2, 3, 384)
    assert tuple(lat.camera_tokens.shape) == (S, 384) and tuple(lat.time_tokens.shape) == (S, 4, 384)
    assert lat.indices.tolist() == [10, 11, 12] and lat.timestamps.tolist() == TS.tolist()
    assert lat.image_size == (H, W) and lat.preset == "tiny" and 0 <= lat.reference_view < S
    assert not lat.patch_tokens.requires_grad and lat.patch_tokens.dtype == torch.float32


def test_per_frame_latent_round_trip_equals_end_to_end(model, images):
    full = model(images, TS)
    lat = model.encode(images, TS)
    frames = [FrameLatent.from_bytes(f.to_bytes(dtype="float32")) for f in lat.split()]
    subset = VideoLatent.from_frames([frames[2], frames[0]])
    geo = model.decode_geometry(subset)
    # forward answers in frame 0's camera (as the server does with the cached frames)
    first = geo["extrinsics"][1].clone()
    geo["extrinsics"] = rebase_extrinsics(geo["extrinsics"], first)
    geo["points"], geo["rays"] = rebase_points(geo["points"], first), rebase_rays(geo["rays"], first)
    for k in ("depth", "depth_conf", "rays", "ray_conf", "extrinsics", "intrinsics", "points"):
        # same numbers; a tolerance only for batch-size dependent kernels
        torch.testing.assert_close(geo[k], full[k][[2, 0]], atol=1e-5, rtol=1e-5, msg=k)
    # frames are decoded independently: chunking changes nothing
    chunked, whole = model.decode_geometry(lat, chunk_size=1), model.decode_geometry(lat)
    for k in ("depth", "rays", "extrinsics", "points"):
        torch.testing.assert_close(chunked[k], whole[k], atol=1e-5, rtol=1e-5, msg=k)
    # motion from decoded records == motion from the in-memory latent
    src = VideoLatent.from_frames([frames[0], frames[0], frames[1]])
    tgt = VideoLatent.from_frames([frames[1], frames[2], frames[2]])
    ref = model.decode_motion(lat.select([0, 0, 1]), lat.select([1, 2, 2]), chunk_size=2)
    got = model.decode_motion(src, tgt)
    torch.testing.assert_close(got["motion"], ref["motion"], atol=1e-6, rtol=1e-5)
    # and from the end-to-end forward (source 0 to every frame; in frame 0's camera)
    e2e = model(images, TS, motion_source=0)
    torch.testing.assert_close(rebase_vectors(got["motion"][:2], first), e2e["motion"][1:], atol=1e-5, rtol=1e-5)


def test_zero_motion_at_the_source_time_without_running_the_head(model, images):
    lat = model.encode(images, TS)
    calls = []
    hook = model.motion_head.register_forward_hook(lambda *a: calls.append(1))
    try:
        out = model.decode_motion(lat, lat)  # every pair is (i, i): tau = t_i
    finally:
        hook.remove()
    assert not calls
    assert torch.equal(out["motion"], torch.zeros(S, H, W, 3))
    # motion_conf there is the source's depth confidence (what the server answers too)
    torch.testing.assert_close(out["motion_conf"], model.decode_geometry(lat)["depth_conf"])
    e2e = model(images, TS, motion_source=2)
    assert torch.equal(e2e["motion"][2], torch.zeros(H, W, 3))
    assert e2e["motion"][0].abs().max() > 0 and e2e["motion"][1].abs().max() > 0


def test_motion_changes_with_the_target_time(model, images):
    lat = model.encode(images, TS)
    src = lat.select([0, 0])
    tgt = lat.select([1, 1])
    a = model.decode_motion(src, tgt)["motion"]
    # same target tokens, other target time token: only the AdaLN conditioning differs
    tgt2 = lat.select([1, 2])
    tgt2 = VideoLatent(
        tgt.patch_tokens,
        tgt.camera_tokens,
        torch.stack([tgt.time_tokens[0], tgt2.time_tokens[1]]),
        tgt2.timestamps,
        tgt2.indices,
        -1,
        tgt.preset,
        tgt.image_size,
        tgt.model_hash,
    )
    b = model.decode_motion(src, tgt2)["motion"]
    torch.testing.assert_close(b[0], a[0], atol=0, rtol=0)  # pair 0 unchanged
    assert (b[1] - a[1]).abs().max() > 1e-4
    # end to end: the motion to different target frames differs
    e2e = model(images, TS, motion_source=0)["motion"]
    assert (e2e[1] - e2e[2]).abs().max() > 1e-4


def test_motion_is_refused_by_a_model_without_motion_head(images):
    da3like = FourRC(ModelConfig(preset="tiny", time_token=False, motion_head=False)).eval()
    with pytest.raises(MotionUnavailableError, match="motion"):
        da3like(images, TS, motion_source=0)
    lat = da3like.encode(images, TS)
    assert lat.time_tokens is None
    with pytest.raises(MotionUnavailableError):
        da3like.decode_motion(lat, lat)
    geo = da3like(images, TS)  # geometry still works
    assert "motion" not in geo and tuple(geo["depth"].shape) == (S, H, W)


def test_decode_motion_validates_pairs(model, images):
    lat = model.encode(images, TS)
    with pytest.raises(ValueError, match="pairs"):
        model.decode_motion(lat.select([0, 1]), lat)
    with pytest.raises(IndexError):
        model(images, TS, motion_source=5)


def test_batched_encode_equals_per_clip(model, images):
    other = torch.randn(S, 3, H, W, generator=torch.Generator().manual_seed(7))
    lats = model.encode(torch.stack([images, other]), torch.stack([TS, TS + 3.0]))
    assert isinstance(lats, list) and len(lats) == 2
    single = model.encode(other, TS + 3.0)
    torch.testing.assert_close(lats[1].patch_tokens, single.patch_tokens, atol=1e-5, rtol=1e-5)
    assert lats[1].timestamps.tolist() == (TS + 3.0).tolist()


def test_pose_conditioning(model, images):
    ext = torch.eye(4).repeat(S, 1, 1)
    ext[:, 0, 3] = torch.tensor([0.0, 0.3, 0.6])
    K = torch.tensor([[40.0, 0, W / 2], [0, 40.0, H / 2], [0, 0, 1]]).repeat(S, 1, 1)
    posed = model.encode(images, TS, ext, K)
    plain = model.encode(images, TS)
    assert posed.reference_view == 0
    assert not torch.allclose(posed.patch_tokens, plain.patch_tokens)
    with pytest.raises(ValueError, match="both"):
        model.encode(images, TS, extrinsics=ext)
    no_cam = FourRC(ModelConfig(preset="tiny", camera_encoder=False, motion_head=False)).eval()
    assert no_cam.camera_encoder is None
    with pytest.raises(ValueError, match="camera encoder"):
        no_cam.encode(images, TS, ext, K)


def test_bf16_autocast_encode_keeps_heads_fp32(model, images):
    lat = model.encode(images, TS, autocast_dtype=torch.bfloat16)
    assert lat.patch_tokens.dtype == torch.float32
    ref = model.encode(images, TS)
    # bf16 blocks: close to fp32, not equal
    err = (lat.patch_tokens - ref.patch_tokens).abs().max() / ref.patch_tokens.abs().max()
    assert 0 < err < 0.1
    with torch.autocast("cpu", dtype=torch.bfloat16):
        geo = model.decode_geometry(lat)
        mot = model.decode_motion(lat.select([0]), lat.select([1]))
    assert geo["depth"].dtype == torch.float32 and mot["motion"].dtype == torch.float32


def test_state_dict_prefixes():
    m = FourRC(ModelConfig(preset="tiny"))
    prefixes = {k.split(".")[0] for k in m.state_dict()}
    assert prefixes == {"encoder", "geometry_head", "camera_encoder", "motion_head"}
    keys = set(m.state_dict())
    assert {
        "encoder.pos_embed",
        "encoder.camera_token",
        "encoder.blocks.9.attn.q_norm.weight",
        "encoder.time_embed.base_token",
        "geometry_head.dpt.norm.weight",
        "geometry_head.camera.fc_qvec.weight",
        "camera_encoder.trunk.3.ls2.gamma",
    } <= keys
    assert "encoder.blocks.1.attn.q_norm.weight" not in keys  # qk-norm from alt_start only


def test_forward_answers_in_frame_zeros_camera_while_decode_keeps_the_reference_view(model, images):
    """The paper's world frame (frame 0's camera) for forward / ``fourrc predict`` and the server;
    ``decode_*`` stay in the encoder's reference view (DA3's outputs, what training supervises).
    With the middle frame as reference, frame 0's camera is not the identity there."""
    out = model(images, TS, motion_source=1, ref_view_strategy="middle")
    lat = model.encode(images, TS, ref_view_strategy="middle")
    assert int(out["reference_view"]) == lat.reference_view == 1
    geo = model.decode_geometry(lat)
    first = geo["extrinsics"][0]
    eye = torch.cat([torch.eye(3), torch.zeros(3, 1)], dim=1)
    assert not torch.allclose(first, eye, atol=1e-3)
    torch.testing.assert_close(out["extrinsics"][0], eye, atol=1e-5, rtol=0)
    torch.testing.assert_close(out["extrinsics"], rebase_extrinsics(geo["extrinsics"], first))
    torch.testing.assert_close(out["points"], rebase_points(geo["points"], first))
    mot = model.decode_motion(lat.select([1] * S), lat)["motion"]
    torch.testing.assert_close(out["motion"], rebase_vectors(mot, first))
    # each camera still sees its own points at its depth
    R, t = out["extrinsics"][:, :, :3], out["extrinsics"][:, :, 3]
    z = (torch.einsum("kij,khwj->khwi", R, out["points"]) + t[:, None, None])[..., 2]
    torch.testing.assert_close(z, out["depth"], atol=1e-4, rtol=1e-4)
