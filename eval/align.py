"""Alignments used by the evaluation protocols of the 4RC paper's experiments (§4; stated in ``eval/metrics.py``), numpy only.

- :func:`umeyama` — Umeyama (1991) Sim(3)/SE(3) least squares exactly as evo 1.38.1's
  ``geometry.umeyama_alignment`` (camera-pose protocol B.3): covariance Σ_xy = 1/n Σ (y-μy)(x-μx)ᵀ
  = U D Vᵀ, S = diag(1, 1, -1) iff det(U) det(V) < 0, R = U S Vᵀ, c = tr(D S) / σx², t = μy - c R μx.
- :func:`sim3_closed_form` — St4RTrack's ``_estimate_sim3_closed_form`` (WorldTrack B.2):
  H = Âᵀ B̂ = U S Vᵀ, R = V Uᵀ, the last row of Vᵀ negated when det(R) < 0, s = Σσ_i / (Σ‖â‖² +
  1e-12) (the *unsigned* singular-value sum, as in the reference code), t = b̄ - s R ā.
- :func:`sim3_ransac` — St4RTrack's ``estimate_sim3(ransac=True)`` with Open-d4rt's seeding.
- :func:`median_norm_scale` — WorldTrack "global": median‖gt‖ / median‖pred‖.

Every function maps ``src`` onto ``dst``: dst ≈ s R src + t.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Sim3:
    """x -> scale * rotation @ x + translation."""

    scale: float
    rotation: np.ndarray  # (3, 3)
    translation: np.ndarray  # (3,)

    @staticmethod
    def identity() -> Sim3:
        return Sim3(1.0, np.eye(3), np.zeros(3))

    def apply(self, points: np.ndarray) -> np.ndarray:
        """points (..., 3) -> (..., 3)."""
        return self.scale * (np.asarray(points, dtype=np.float64) @ self.rotation.T) + self.translation

    def matrix(self) -> np.ndarray:
        """4x4 homogeneous similarity."""
        m = np.eye(4)
        m[:3, :3] = self.scale * self.rotation
        m[:3, 3] = self.translation
        return m

    def to_dict(self) -> dict:
        return {
            "scale": float(self.scale),
            "rotation": np.asarray(self.rotation).tolist(),
            "translation": np.asarray(self.translation).tolist(),
        }


def _as_points(x: np.ndarray) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"expected points of shape (N, 3), got {x.shape}")
    return x


def umeyama(src: np.ndarray, dst: np.ndarray, with_scale: bool = True, allow_rank_one: bool = False) -> Sim3:
    """Umeyama alignment of src (N, 3) onto dst (N, 3), evo's formulation (see module doc).
    Raises ValueError on a degenerate (rank < 2) covariance, like evo, unless ``allow_rank_one``
    and the rank is 1 (src or dst collinear: a camera moving along a straight line).  The rotation
    about that line is then undetermined; SVD's solution is one optimum, and every optimum gives
    the same aligned distances to the collinear side (a rotation about a line keeps distances to
    its points), so ATE and RPE do not depend on the choice.  Rank 0 (a constant side) still
    raises."""
    x, y = _as_points(src), _as_points(dst)
    if x.shape != y.shape:
        raise ValueError("src and dst must have the same shape")
    n = x.shape[0]
    mx, my = x.mean(axis=0), y.mean(axis=0)
    xc, yc = x - mx, y - my
    sigma_x = np.sum(xc * xc) / n
    cov = yc.T @ xc / n
    u, d, vt = np.linalg.svd(cov)
    if np.count_nonzero(d > np.finfo(d.dtype).eps) < (1 if allow_rank_one else 2):
        raise ValueError("degenerate covariance rank, Umeyama alignment is not possible")
    s = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0.0:
        s[2, 2] = -1.0
    rot = u @ s @ vt
    c = float(np.trace(np.diag(d) @ s) / sigma_x) if with_scale else 1.0
    return Sim3(c, rot, my - c * rot @ mx)


def sim3_closed_form(src: np.ndarray, dst: np.ndarray) -> Sim3:
    """WorldTrack closed-form Sim(3) of src (N, 3) onto dst (N, 3) (see module doc).
    Raises numpy.linalg.LinAlgError if the SVD does not converge."""
    a, b = _as_points(src), _as_points(dst)
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    ac, bc = a - ca, b - cb
    u, sv, vt = np.linalg.svd(ac.T @ bc)
    rot = vt.T @ u.T
    if np.linalg.det(rot) < 0:
        vt = vt.copy()
        vt[-1, :] *= -1
        rot = vt.T @ u.T
    scale = float(np.sum(sv) / (np.sum(ac**2) + 1e-12))
    return Sim3(scale, rot, cb - scale * rot @ ca)


_RANSAC_CHUNK = 16


def _closed_form_batch(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`sim3_closed_form` of B point sets a, b (B, k, 3) at once, the same arithmetic per set.
    Returns scale (B,), R (B, 3, 3), t (B, 3) and ok (B,) bool (False where the SVD failed)."""
    ca, cb = a.mean(axis=1, keepdims=True), b.mean(axis=1, keepdims=True)
    ac, bc = a - ca, b - cb
    h = np.swapaxes(ac, 1, 2) @ bc
    ok = np.ones(len(a), dtype=bool)
    try:
        u, sv, vt = np.linalg.svd(h)
    except np.linalg.LinAlgError:  # find the failing sets one by one
        u, sv, vt = np.zeros_like(h), np.zeros(h.shape[:2]), np.zeros_like(h)
        for i in range(len(h)):
            try:
                u[i], sv[i], vt[i] = np.linalg.svd(h[i])
            except np.linalg.LinAlgError:
                ok[i] = False
    rot = np.swapaxes(vt, 1, 2) @ np.swapaxes(u, 1, 2)
    flip = np.linalg.det(rot) < 0
    if flip.any():
        vt = vt.copy()
        vt[flip, -1, :] *= -1
        rot[flip] = np.swapaxes(vt[flip], 1, 2) @ np.swapaxes(u[flip], 1, 2)
    scale = np.sum(sv, axis=1) / (np.sum(ac**2, axis=(1, 2)) + 1e-12)
    trans = cb[:, 0] - scale[:, None] * np.einsum("bij,bj->bi", rot, ca[:, 0])
    return scale, rot, trans, ok


@dataclass(frozen=True)
class RansacSim3:
    """Result of :func:`sim3_ransac`: the refitted transform and how it was obtained."""

    sim3: Sim3
    seed: int
    num_fit_points: int  # correspondences RANSAC ran on (after the subsample)
    num_inliers: int  # inliers of the best minimal model on those points
    refit: bool  # re-fitted in closed form on the inliers (>= 3 inliers)
    fallback: bool  # no minimal model could be fitted: closed form on all points
    params: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {
            **self.sim3.to_dict(),
            "seed": self.seed,
            "num_fit_points": self.num_fit_points,
            "num_inliers": self.num_inliers,
            "refit": self.refit,
            "fallback": self.fallback,
            **self.params,
        }


def sim3_ransac(
    src: np.ndarray,
    dst: np.ndarray,
    seed: int = 0,
    iterations: int = 1000,
    inlier_threshold: float = 0.05,
    max_points: int = 16384,
) -> RansacSim3:
    """WorldTrack RANSAC Sim(3) of src (N, 3) onto dst (N, 3).

    1. If N > max_points, subsample max_points correspondences without replacement
       (``default_rng(seed).choice``, as Open-d4rt).
    2. ``iterations`` times (one ``default_rng(seed)`` stream): fit :func:`sim3_closed_form` to 3
       distinct random points, count inliers ‖s R a + t - b‖ < inlier_threshold (strict, dst units).
    3. Keep the first model with the most inliers; re-fit in closed form on its inliers if there
       are >= 3, else keep the minimal model; if no model could be fitted, closed form on all.
    """
    a, b = _as_points(src), _as_points(dst)
    if a.shape != b.shape:
        raise ValueError("src and dst must have the same shape")
    if a.shape[0] < 3:
        raise ValueError("need >= 3 correspondences for Sim(3)")
    if a.shape[0] > max_points:
        pick = np.random.default_rng(seed).choice(a.shape[0], size=max_points, replace=False)
        a, b = a[pick], b[pick]
    n = a.shape[0]
    rng = np.random.default_rng(seed)
    subsets = (
        np.stack([rng.choice(n, size=3, replace=False) for _ in range(int(iterations))])
        if iterations
        else (np.zeros((0, 3), np.int64))
    )
    a_t, b_t = np.ascontiguousarray(a.T), np.ascontiguousarray(b.T)
    best_count, best_model, best_mask = -1, None, None
    for start in range(0, len(subsets), _RANSAC_CHUNK):  # vectorised over a chunk of minimal models
        chunk = subsets[start : start + _RANSAC_CHUNK]
        scale, rot, trans, ok = _closed_form_batch(a[chunk], b[chunk])
        if not ok.any():
            continue
        # (k, 3, n) moved points; einsum rather than a GEMM: no BLAS threads for these thin products
        diff = np.einsum("kij,jn->kin", rot[ok], a_t)
        diff *= scale[ok][:, None, None]
        diff += trans[ok][:, :, None]
        diff -= b_t[None]
        diff *= diff
        dist = diff[:, 0] + diff[:, 1]
        dist += diff[:, 2]
        masks = np.sqrt(dist, out=dist) < inlier_threshold  # (k, n): ‖s R a + t - b‖ < threshold
        counts = masks.sum(axis=1)
        j = int(np.argmax(counts))  # the first of the best in this chunk, as a sequential scan keeps
        if counts[j] > best_count:
            i = np.nonzero(ok)[0][j]
            best_count, best_model, best_mask = int(counts[j]), Sim3(float(scale[i]), rot[i], trans[i]), masks[j]
    params = {"iterations": int(iterations), "inlier_threshold": float(inlier_threshold), "max_points": int(max_points)}
    if best_model is None:
        return RansacSim3(sim3_closed_form(a, b), seed, n, 0, False, True, params)
    if best_count >= 3:
        return RansacSim3(sim3_closed_form(a[best_mask], b[best_mask]), seed, n, best_count, True, False, params)
    return RansacSim3(best_model, seed, n, best_count, False, False, params)


def median_norm_scale(pred: np.ndarray, gt: np.ndarray, eps: float = 1e-12) -> float:
    """WorldTrack global scale: median‖gt‖ / median‖pred‖ over all points (..., 3), norms about the
    origin (the reference camera centre), clamped at eps as in St4RTrack."""
    gn = np.maximum(np.linalg.norm(np.asarray(gt, dtype=np.float64).reshape(-1, 3), axis=-1), eps)
    pn = np.maximum(np.linalg.norm(np.asarray(pred, dtype=np.float64).reshape(-1, 3), axis=-1), eps)
    return float(np.median(gn) / max(float(np.median(pn)), eps))
