"""3D tracking metrics: WorldTrack (St4RTrack, spec B.2) and TAPVid-3D (tapnet, spec B.1).

The two benchmarks share a file format but differ in thresholds, comparison operators, scaling and
occlusion handling, so every result carries a ``protocol`` string naming exactly what produced it.

WorldTrack (world frame = camera of frame 0, no occlusion handling):
    APD = mean over the fixed thresholds {0.1, 0.3, 0.5, 1.0} of the fraction of all T*N points
    with ‖p̂ - p‖ <= threshold; EPE = mean ‖p̂ - p‖ over all T*N points, after one alignment fitted on
    all T*N points of the sequence.  The motion head alone (:func:`motion_metrics`): EPE of the
    displacements P_q(τ) - P_q(t_q) on the moving tracks, after the global-median scale.

TAPVid-3D (tracks in each frame's camera coordinates):
    one scale factor per video, depth-adaptive thresholds δ Z_gt / sqrt(fx fy) for δ in
    {1, 2, 4, 8, 16} px with intrinsics rescaled to a 256-px short side, strict <, over GT-visible
    points; 3D-AJ and OA when predicted visibility is given.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from fourrc.eval.align import Sim3, median_norm_scale, sim3_closed_form, sim3_ransac

WORLDTRACK_THRESHOLDS = (0.1, 0.3, 0.5, 1.0)  # metres; St4RTrack stores them under keys 1/2/4/8
WORLDTRACK_DYNAMIC_MIN_PATH = 0.01  # a track is dynamic when Σ_t ‖p_{t+1} - p_t‖ > this
TAPVID3D_PIXEL_THRESHOLDS = (1, 2, 4, 8, 16)
TAPVID3D_FIXED_METRIC_THRESHOLDS = {1: 0.01, 2: 0.04, 4: 0.16, 8: 0.64, 16: 2.56}
TAPVID3D_EVAL_RESOLUTION = 256

WORLDTRACK_ALIGNMENTS = {
    "global": "worldtrack/global-median",
    "per_traj": "worldtrack/per-traj-median",
    "sim3_closed": "worldtrack/sim3-closed",
    "sim3": "worldtrack/sim3-ransac(seed={seed})",
}


@dataclass(frozen=True)
class TrackResult:
    """One WorldTrack evaluation of one sequence.  ``fractions`` maps each threshold (m) to the
    fraction within it; ``alignment`` records the fitted parameters (scale, rotation, translation
    and, for RANSAC, seed/inliers)."""

    protocol: str
    apd: float
    epe: float
    fractions: dict
    alignment: dict
    num_points: int

    def to_dict(self) -> dict:
        return {
            "protocol": self.protocol,
            "apd": self.apd,
            "epe": self.epe,
            "fractions": {str(k): v for k, v in self.fractions.items()},
            "alignment": self.alignment,
            "num_points": self.num_points,
        }


def _check_tracks(pred: np.ndarray, gt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    pred = np.asarray(pred, dtype=np.float64)
    gt = np.asarray(gt, dtype=np.float64)
    if pred.shape != gt.shape or pred.ndim != 3 or pred.shape[-1] != 3:
        raise ValueError(f"expected pred and gt of the same shape (T, N, 3), got {pred.shape} and {gt.shape}")
    return pred, gt


def worldtrack_dynamic_mask(gt: np.ndarray, min_path: float = WORLDTRACK_DYNAMIC_MIN_PATH) -> np.ndarray:
    """gt (T, N, 3) -> (N,) bool: tracks whose GT path length Σ_t ‖p_{t+1} - p_t‖ exceeds min_path."""
    gt = np.asarray(gt, dtype=np.float64)
    if gt.shape[0] < 2:
        return np.zeros(gt.shape[1], dtype=bool)
    return np.linalg.norm(gt[1:] - gt[:-1], axis=-1).sum(axis=0) > min_path


def worldtrack_gt_in_frame0(tracks_cam: np.ndarray, extrinsics_w2c: np.ndarray) -> np.ndarray:
    """WorldTrack GT loading: re-base the extrinsics so that frame 0's camera is the world
    (w2c_t <- w2c_t w2c_0^-1) and move the per-frame camera-coordinate tracks (T, N, 3) there.
    extrinsics_w2c: (T, 4, 4) or (T, 3, 4).  Returns (T, N, 3) in frame-0 camera coordinates."""
    e = np.asarray(extrinsics_w2c, dtype=np.float64)
    if e.shape[1:] == (3, 4):
        e = np.concatenate([e, np.broadcast_to([0.0, 0.0, 0.0, 1.0], (len(e), 1, 4))], axis=1)
    rebased = e @ np.linalg.inv(e[0])
    c2w = np.linalg.inv(rebased)
    cam = np.asarray(tracks_cam, dtype=np.float64)
    return np.einsum("tij,tnj->tni", c2w[:, :3, :3], cam) + c2w[:, None, :3, 3]


def worldtrack_sample_queries(
    pred_pointmaps: np.ndarray, query_uv: np.ndarray, gt_size: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """St4RTrack's query sampling: the frame-0 GT projections ``query_uv`` (M, 2) = (u, v) in GT
    pixels of an image of size ``gt_size`` = (H, W) are rescaled to the prediction resolution,
    out-of-bounds queries dropped, and the predicted point maps (T, h, w, 3) read at the truncated
    integer pixel (no interpolation).  Returns the predicted tracks (T, M', 3) and the kept mask
    (M,) (apply it to the GT tracks too)."""
    pred = np.asarray(pred_pointmaps)
    h, w = pred.shape[1:3]
    uv = np.asarray(query_uv, dtype=np.float64) * np.array([w, h]) / np.array([gt_size[1], gt_size[0]])
    keep = (uv[:, 0] >= 0) & (uv[:, 0] < w) & (uv[:, 1] >= 0) & (uv[:, 1] < h)
    uv = uv[keep]
    return pred[:, uv[:, 1].astype(int), uv[:, 0].astype(int)], keep


def worldtrack_metrics(
    pred: np.ndarray,
    gt: np.ndarray,
    alignment: str = "global",
    seed: int = 0,
    subset: str = "all",
) -> TrackResult:
    """WorldTrack APD/EPE of predicted tracks.

    pred, gt: (T, N, 3) positions in the frame-0 camera frame (N tracks, or N = H*W pixels for
    dense tracking).  alignment: ``global`` (median-norm scale), ``per_traj`` (median-norm scale per
    track), ``sim3_closed`` (closed-form Sim(3)), ``sim3`` (seeded RANSAC Sim(3)); all fitted on all
    T*N points.  subset: ``all`` or ``dynamic`` (only tracks with GT path > 0.01, the alignment
    re-fitted on them).  Non-finite predictions are left out of the fit and of both averages
    (Open-d4rt's handling; identical to St4RTrack when everything is finite).
    """
    pred, gt = _check_tracks(pred, gt)
    if alignment not in WORLDTRACK_ALIGNMENTS:
        raise ValueError(f"unknown alignment {alignment!r}; one of {sorted(WORLDTRACK_ALIGNMENTS)}")
    protocol = WORLDTRACK_ALIGNMENTS[alignment].format(seed=seed)
    if subset == "dynamic":
        keep = worldtrack_dynamic_mask(gt)
        pred, gt = pred[:, keep], gt[:, keep]
        protocol += "/dynamic"
    elif subset != "all":
        raise ValueError("subset must be 'all' or 'dynamic'")
    if pred.shape[1] == 0:
        nan = float("nan")
        return TrackResult(protocol, nan, nan, {t: nan for t in WORLDTRACK_THRESHOLDS}, {}, 0)

    finite = np.isfinite(pred).all(axis=-1) & np.isfinite(gt).all(axis=-1)  # (T, N)
    if alignment == "global":
        scale = worldtrack_global_scale(pred, gt)
        aligned = pred * scale
        params = Sim3(scale, np.eye(3), np.zeros(3)).to_dict()
    elif alignment == "per_traj":
        eps = 1e-12
        gn = np.where(finite, np.maximum(np.linalg.norm(gt, axis=-1), eps), np.nan)
        pn = np.where(finite, np.maximum(np.linalg.norm(pred, axis=-1), eps), np.nan)
        has = finite.any(axis=0)
        with np.errstate(invalid="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN tracks: scale 1 below
            scales = np.nanmedian(gn, axis=0) / np.maximum(np.nanmedian(pn, axis=0), eps)
        scales = np.where(has, scales, 1.0)
        aligned = pred * scales[None, :, None]
        params = {"per_track_scale": scales.tolist()}
    else:
        src, dst = pred[finite], gt[finite]
        if len(src) < 3:
            nan = float("nan")
            return TrackResult(protocol, nan, nan, {t: nan for t in WORLDTRACK_THRESHOLDS}, {}, int(finite.sum()))
        if alignment == "sim3_closed":
            sim = sim3_closed_form(src, dst)
            params = sim.to_dict()
        else:
            fit = sim3_ransac(src, dst, seed=seed)
            sim = fit.sim3
            params = fit.to_dict()
        aligned = sim.apply(pred)

    apd, epe, fractions, count = worldtrack_scores(aligned, gt)
    return TrackResult(protocol, apd, epe, fractions, params, count)


def worldtrack_global_scale(pred: np.ndarray, gt: np.ndarray) -> float:
    """The ``worldtrack/global-median`` scale of tracks pred, gt (T, N, 3): median‖gt‖ / median‖pred‖
    (:func:`fourrc.eval.align.median_norm_scale`) over the points finite in both."""
    pred, gt = _check_tracks(pred, gt)
    finite = np.isfinite(pred).all(axis=-1) & np.isfinite(gt).all(axis=-1)
    return median_norm_scale(pred[finite], gt[finite])


def worldtrack_scores(aligned: np.ndarray, gt: np.ndarray) -> tuple[float, float, dict, int]:
    """APD, EPE, per-threshold fractions and point count of already aligned tracks (..., 3)
    against gt (..., 3): fraction with ‖p̂ - p‖ <= thr (inclusive) over the finite distances for
    thr in (0.1, 0.3, 0.5, 1.0), APD their mean, EPE the mean distance."""
    dists = np.linalg.norm(np.asarray(aligned, np.float64) - np.asarray(gt, np.float64), axis=-1)
    ok = np.isfinite(dists)
    total = max(int(ok.sum()), 1)
    fractions = {thr: float(np.sum(ok & (dists <= thr)) / total) for thr in WORLDTRACK_THRESHOLDS}
    apd = float(np.mean(list(fractions.values())))
    epe = float(np.mean(dists[ok])) if ok.any() else float("inf")
    return apd, epe, fractions, int(ok.sum())


def worldtrack_all(pred: np.ndarray, gt: np.ndarray, seed: int = 0, ransac: bool = True) -> dict[str, TrackResult]:
    """Every WorldTrack variant of one sequence, keyed by protocol: global, per-traj, sim3-closed,
    (optionally) seeded RANSAC, and the dynamic-subset global and sim3-closed re-fits."""
    runs = [("global", "all"), ("per_traj", "all"), ("sim3_closed", "all")]
    if ransac:
        runs.append(("sim3", "all"))
    runs += [("global", "dynamic"), ("sim3_closed", "dynamic")]
    out = {}
    for alignment, subset in runs:
        r = worldtrack_metrics(pred, gt, alignment=alignment, seed=seed, subset=subset)
        out[r.protocol] = r
    return out


@dataclass(frozen=True)
class MotionResult:
    """The motion head's error on one sequence (:func:`motion_metrics`): ``epe`` in GT units,
    ``scale`` the alignment's, ``num_points`` the (track, time) pairs averaged, ``num_tracks``
    the tracks in the subset."""

    protocol: str
    epe: float
    scale: float
    num_points: int
    num_tracks: int

    def to_dict(self) -> dict:
        return {
            "protocol": self.protocol,
            "epe": self.epe,
            "scale": self.scale,
            "num_points": self.num_points,
            "num_tracks": self.num_tracks,
        }


def motion_metrics(
    pred: np.ndarray,
    gt: np.ndarray,
    query: int,
    pred_motion: np.ndarray | None = None,
    subset: str = "dynamic",
) -> MotionResult:
    """Motion EPE of the motion head alone (protocol ``motion/global-median/dynamic``).

    pred, gt: (T, N, 3) positions P_q(τ) of the points seen at frame ``query`` = q, at every
    frame's time, in the frame-0 camera frame.  The predicted displacement ΔP̂(τ) = P̂_q(τ) - P̂_q(t_q)
    (``pred_motion`` (T, N, 3) when given: the same difference taken before a rigid change of frame,
    so that a static prediction is exactly 0) is compared with the GT ΔP(τ) = P_q(τ) - P_q(t_q)
    on the moving tracks (``subset="dynamic"``: :func:`worldtrack_dynamic_mask`, the tracks of
    ``worldtrack_metrics(..., subset="dynamic")``; or ``"all"``) and all τ ≠ t_q, after the
    ``worldtrack/global-median`` scale of the positions of those tracks
    (:func:`worldtrack_global_scale`, the alignment of the dynamic dense score):
    EPE = mean ‖s ΔP̂ - ΔP‖ over the finite (track, time) pairs.  A zero-motion prediction scores
    the mean GT displacement.  NaN when the subset is empty.
    """
    pred, gt = _check_tracks(pred, gt)
    T = gt.shape[0]
    if not 0 <= query < T:
        raise ValueError(f"query frame {query} outside 0..{T - 1}")
    if pred_motion is None:
        pred_motion = pred - pred[query][None]
    pred_motion = np.asarray(pred_motion, dtype=np.float64)
    if pred_motion.shape != gt.shape:
        raise ValueError(f"pred_motion must have the shape {gt.shape} of gt, got {pred_motion.shape}")
    protocol = "motion/global-median"
    if subset == "dynamic":
        keep = worldtrack_dynamic_mask(gt)
        pred, gt, pred_motion = pred[:, keep], gt[:, keep], pred_motion[:, keep]
        protocol += "/dynamic"
    elif subset != "all":
        raise ValueError("subset must be 'all' or 'dynamic'")
    nan = float("nan")
    n_tracks = gt.shape[1]
    if n_tracks == 0 or T < 2:
        return MotionResult(protocol, nan, nan, 0, n_tracks)
    finite = np.isfinite(pred).all(axis=-1) & np.isfinite(gt).all(axis=-1)
    if not finite.any():
        return MotionResult(protocol, nan, nan, 0, n_tracks)
    scale = worldtrack_global_scale(pred, gt)
    others = np.arange(T) != query
    gt_motion = gt[others] - gt[query][None]
    dists = np.linalg.norm(scale * pred_motion[others] - gt_motion, axis=-1)  # (T - 1, N)
    ok = np.isfinite(dists)
    epe = float(np.mean(dists[ok])) if ok.any() else nan
    return MotionResult(protocol, epe, float(scale), int(ok.sum()), n_tracks)


def mean_over_sequences(results: list, keys: tuple[str, ...] = ("apd", "epe")) -> dict:
    """Plain mean over sequences of one protocol (NaNs skipped, as St4RTrack / TAPVid-3D / CUT3R
    pose).  results: result objects with a ``protocol`` attribute and the given keys."""
    protocols = {r.protocol for r in results}
    if len(protocols) != 1:
        raise ValueError(f"results mix protocols: {sorted(protocols)}")
    out = {"protocol": protocols.pop(), "num_sequences": len(results)}
    for k in keys:
        vals = np.array([getattr(r, k) for r in results], dtype=np.float64)
        out[k] = float(np.nanmean(vals)) if np.isfinite(vals).any() else float("nan")
    return out


# --------------------------------------------------------------------------------------- TAPVid-3D
@dataclass(frozen=True)
class TapVid3DResult:
    """One TAPVid-3D evaluation of one video (fractions in [0, 1]; papers print x100)."""

    protocol: str
    apd: float
    pts_within: dict
    scale: float | np.ndarray
    aj: float | None = None
    jaccard: dict | None = None
    oa: float | None = None
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        scale = self.scale.tolist() if isinstance(self.scale, np.ndarray) else self.scale
        return {
            "protocol": self.protocol,
            "apd": self.apd,
            "pts_within": {str(k): v for k, v in self.pts_within.items()},
            "aj": self.aj,
            "jaccard": None if self.jaccard is None else {str(k): v for k, v in self.jaccard.items()},
            "oa": self.oa,
            "scale": scale,
        }


def _fx_fy(intrinsics: np.ndarray) -> tuple[float, float]:
    k = np.asarray(intrinsics, dtype=np.float64)
    if k.shape == (3, 3):
        return float(k[0, 0]), float(k[1, 1])
    if k.shape == (4,):
        return float(k[0]), float(k[1])
    raise ValueError("intrinsics must be (3, 3) or fx_fy_cx_cy (4,)")


def tapvid3d_metrics(
    pred_tracks: np.ndarray,
    gt_tracks: np.ndarray,
    gt_visible: np.ndarray,
    intrinsics: np.ndarray,
    image_size: tuple[int, int],
    pred_visible: np.ndarray | None = None,
    scaling: str = "median",
    query_frames: np.ndarray | None = None,
    use_fixed_metric_threshold: bool = False,
) -> TapVid3DResult:
    """TAPVid-3D metrics of one video.

    pred_tracks, gt_tracks: (T, N, 3) in each frame's camera coordinates; gt_visible (T, N) bool;
    intrinsics: (3, 3) or fx_fy_cx_cy (4,) at ``image_size`` = (H, W), rescaled here by
    256 / min(H, W); pred_visible: (T, N) bool or None (then APD only, and the scale uses every
    GT-visible point).  scaling: ``median`` (default; median‖p‖ ratio over the points visible in
    both GT and prediction), ``mean``, ``none``, or ``per_trajectory`` (needs ``query_frames`` (N,):
    Z_gt / Ẑ at each track's query frame).  Within test: ‖p̂ s - p‖² < τ² with τ = δ Z_gt / sqrt(fx fy)
    (or the fixed metric radii with ``use_fixed_metric_threshold``).
    """
    pred = np.asarray(pred_tracks, dtype=np.float64)
    gt = np.asarray(gt_tracks, dtype=np.float64)
    visible = np.asarray(gt_visible, dtype=bool)
    if pred.shape != gt.shape or pred.ndim != 3 or visible.shape != gt.shape[:2]:
        raise ValueError("expected pred/gt (T, N, 3) and gt_visible (T, N)")
    pred_vis = None if pred_visible is None else np.asarray(pred_visible, dtype=bool)
    pred_occ = np.zeros_like(visible) if pred_vis is None else ~pred_vis
    gt_occ = ~visible

    pred_norms = np.sqrt(np.maximum(1e-12, np.sum(pred**2, axis=-1)))
    gt_norms = np.sqrt(np.maximum(1e-12, np.sum(gt**2, axis=-1)))
    if scaling in ("median", "mean"):
        both = ~(gt_occ | pred_occ)
        agg = np.nanmedian if scaling == "median" else np.nanmean  # tapnet's: a NaN prediction does not void the scale
        scale = float(agg(gt_norms[both]) / agg(pred_norms[both])) if both.any() else float("nan")
    elif scaling == "none":
        scale = 1.0
    elif scaling == "per_trajectory":
        if query_frames is None:
            raise ValueError("per_trajectory scaling needs query_frames (N,)")
        q = np.round(np.asarray(query_frames)).astype(np.int64)
        cols = np.arange(gt.shape[1])
        scale = np.maximum(gt[q, cols, 2], 1e-12) / np.maximum(pred[q, cols, 2], 1e-12)  # (N,)
    else:
        raise ValueError(f"unsupported scaling {scaling!r}")
    scaled = pred * (scale[None, :, None] if isinstance(scale, np.ndarray) else scale)

    fx, fy = _fx_fy(intrinsics)
    r = TAPVID3D_EVAL_RESOLUTION / min(image_size)
    multiplier = gt[..., 2] / np.sqrt((fx * r) * (fy * r))
    sq_err = np.sum((scaled - gt) ** 2, axis=-1)
    n_visible = visible.sum()
    pts_within, jaccard = {}, {}
    for delta in TAPVID3D_PIXEL_THRESHOLDS:
        tau = TAPVID3D_FIXED_METRIC_THRESHOLDS[delta] if use_fixed_metric_threshold else delta * multiplier
        within = sq_err < np.square(tau)
        correct = within & visible
        pts_within[delta] = float(correct.sum() / n_visible) if n_visible else float("nan")
        if pred_vis is not None:
            tp = (correct & pred_vis).sum()
            fp = ((~visible & pred_vis) | (~within & pred_vis)).sum()
            jaccard[delta] = float(tp / (n_visible + fp)) if (n_visible + fp) else float("nan")
    apd = float(np.mean(list(pts_within.values())))
    name = {"median": "median", "mean": "mean", "none": "none", "per_trajectory": "per-trajectory"}[scaling]
    protocol = f"tapvid3d/{name}-{'fixed-metric' if use_fixed_metric_threshold else 'depth-adaptive'}"
    if pred_vis is None:
        return TapVid3DResult(protocol, apd, pts_within, scale)
    oa = float(np.mean(pred_occ == gt_occ))
    return TapVid3DResult(protocol, apd, pts_within, scale, float(np.mean(list(jaccard.values()))), jaccard, oa)
