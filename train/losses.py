"""4RC's training objective (paper §3.4, appendix A): L = L_depth + L_ray + L_cam + L_motion.

**Aleatoric confidence loss** (DUSt3R): ``ℓ(ŷ, y, Σ) = mean_valid( Σ·e − α·log Σ )`` with e the
per-pixel error and Σ >= 1 the head's confidence (``expp1``).  e is |ŷ − y| for depth (and its
gradients), the L1 norm over the 6 channels for rays, the Euclidean norm for 3-D motion.

- ``L_depth = ℓ(D̂, D, Σ_D) + ℓ(∇ₓD̂, ∇ₓD, Σ_D)``: ∇ₓ = forward differences along x and along y
  (both pixels valid), with the confidence of the first pixel of each difference.
- ``L_ray = ℓ(R̂, R, Σ_R)`` on the ray map against rays built from the GT cameras (DA3).
- ``L_cam``: L1 on the DA3 pose encoding [t, q, fov] (mean over frames of the sum over the 9
  entries; DA3's camera loss), each part optionally weighted (``LossConfig.cam_parts``; our
  choice, DA3 weights all 1: with GT scale-normalised to mean point distance 1, a 12 fps camera
  moves ~0.01-0.05 per frame, so the FoV's error dominates the plain sum).  The predicted
  quaternion is compared raw (the decoding normalises it), against the w >= 0 GT representative.
- ``L_motion = ℓ(ΔP̂, ΔP, Σ_M) + ℓ(∇ₜΔP̂, ∇ₜΔP, Σ_M)``: ∇ₜ = first-order difference between
  consecutive target times (velocity); the query time's ΔP is zero by definition (the head does not
  run for τ = t_q) and enters the differences as a constant; each difference uses the confidence of
  its later frame (of its earlier one when the later one is the query).
- **Sparse motion supervision** (appendix A): in ``sparse_motion_p`` (80 %) of the iterations only
  the query pixels whose trajectory has the largest displacement (max over targets of ‖ΔP‖) are
  supervised, the top fraction drawn from ``sparse_fraction`` (20-30 %); all valid pixels
  otherwise.  The same pixel set is used for every target time and for the velocity term.
  Motion is supervised wherever the GT point exists, occluded or not (the synth knows every
  point's position at every time, and WorldTrack scores all points, visible or not).
- **Moving-pixel balance** (ours, off by default; ``LossConfig.motion_split`` / ``motion_epe``):
  the mean over all supervised pixels lets a clip whose objects cover 5 % of the image be met by
  predicting zero motion with high confidence on the static 95 %.  ``motion_split`` averages the
  moving and the static pixels separately and adds the two means; ``motion_epe`` adds a plain
  mean ‖ΔP̂ − ΔP‖ over every valid moving pixel, which no confidence can discount, and
  ``motion_static_epe`` the same over the static ones (a phase without the confidence term still
  holds static pixels at zero).
- **Correspondence** (ours, training only, off by default; ``LossConfig.correspondence``): an
  InfoNCE loss on the encoder's last-level patch tokens, from the synth's exact matches
  (``targets.patch_matches``): each query-frame patch's token must be closest, among frame k's
  patch tokens, to the patch its surface point lies in at t_k.  It teaches the encoder the
  cross-view matching that cameras and motion both need, without any module the served model
  lacks.
"""

from __future__ import annotations

import torch

from .config import LossConfig

# A query pixel moves when its GT ‖ΔP‖ exceeds this at some target time (GT is normalised to a
# mean point distance of 1; the synth's static points have exactly zero ΔP).
MOVING_EPS = 1e-4


def confidence_loss(err: torch.Tensor, conf: torch.Tensor, valid: torch.Tensor, alpha: float) -> torch.Tensor:
    """mean over ``valid`` of ``conf·err − alpha·log(conf)``; 0 (with a graph) if nothing is valid."""
    valid = valid & torch.isfinite(err)
    if not bool(valid.any()):
        return (err.nan_to_num() * 0).sum() + (conf * 0).sum()
    c = conf[valid]
    return (c * err[valid] - alpha * torch.log(c)).mean()


def spatial_gradients(x: torch.Tensor, valid: torch.Tensor) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
    """Forward differences of (..., H, W) maps along x and y, and their validity (both ends)."""
    gx = x[..., :, 1:] - x[..., :, :-1]
    gy = x[..., 1:, :] - x[..., :-1, :]
    vx = valid[..., :, 1:] & valid[..., :, :-1]
    vy = valid[..., 1:, :] & valid[..., :-1, :]
    return [gx, gy], [vx, vy]


def depth_loss(
    pred: torch.Tensor, conf: torch.Tensor, gt: torch.Tensor, valid: torch.Tensor, alpha: float
) -> tuple[torch.Tensor, torch.Tensor]:
    """(ℓ(D̂, D, Σ), ℓ(∇D̂, ∇D, Σ)) of (S, H, W) maps."""
    main = confidence_loss((pred - gt).abs(), conf, valid, alpha)
    (px, py), (vx, vy) = spatial_gradients(pred, valid)
    (gx, gy), _ = spatial_gradients(gt, valid)
    err = torch.cat([(px - gx).abs().flatten(), (py - gy).abs().flatten()])
    c = torch.cat([conf[..., :, :-1].flatten(), conf[..., :-1, :].flatten()])
    v = torch.cat([vx.flatten(), vy.flatten()])
    return main, confidence_loss(err, c, v, alpha)


def ray_loss(pred: torch.Tensor, conf: torch.Tensor, gt: torch.Tensor, alpha: float) -> torch.Tensor:
    """ℓ on ray maps (S, hr, wr, 6), error = L1 over the 6 channels (direction and origin)."""
    err = (pred - gt).abs().sum(dim=-1)
    return confidence_loss(err, conf, torch.ones_like(err, dtype=torch.bool), alpha)


def camera_loss(pred_enc: torch.Tensor, gt_enc: torch.Tensor, parts=(1.0, 1.0, 1.0)) -> torch.Tensor:
    """L1 on the pose encoding (S, 9): mean over frames of Σ|·| over [t, q, fov], the three
    parts weighted by ``parts`` (translation, quaternion, field of view)."""
    w = pred_enc.new_tensor([parts[0]] * 3 + [parts[1]] * 4 + [parts[2]] * 2)
    return ((pred_enc - gt_enc).abs() * w).sum(dim=-1).mean()


def sparse_motion_mask(gt_motion: torch.Tensor, valid: torch.Tensor, fraction: float) -> torch.Tensor:
    """(H, W) bool: the ``fraction`` of the valid query pixels whose GT trajectory moves most
    (max over the targets (K, H, W, 3) of ‖ΔP‖); at least one pixel when any is valid."""
    mag = gt_motion.norm(dim=-1).amax(dim=0)  # (H, W)
    n_valid = int(valid.sum())
    k = max(1, int(round(fraction * n_valid))) if n_valid else 0
    mask = torch.zeros_like(valid)
    if k == 0:
        return mask
    scores = torch.where(valid, mag, torch.full_like(mag, -1.0)).flatten()
    idx = torch.topk(scores, k, sorted=False).indices
    mask.view(-1)[idx] = True
    return mask & valid


def moving_mask(gt_motion: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """(H, W) bool: valid query pixels whose GT ΔP (S, H, W, 3) exceeds ``MOVING_EPS`` at some time."""
    return valid & (gt_motion.nan_to_num().norm(dim=-1).amax(dim=0) > MOVING_EPS)


def moving_epe(pred: torch.Tensor, gt: torch.Tensor, moving: torch.Tensor, targets: list[int]) -> torch.Tensor:
    """Plain mean ‖ΔP̂ − ΔP‖ over the ``moving`` (H, W) pixels (any pixel mask) and the K target
    frames; 0 with a graph when the mask is empty.  ``pred`` (K, H, W, 3), ``gt`` (S, H, W, 3)."""
    if not bool(moving.any()):
        return (pred * 0).sum()
    return (pred[:, moving] - gt[targets][:, moving]).norm(dim=-1).mean()


def correspondence_loss(tokens: torch.Tensor, matches: torch.Tensor, query: int, temperature: float) -> torch.Tensor:
    """InfoNCE of the query frame's patch tokens against every other frame's.

    ``tokens`` (S, h, w, D) one level of patch tokens; ``matches`` (S, h·w) long, the matching
    patch of frame k per query patch, -1 for none; cross-entropy of the cosine similarities / τ
    over frame k's patches, mean over the matched (k ≠ q, patch) pairs; 0 with a graph if none."""
    S, h, w, D = tokens.shape
    f = torch.nn.functional.normalize(tokens.reshape(S, h * w, D), dim=-1)
    others = [k for k in range(S) if k != query]
    logits = torch.einsum("nd,kmd->knm", f[query], f[others]) / temperature  # (K, hw, hw)
    tgt = matches[others].to(logits.device)
    valid = tgt >= 0
    if not bool(valid.any()):
        return (tokens * 0).sum()
    return torch.nn.functional.cross_entropy(logits[valid], tgt[valid])


def motion_loss(
    pred: torch.Tensor,
    conf: torch.Tensor,
    gt: torch.Tensor,
    mask: torch.Tensor,
    targets: list[int],
    query: int,
    alpha: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """(ℓ(ΔP̂, ΔP, Σ_M), ℓ(∇ₜΔP̂, ∇ₜΔP, Σ_M)).

    ``pred`` (K, H, W, 3) and ``conf`` (K, H, W) for the target frames ``targets`` (K frame
    indices, the query excluded); ``gt`` (S, H, W, 3) ΔP for every frame (zero at the query);
    ``mask`` (H, W) supervised query pixels.  Frame order = time order."""
    K = len(targets)
    gt_t = gt[targets]
    valid = mask[None].expand(K, -1, -1)
    main = confidence_loss((pred - gt_t).norm(dim=-1), conf, valid, alpha)

    S = gt.shape[0]
    slot = {f: k for k, f in enumerate(targets)}
    zero = torch.zeros_like(pred[0])
    full = [pred[slot[f]] if f in slot else zero for f in range(S)]  # ΔP̂ for every frame
    errs, confs = [], []
    for f in range(S - 1):
        v_pred = full[f + 1] - full[f]
        v_gt = gt[f + 1] - gt[f]
        errs.append((v_pred - v_gt).norm(dim=-1))
        confs.append(conf[slot[f + 1]] if (f + 1) in slot else conf[slot[f]])
    if not errs:
        return main, main * 0
    grad = confidence_loss(torch.stack(errs), torch.stack(confs), mask[None].expand(len(errs), -1, -1), alpha)
    return main, grad


def total_loss(
    out: dict, tgt, cfg: LossConfig, query: int, sparse_fraction: float | None
) -> tuple[torch.Tensor, dict[str, float]]:
    """The weighted sum of all terms and a dict of the terms as floats, before the ``cfg`` weights
    (``cam`` is after ``cfg.cam_parts``, which weigh inside the camera term: logs of runs with
    other ``cam_parts`` are not comparable on it).

    ``out``: ``forward_train``'s outputs; ``tgt``: :class:`fourrc.train.targets.Targets`;
    ``sparse_fraction``: None = supervise all motion GT, else the kept top fraction.  Outputs
    ``forward_train`` skipped (no ``depth`` / ``motion`` key) contribute nothing and log NaN."""
    a = cfg.alpha
    nan = float("nan")
    l_cam = camera_loss(out["pose_enc"], tgt.pose_enc, cfg.cam_parts)
    total = cfg.cam * l_cam
    terms = {"cam": l_cam.item(), "correspondence": nan}
    if cfg.correspondence:
        l_corr = correspondence_loss(out["patch_tokens"], tgt.matches, query, cfg.correspondence_temperature)
        total = total + cfg.correspondence * l_corr
        terms["correspondence"] = l_corr.item()
    if "depth" in out:
        l_depth, l_dgrad = depth_loss(out["depth"], out["depth_conf"], tgt.depth, tgt.depth_valid, a)
        l_ray = ray_loss(out["rays"], out["ray_conf"], tgt.rays, a)
        total = total + cfg.depth * l_depth + cfg.depth_grad * l_dgrad + cfg.ray * l_ray
        terms.update(depth=l_depth.item(), depth_grad=l_dgrad.item(), ray=l_ray.item())
    else:
        terms.update(depth=nan, depth_grad=nan, ray=nan)
    if "motion" in out:
        mask = tgt.motion_valid
        if sparse_fraction is not None:
            mask = sparse_motion_mask(tgt.motion[out["targets"]], tgt.motion_valid, sparse_fraction)
        moving = moving_mask(tgt.motion, tgt.motion_valid)
        parts = [mask & moving, mask & ~moving] if cfg.motion_split else [mask]
        l_mot, l_mgrad = (
            sum(ls)
            for ls in zip(
                *(
                    motion_loss(out["motion"], out["motion_conf"], tgt.motion, m, out["targets"], query, a)
                    for m in parts
                )
            )
        )
        total = total + cfg.motion * l_mot + cfg.motion_grad * l_mgrad
        terms.update(motion=l_mot.item(), motion_grad=l_mgrad.item(), motion_epe=nan, motion_static_epe=nan)
        if cfg.motion_epe:
            l_epe = moving_epe(out["motion"], tgt.motion, moving, out["targets"])
            total = total + cfg.motion_epe * l_epe
            terms["motion_epe"] = l_epe.item()
        if cfg.motion_static_epe:
            l_sepe = moving_epe(out["motion"], tgt.motion, tgt.motion_valid & ~moving, out["targets"])
            total = total + cfg.motion_static_epe * l_sepe
            terms["motion_static_epe"] = l_sepe.item()
    else:
        terms.update(motion=nan, motion_grad=nan, motion_epe=nan, motion_static_epe=nan)
    return total, terms
