"""Baselines that need no learning, in the same output format as the model (``evaluate.Prediction``).

- :func:`zero_motion`: the model's own geometry (depth, cameras, point maps) with everything
  static, P_i(τ) = P_i.  Isolates what the motion head adds: its depth and camera numbers are the
  model's by construction.
- :func:`static_scene`: no image information at all: a constant depth (1) for every pixel, the
  identity camera for every frame (intrinsics of a fixed 60° field of view across the long side),
  and zero motion.  It is the "constant depth", "static identity camera" and "zero motion with the
  identity-camera constant-depth geometry" baseline at once.

:func:`pose_metrics_constant` scores a trajectory whose camera centres all coincide (the identity
camera).  The CUT3R/evo Sim(3) Umeyama alignment is undefined there (zero variance; evo raises,
and so does :func:`fourrc.eval.pose.umeyama`), so the baseline gets the *best* alignment any
Sim(3) can give a single point: all centres on the GT centroid (rotation: identity, irrelevant to
the scores of a constant trajectory).  ATE is then the RMS distance of the GT centres to their
centroid, RPE the GT's own relative motion: an optimistic score for the baseline.
"""

from __future__ import annotations

import math

import numpy as np

from fourrc.eval import metrics as M

STATIC_FOV_DEG = 60.0


def zero_motion(pred):
    """The prediction ``pred`` with all motion removed (its geometry kept)."""
    from .evaluate import Prediction

    T = pred.points.shape[0]
    mid = pred.query_dense
    return Prediction(
        depth=pred.depth,
        extrinsics=pred.extrinsics,
        intrinsics=pred.intrinsics,
        points=pred.points,
        dense=np.repeat(pred.points[mid][None], T, axis=0),
        from_first=np.repeat(pred.points[0][None], T, axis=0),
        query_dense=mid,
    )


def static_intrinsics(height: int, width: int, fov_deg: float = STATIC_FOV_DEG) -> np.ndarray:
    """(3, 3) pinhole with ``fov_deg`` across the longer side, principal point (W/2, H/2) as the
    model's and the synthetic scenes' (DA3's convention, ``synth.geometry.intrinsics_from_fov``)."""
    f = 0.5 * max(height, width) / math.tan(0.5 * math.radians(fov_deg))
    return np.array([[f, 0.0, width / 2.0], [0.0, f, height / 2.0], [0.0, 0.0, 1.0]])


def static_scene(frames: int, height: int, width: int, query_dense: int):
    """Constant depth 1, identity cameras, zero motion (see the module docstring)."""
    from .evaluate import Prediction

    K = static_intrinsics(height, width)
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    pts = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones_like(u)], axis=-1)
    points = np.broadcast_to(pts, (frames, height, width, 3)).astype(np.float32)
    ext = np.broadcast_to(np.eye(4)[:3], (frames, 3, 4)).copy()
    return Prediction(
        depth=np.ones((frames, height, width), np.float32),
        extrinsics=ext,
        intrinsics=np.broadcast_to(K, (frames, 3, 3)).copy(),
        points=points,
        dense=points.copy(),
        from_first=points.copy(),
        query_dense=query_dense,
    )


def is_constant_trajectory(w2c: np.ndarray, tol: float = 1e-9) -> bool:
    """True when all camera centres coincide (Umeyama undefined)."""
    c = M.c2w_from_w2c(w2c)[:, :3, 3]
    return bool(np.all(np.abs(c - c[0]) <= tol))


def pose_metrics_constant(est_w2c: np.ndarray, ref_w2c: np.ndarray) -> M.PoseResult:
    """ATE / RPE of a constant-centre trajectory, best-case aligned (module docstring)."""
    est = M.c2w_from_w2c(est_w2c)
    ref = M.c2w_from_w2c(ref_w2c)
    aligned = est.copy()
    aligned[:, :3, 3] = ref[:, :3, 3].mean(axis=0)
    rt, rr = M.rpe(aligned, ref, delta=1)
    return M.PoseResult(
        M.POSE_PROTOCOL,
        M.ate(aligned, ref),
        rt,
        rr,
        {"degenerate": "constant camera centre: placed on the GT centroid (best Sim(3))"},
        len(aligned),
    )
