"""The world frame of served outputs: the camera of the video's first frame (paper §3.1).

DA3's encoder expresses its cameras, point maps and ray maps in the camera of the *reference
view* it selects (view 0 below 3 frames, otherwise the view ``fourrc.model.reference_view``
picks), and so does 4RC's motion head, trained on targets in that frame
(``fourrc.train.targets``).  The paper states its outputs "in a world coordinate system defined by
the camera of the first frame" (4RC.tex §3.1, appendix C), as DUSt3R, CUT3R and VGGT do.  So the
product surfaces (the server, ``FourRC.forward`` / ``fourrc predict``, ``fourrc eval``) re-express
everything in frame 0's camera with the rigid transform below; ``FourRC.decode_*`` keep the
encoder's frame, which is what DA3 outputs and what training supervises.  The transform is rigid
(no rescaling), so depth, intrinsics and confidences are unchanged and frame 0's extrinsic becomes
[I | 0].

Pure functions on numpy arrays or torch tensors alike (the query process has no torch); ``first``
is frame 0's world-to-camera extrinsic (3, 4) in the frame being left, X_0 = R_0 X + t_0.
"""

from __future__ import annotations

__all__ = ["rebase_extrinsics", "rebase_points", "rebase_vectors", "rebase_rays", "rebase_outputs"]


def _rt(first, like):
    """(R_0, t_0) in ``like``'s dtype (and device), so float32 outputs stay float32."""
    first = first.astype(like.dtype, copy=False) if hasattr(first, "astype") else first.to(like)
    return first[:3, :3], first[:3, 3]


def _copy(x):
    return x.copy() if hasattr(x, "copy") else x.clone()


def rebase_points(points, first):
    """World points (..., 3) -> frame 0's camera: R_0 X + t_0."""
    R0, t0 = _rt(first, points)
    return points @ R0.T + t0


def rebase_vectors(vectors, first):
    """Directions or displacements (..., 3) (ray directions, motion ΔP) -> frame 0's camera: R_0 v."""
    R0, _ = _rt(first, vectors)
    return vectors @ R0.T


def rebase_rays(rays, first):
    """Ray maps (..., 6) = direction then origin (DA3) -> frame 0's camera."""
    out = _copy(rays)
    out[..., :3] = rebase_vectors(rays[..., :3], first)
    out[..., 3:] = rebase_points(rays[..., 3:], first)
    return out


def rebase_extrinsics(extrinsics, first):
    """World-to-camera extrinsics (..., 3, 4) -> the same cameras with frame 0's camera as the
    world: E_k E_0⁻¹, i.e. R_k' = R_k R_0ᵀ, t_k' = t_k - R_k' t_0.  A camera sees every point at
    the same camera coordinates before and after (``R_k' X' + t_k' = R_k X + t_k``)."""
    R0, t0 = _rt(first, extrinsics)
    R = extrinsics[..., :3, :3] @ R0.T
    t = extrinsics[..., :3, 3] - (R @ t0[:, None])[..., 0]
    out = _copy(extrinsics)
    out[..., :3, :3] = R
    out[..., :3, 3] = t
    return out


# How each frame-dependent output of the heads moves; everything else (depth, intrinsics,
# confidences) is unchanged by a rigid change of world.
_REBASE = {"extrinsics": rebase_extrinsics, "points": rebase_points, "rays": rebase_rays, "motion": rebase_vectors}


def rebase_outputs(out: dict, first) -> dict:
    """A head output dict (geometry and/or motion: ``extrinsics``, ``points``, ``rays``,
    ``motion``, whichever it has) with those re-expressed in frame 0's camera; the rest as is."""
    return {k: _REBASE[k](v, first) if k in _REBASE else v for k, v in out.items()}
