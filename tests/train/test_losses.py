"""The training losses and GT targets on hand-made cases and on real synth clips."""

from __future__ import annotations

import math

import pytest
import torch

from fourrc.model import geometry
from fourrc.train.config import LOSS_TERMS, DataConfig, LossConfig
from fourrc.train.data import sample_clip
from fourrc.train.losses import (
    camera_loss,
    confidence_loss,
    depth_loss,
    motion_loss,
    ray_loss,
    sparse_motion_mask,
    total_loss,
)
from fourrc.train.targets import build_targets, normalization_scale, ray_targets

SMALL = DataConfig(frames=[3, 4], long_side=[42, 56], min_short_side=28)


def test_confidence_loss_zero_at_perfect_prediction_and_unit_confidence():
    err = torch.zeros(2, 5, 5)
    conf = torch.ones(2, 5, 5)
    assert confidence_loss(err, conf, torch.ones_like(err, dtype=torch.bool), alpha=0.2).item() == 0.0


def test_confidence_loss_optimum_is_alpha_over_error():
    # Σ·e − α log Σ is minimised at Σ = α / e: its value there beats any other confidence.
    e, alpha = torch.tensor([0.05]), 0.2
    valid = torch.ones(1, dtype=torch.bool)
    best = confidence_loss(e, torch.tensor([alpha / 0.05]), valid, alpha)
    for c in (1.0, 2.0, 3.0, 5.0, 8.0):
        assert confidence_loss(e, torch.tensor([c]), valid, alpha) > best
    assert best.item() == pytest.approx(alpha - alpha * math.log(alpha / 0.05))


def test_confidence_loss_ignores_invalid_pixels():
    err = torch.tensor([1.0, 100.0])
    conf = torch.tensor([2.0, 2.0])
    out = confidence_loss(err, conf, torch.tensor([True, False]), alpha=0.0)
    assert out.item() == pytest.approx(2.0)


def test_depth_gradient_term_is_zero_for_a_constant_offset():
    gt = torch.rand(2, 6, 7) + 1.0
    conf = torch.ones_like(gt)
    valid = torch.ones_like(gt, dtype=torch.bool)
    main, grad = depth_loss(gt + 0.3, conf, gt, valid, alpha=0.2)
    assert main.item() == pytest.approx(0.3, abs=1e-6)
    assert grad.item() == pytest.approx(0.0, abs=1e-6)
    # a ramp in x is seen by the gradient term: d/dx differs by 0.1 on every x-difference
    ramp = torch.arange(7.0).view(1, 1, 7) * 0.1
    _, grad2 = depth_loss(gt + ramp, conf, gt, valid, alpha=0.0)
    n_x, n_y = 2 * 6 * 6, 2 * 5 * 7
    assert grad2.item() == pytest.approx(0.1 * n_x / (n_x + n_y), rel=1e-5)


def test_motion_velocity_term_sees_only_the_jump_at_the_query():
    # Query 0, targets 1..3; the prediction is GT + c on every target: ΔP errs by |c| everywhere,
    # the velocity only between the query (ΔP = 0 by definition) and frame 1.
    S, H, W = 4, 3, 5
    gt = torch.zeros(S, H, W, 3)
    gt[1:] = torch.randn(S - 1, H, W, 3)
    c = torch.tensor([0.3, 0.0, 0.4])  # |c| = 0.5
    pred = gt[1:] + c
    conf = torch.ones(S - 1, H, W)
    mask = torch.ones(H, W, dtype=torch.bool)
    main, vel = motion_loss(pred, conf, gt, mask, [1, 2, 3], 0, alpha=0.2)
    assert main.item() == pytest.approx(0.5, rel=1e-5)
    assert vel.item() == pytest.approx(0.5 / 3, rel=1e-5)
    main0, vel0 = motion_loss(gt[1:].clone(), conf, gt, mask, [1, 2, 3], 0, alpha=0.2)
    assert main0.item() == pytest.approx(0.0, abs=1e-6) and vel0.item() == pytest.approx(0.0, abs=1e-6)


def test_motion_loss_with_a_middle_query_and_masked_pixels():
    S, H, W = 3, 2, 2
    gt = torch.zeros(S, H, W, 3)
    gt[0, ..., 0] = -1.0
    gt[2, ..., 0] = 1.0
    pred = torch.stack([gt[0], gt[2]]).clone()
    pred[:, 0, 0] += 10.0  # wrong only at a pixel the mask drops
    mask = torch.ones(H, W, dtype=torch.bool)
    mask[0, 0] = False
    main, vel = motion_loss(pred, torch.ones(2, H, W), gt, mask, [0, 2], 1, alpha=0.0)
    assert main.item() == pytest.approx(0.0, abs=1e-6) and vel.item() == pytest.approx(0.0, abs=1e-6)


def test_sparse_mask_selects_the_top_fraction_of_largest_trajectories():
    H, W = 4, 5
    mag = torch.arange(H * W, dtype=torch.float32).view(H, W)  # pixel k moves by k at its peak
    gt = torch.zeros(3, H, W, 3)
    gt[1, ..., 2] = mag
    gt[2, ..., 2] = 0.5 * mag  # the trajectory's max counts, not its last value
    valid = torch.ones(H, W, dtype=torch.bool)
    m = sparse_motion_mask(gt, valid, 0.25)
    assert m.sum().item() == 5
    assert set(torch.nonzero(m.flatten()).flatten().tolist()) == {15, 16, 17, 18, 19}
    valid[3, 4] = False  # the largest pixel has no GT: the next ones are taken instead
    m2 = sparse_motion_mask(gt, valid, 0.25)
    assert not m2[3, 4] and m2.sum().item() == 5 and m2.view(-1)[14]


def test_camera_and_ray_losses():
    enc = torch.randn(3, 9)
    assert camera_loss(enc, enc).item() == 0.0
    assert camera_loss(enc + torch.tensor([0.1] * 9), enc).item() == pytest.approx(0.9, rel=1e-5)
    # parts weight translation (3), quaternion (4), FoV (2)
    assert camera_loss(enc + torch.tensor([0.1] * 9), enc, (10.0, 1.0, 0.0)).item() == pytest.approx(3.4, rel=1e-5)
    rays = torch.randn(2, 4, 4, 6)
    assert ray_loss(rays, torch.ones(2, 4, 4), rays, alpha=0.2).item() == 0.0


@pytest.fixture(scope="module")
def clip():
    return sample_clip(SMALL, None, seed=3, step=0)


@pytest.mark.parametrize("ref", [0, 2])
def test_targets_are_scale_normalised_in_the_reference_frame(clip, ref):
    S, H, W = clip.depth.shape
    tgt = build_targets(clip, ref, (H // 14 * 8, W // 14 * 8))
    # mean distance of all valid GT points to the origin (the reference camera) is 1
    assert tgt.points[tgt.depth_valid].norm(dim=-1).mean().item() == pytest.approx(1.0, rel=1e-5)
    assert tgt.extrinsics[ref, :3, :3] == pytest.approx(torch.eye(3), abs=1e-6)
    assert tgt.extrinsics[ref, :3, 3].abs().max().item() < 1e-6
    # depth and camera translations carry the same scale: they unproject to the normalised points
    pts = geometry.unproject_depth(tgt.depth, clip.intrinsics.float(), tgt.extrinsics)
    assert torch.allclose(pts[tgt.depth_valid], tgt.points[tgt.depth_valid], atol=1e-4)
    # motion carries it too: query points + ΔP = GT positions at each time, moved to the frame
    E = geometry.as_homogeneous(clip.extrinsics[ref])
    pos = torch.einsum("ij,shwj->shwi", E[:3, :3], clip.positions) + E[:3, 3]
    q = clip.query
    assert torch.allclose(tgt.points[q][None] + tgt.motion, (pos * tgt.scale).float(), atol=1e-4)
    assert tgt.motion[q].abs().max().item() == 0.0
    assert tgt.scale == pytest.approx(normalization_scale(pts.double() / tgt.scale, tgt.depth_valid), rel=1e-4)


def test_ray_targets_give_back_the_cameras(clip):
    S, H, W = clip.depth.shape
    ext = clip.extrinsics
    rays = ray_targets(ext, clip.intrinsics, (H, W), (H // 14 * 8, W // 14 * 8))
    R, T, _, _ = geometry.recover_camera_from_rays(rays.float(), torch.ones(rays.shape[:-1]))
    c2w = geometry.invert_se3(ext.float())
    assert torch.allclose(T, c2w[:, :3, 3], atol=1e-3)
    # DA3's factorisation of the ray homography is exact for a principal point on the ray map's
    # centre ((W-1)/2 in pixel-centre coordinates); the synthetic K has DA3's decoded (W/2, H/2),
    # half a pixel off, which the rotation absorbs: at most atan(0.5 px / f).
    cos = ((R.transpose(-1, -2) @ c2w[:, :3, :3]).diagonal(dim1=-2, dim2=-1).sum(-1) - 1) / 2
    angle = torch.arccos(cos.clamp(-1, 1))
    half_pixel = torch.atan(0.5 * 2**0.5 / clip.intrinsics[:, 0, 0].float())
    assert (angle <= 1.05 * half_pixel).all(), (angle, half_pixel)
    # centre ray of a centred principal point looks along the optical axis
    d = rays[..., :3] / rays[..., :3].norm(dim=-1, keepdim=True)
    axis = c2w[:, :3, 2].double()
    cos = torch.einsum("shwi,si->shw", d, axis)
    assert cos.max().item() == pytest.approx(1.0, abs=1e-3)


def test_total_loss_is_finite_and_differentiable(clip):
    from fourrc.model import FourRC, ModelConfig
    from fourrc.train.forward import forward_train, init_for_training

    torch.manual_seed(0)
    model = FourRC(ModelConfig(preset="tiny"))
    init_for_training(model)
    out = forward_train(model, clip.images, clip.timestamps, clip.query)
    tgt = build_targets(clip, out["reference_view"], out["ray_hw"])
    for frac in (None, 0.25):
        loss, terms = total_loss(out, tgt, LossConfig(), clip.query, frac)
        assert torch.isfinite(loss) and set(terms) == set(LOSS_TERMS)  # every term the log names
        assert all(
            math.isnan(terms[k]) for k in ("motion_epe", "motion_static_epe", "correspondence")
        )  # weight 0: not computed
    loss.backward()
    assert model.motion_head.dpt.scratch.output_conv2[-1].weight.grad.abs().sum() > 0
    assert model.geometry_head.camera.fc_t.weight.grad.abs().sum() > 0
