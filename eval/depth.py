"""Video-depth metrics as CUT3R's ``depth_evaluation`` computes them (spec B.4).

One alignment per **sequence** (all frames stacked), fitted on the valid pixels GT > 0 and
GT < max_depth:

- ``scale`` (CUT3R ``align_with_scale``): L1 scale by Weiszfeld IRLS, s0 = mean(d) / mean(d̂), 10
  iterations of s <- Σ w d̂ d / Σ w d̂² with w = 1 / (|s d̂ - d| + 1e-8), then s >= 1e-3.
- ``scale&shift`` (``align_with_lad2``): min Σ|s d̂ + t - d| by Adam (lr 1e-4, <= 1000 iterations,
  stop when |Δloss| < 1e-6), s0 = median(d) / median(d̂), t0 = 0.  Uses torch (imported lazily).
- ``median``: s = median(d) / median(d̂) (CUT3R's default when no flag is set).
- ``metric``: no alignment.

Medians are torch.median's (the lower middle element for an even count), as in the reference;
arithmetic is float64 except the Adam fit, which runs in the inputs' dtype like the reference.
Then optional clipping of the aligned prediction (``post_clip_min``/``post_clip_max``, e.g. 70 on
Sintel); AbsRel = mean |d̂ - d| / d; the prediction is clamped to >= 1e-5 before the log and ratio
metrics; δ<1.25^k = mean [max(d̂/d, d/d̂) < 1.25^k].  Sequences are aggregated with a
valid-pixel-weighted mean (:func:`aggregate_depth`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ALIGNMENTS = ("scale", "scale&shift", "median", "metric")


def lower_median(x: np.ndarray) -> float:
    """torch.median semantics: the lower of the two middle values for an even count."""
    x = np.asarray(x).reshape(-1)
    k = (x.size - 1) // 2
    return float(np.partition(x, k)[k])


def align_scale_weiszfeld(pred: np.ndarray, gt: np.ndarray, iterations: int = 10) -> float:
    """L1 scale (Weiszfeld IRLS) of pred (M,) onto gt (M,), CUT3R ``align_with_scale``."""
    pred = np.asarray(pred, dtype=np.float64)
    gt = np.asarray(gt, dtype=np.float64)
    s = np.nanmean(gt) / np.nanmean(pred)
    for _ in range(iterations):
        w = 1.0 / (np.abs(s * pred - gt) + 1e-8)
        s = np.sum(w * pred * gt) / np.sum(w * pred**2)
    return float(max(s, 1e-3))


def align_scale_shift_adam(
    pred: np.ndarray, gt: np.ndarray, lr: float = 1e-4, max_iters: int = 1000, tol: float = 1e-6
) -> tuple[float, float]:
    """L1 scale and shift of pred (M,) onto gt (M,) by Adam, CUT3R ``align_with_lad2`` /
    ``absolute_value_scaling2`` (loss = Σ|s d̂ + t - d|, the step is taken before the |Δloss| test).
    Runs in the inputs' floating dtype, like the reference."""
    import torch

    p = torch.from_numpy(np.ascontiguousarray(pred))
    g = torch.from_numpy(np.ascontiguousarray(gt))
    s0 = lower_median(gt) / lower_median(pred)
    s = torch.tensor([s0], requires_grad=True, dtype=p.dtype)
    t = torch.tensor([0.0], requires_grad=True, dtype=p.dtype)
    opt = torch.optim.Adam([s, t], lr=lr)
    prev = None
    for _ in range(max_iters):
        opt.zero_grad()
        loss = torch.sum(torch.abs(s * p + t - g))
        loss.backward()
        opt.step()
        if prev is not None and abs(prev - loss.item()) < tol:
            break
        prev = loss.item()
    return float(s.detach().item()), float(t.detach().item())


@dataclass(frozen=True)
class DepthResult:
    protocol: str
    abs_rel: float
    delta_1_25: float
    sq_rel: float
    rmse: float
    log_rmse: float
    delta_1_25_2: float
    delta_1_25_3: float
    valid_pixels: int
    scale: float
    shift: float

    def to_dict(self) -> dict:
        return dict(self.__dict__)


def depth_metrics(
    pred: np.ndarray,
    gt: np.ndarray,
    alignment: str = "scale",
    max_depth: float | None = None,
    post_clip_min: float | None = None,
    post_clip_max: float | None = None,
    mask: np.ndarray | None = None,
    lr: float = 1e-4,
    max_iters: int = 1000,
) -> DepthResult:
    """Depth metrics of one sequence.

    pred, gt: (T, H, W) (or any equal shapes) depth, the prediction already resized to the GT size
    (see :func:`resize_to`).  alignment: one of ``ALIGNMENTS``.  max_depth: GT upper bound of the
    valid mask (Sintel/Bonn 70, KITTI None).  mask: optional extra (T, H, W) bool applied to the
    metrics after the alignment, like CUT3R's ``custom_mask``.
    """
    if alignment not in ALIGNMENTS:
        raise ValueError(f"unknown alignment {alignment!r}; one of {ALIGNMENTS}")
    pred = np.asarray(pred)
    gt = np.asarray(gt)
    if pred.shape != gt.shape:
        raise ValueError(f"pred {pred.shape} and gt {gt.shape} differ; resize the prediction first")
    valid = (gt > 0) & (gt < max_depth) if max_depth is not None else gt > 0
    d_hat, d = pred[valid], gt[valid]
    protocol = f"cut3r/{alignment}"
    if d.size == 0:
        return DepthResult(protocol, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, float("nan"), float("nan"))
    scale, shift = 1.0, 0.0
    if alignment == "scale":
        scale = align_scale_weiszfeld(d_hat, d)
    elif alignment == "scale&shift":
        scale, shift = align_scale_shift_adam(d_hat, d, lr=lr, max_iters=max_iters)
    elif alignment == "median":
        scale = lower_median(d) / lower_median(d_hat)
    aligned = scale * d_hat.astype(np.float64) + shift
    if post_clip_min is not None:
        aligned = np.maximum(aligned, post_clip_min)
    if post_clip_max is not None:
        aligned = np.minimum(aligned, post_clip_max)
    d = d.astype(np.float64)
    if mask is not None:
        keep = np.asarray(mask, dtype=bool)[valid]
        aligned, d = aligned[keep], d[keep]
        if d.size == 0:
            return DepthResult(protocol, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, scale, shift)
    abs_rel = float(np.mean(np.abs(aligned - d) / d))
    sq_rel = float(np.mean((aligned - d) ** 2 / d))
    rmse = float(np.sqrt(np.mean((aligned - d) ** 2)))
    clamped = np.maximum(aligned, 1e-5)
    log_rmse = float(np.sqrt(np.mean((np.log(clamped) - np.log(d)) ** 2)))
    ratio = np.maximum(clamped / d, d / clamped)
    return DepthResult(
        protocol,
        abs_rel,
        float(np.mean(ratio < 1.25)),
        sq_rel,
        rmse,
        log_rmse,
        float(np.mean(ratio < 1.25**2)),
        float(np.mean(ratio < 1.25**3)),
        int(d.size),
        float(scale),
        float(shift),
    )


METRIC_KEYS = ("abs_rel", "delta_1_25", "sq_rel", "rmse", "log_rmse", "delta_1_25_2", "delta_1_25_3")


def aggregate_depth(results: list[DepthResult]) -> dict:
    """Valid-pixel-weighted mean of each metric over sequences of one protocol (CUT3R's
    ``np.average(..., weights=valid_pixels)``)."""
    protocols = {r.protocol for r in results}
    if len(protocols) != 1:
        raise ValueError(f"results mix protocols: {sorted(protocols)}")
    weights = np.array([r.valid_pixels for r in results], dtype=np.float64)
    out = {"protocol": protocols.pop(), "num_sequences": len(results), "valid_pixels": int(weights.sum())}
    for k in METRIC_KEYS:
        out[k] = float(np.average([getattr(r, k) for r in results], weights=weights))
    return out


def resize_to(pred: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Resize predicted depth (T, h, w) to the GT size (H, W) with bicubic interpolation
    (cv2.INTER_CUBIC, as CUT3R's evaluation), frame by frame.  Returns (T, H, W) float32."""
    import cv2

    pred = np.asarray(pred, dtype=np.float32)
    h, w = size
    return np.stack([cv2.resize(f, (w, h), interpolation=cv2.INTER_CUBIC) for f in pred])
