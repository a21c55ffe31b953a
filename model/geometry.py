"""Camera geometry for 4RC / DA3 (pure functions, torch).

Conventions (docs/architecture.md; DA3's own):

- OpenCV camera frame: x right, y down, z forward.  Pixel (u, v) = (column, row); pixel centres at
  integer coordinates u = 0..W-1, v = 0..H-1 (DA3's depth unprojection).
- Extrinsics are **world-to-camera** ``[R | t]`` (..., 3, 4): ``X_cam = R X_world + t``.
  Helpers accept (..., 4, 4) as well where noted.
- Pose encoding (DA3 "absT_quaR_FoV" of the *camera-to-world* pose): ``[t (3), q (x, y, z, w) (4),
  fov_h, fov_w]`` where t is the camera centre, q the c2w rotation (scalar last), and
  ``fov_h = 2·atan((H/2)/fy)``, ``fov_w = 2·atan((W/2)/fx)``.  Decoding puts the principal point at
  (W/2, H/2) and clamps ``tan(fov/2) >= 1e-6`` (DA3 ``pose_encoding_to_extri_intri``).
- Quaternions are (x, y, z, w); :func:`mat_to_quat` returns the w >= 0 representative.

Export-friendliness: everything the geometry head exports (quaternion decode, pose decode, SE(3)
inverse, unprojection) uses only elementwise ops, ``stack``/``cat`` and matmul: no ``.item()``,
no boolean-mask indexing, no ``linalg.inv`` (ONNX has no matrix inverse); sizes derived from
symbolic shapes are turned into 0-d tensors.  Ray-pose recovery (RANSAC, QR, eigh) is eager-only.
"""

from __future__ import annotations

import torch

__all__ = [
    "quat_to_mat",
    "mat_to_quat",
    "as_homogeneous",
    "invert_se3",
    "compose_se3",
    "make_intrinsics",
    "intrinsics_of_grid",
    "pose_encoding_to_extri_intri",
    "extri_intri_to_pose_encoding",
    "unproject_depth",
    "project_points",
    "camera_plane_ndc",
    "ql_decomposition",
    "recover_camera_from_rays",
    "rays_to_extri_intri",
]


def _scalar(value, like: torch.Tensor) -> torch.Tensor:
    """A Python number / SymInt / tensor as a 0-d tensor of ``like``'s float dtype and device."""
    if isinstance(value, torch.Tensor):
        return value.to(device=like.device, dtype=like.dtype)
    return torch.full((), value, dtype=like.dtype, device=like.device)


# --------------------------------------------------------------------------------------------
# Rotations
# --------------------------------------------------------------------------------------------


def quat_to_mat(q: torch.Tensor) -> torch.Tensor:
    """Quaternion (x, y, z, w) -> rotation matrix.  ``(..., 4) -> (..., 3, 3)``.

    Normalises implicitly through ``2/|q|²`` (DA3 ``quat_to_mat``), so unnormalised network output
    is fine.
    """
    i, j, k, r = q.unbind(-1)
    two_s = 2.0 / (q * q).sum(-1)
    o = torch.stack(
        (
            1 - two_s * (j * j + k * k),
            two_s * (i * j - k * r),
            two_s * (i * k + j * r),
            two_s * (i * j + k * r),
            1 - two_s * (i * i + k * k),
            two_s * (j * k - i * r),
            two_s * (i * k - j * r),
            two_s * (j * k + i * r),
            1 - two_s * (i * i + j * j),
        ),
        -1,
    )
    return o.reshape(q.shape[:-1] + (3, 3))


def _sqrt_positive_part(x: torch.Tensor) -> torch.Tensor:
    # sqrt(max(0, x)) with a zero (not NaN) gradient at x <= 0: the double-where trick.
    pos = x > 0
    return torch.where(pos, torch.sqrt(torch.where(pos, x, torch.ones_like(x))), torch.zeros_like(x))


def mat_to_quat(R: torch.Tensor) -> torch.Tensor:
    """Rotation matrix -> quaternion (x, y, z, w) with w >= 0.  ``(..., 3, 3) -> (..., 4)``.

    DA3/PyTorch3D's method (best-conditioned of four candidates), with the candidate picked by
    ``gather`` instead of boolean-mask indexing.
    """
    m = R.reshape(R.shape[:-2] + (9,))
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m.unbind(-1)
    q_abs = _sqrt_positive_part(
        torch.stack(
            [
                1.0 + m00 + m11 + m22,
                1.0 + m00 - m11 - m22,
                1.0 - m00 + m11 - m22,
                1.0 - m00 - m11 + m22,
            ],
            dim=-1,
        )
    )
    # Rows: candidates computed from r, i, j, k being the largest component; columns (r, i, j, k).
    quat_by_rijk = torch.stack(
        [
            torch.stack([q_abs[..., 0] ** 2, m21 - m12, m02 - m20, m10 - m01], dim=-1),
            torch.stack([m21 - m12, q_abs[..., 1] ** 2, m10 + m01, m02 + m20], dim=-1),
            torch.stack([m02 - m20, m10 + m01, q_abs[..., 2] ** 2, m12 + m21], dim=-1),
            torch.stack([m10 - m01, m20 + m02, m21 + m12, q_abs[..., 3] ** 2], dim=-1),
        ],
        dim=-2,
    )
    cands = quat_by_rijk / (2.0 * q_abs.clamp_min(0.1))[..., None]
    idx = q_abs.argmax(dim=-1)[..., None, None].expand(q_abs.shape[:-1] + (1, 4))
    rijk = torch.gather(cands, -2, idx).squeeze(-2)
    xyzw = torch.cat([rijk[..., 1:], rijk[..., :1]], dim=-1)
    return torch.where(xyzw[..., 3:4] < 0, -xyzw, xyzw)


# --------------------------------------------------------------------------------------------
# SE(3)
# --------------------------------------------------------------------------------------------


def as_homogeneous(T: torch.Tensor) -> torch.Tensor:
    """``(..., 3, 4) | (..., 4, 4) -> (..., 4, 4)`` (appends the row [0, 0, 0, 1])."""
    if T.shape[-2:] == (4, 4):
        return T
    if T.shape[-2:] != (3, 4):
        raise ValueError(f"expected (..., 3, 4) or (..., 4, 4), got {tuple(T.shape)}")
    row = torch.zeros_like(T[..., :1, :])
    row = torch.cat([row[..., :3], torch.ones_like(row[..., 3:])], dim=-1)
    return torch.cat([T, row], dim=-2)


def invert_se3(T: torch.Tensor) -> torch.Tensor:
    """Inverse of a rigid transform ``[R | t] -> [Rᵀ | −Rᵀ t]``.

    ``(..., 3, 4) -> (..., 3, 4)`` or ``(..., 4, 4) -> (..., 4, 4)`` (same shape as the input).
    """
    R = T[..., :3, :3]
    t = T[..., :3, 3:]
    Rt = R.transpose(-1, -2)
    out = torch.cat([Rt, -Rt @ t], dim=-1)
    return as_homogeneous(out) if T.shape[-2] == 4 else out


def compose_se3(A: torch.Tensor, B: torch.Tensor) -> torch.Tensor:
    """``A ∘ B`` (apply B first): ``[R_A R_B | R_A t_B + t_A]``.

    ``(..., 3|4, 4) x (..., 3|4, 4) -> (..., 3, 4)`` (broadcasting over leading dims).
    """
    Ra, ta = A[..., :3, :3], A[..., :3, 3:]
    Rb, tb = B[..., :3, :3], B[..., :3, 3:]
    return torch.cat([Ra @ Rb, Ra @ tb + ta], dim=-1)


# --------------------------------------------------------------------------------------------
# Pose encoding (camera decoder / encoder)
# --------------------------------------------------------------------------------------------


def make_intrinsics(fx: torch.Tensor, fy: torch.Tensor, cx: torch.Tensor, cy: torch.Tensor) -> torch.Tensor:
    """Pinhole K from ``(...)`` tensors (cx, cy may be 0-d and broadcast) -> ``(..., 3, 3)``."""
    fx, fy, cx, cy = torch.broadcast_tensors(fx, fy, cx, cy)
    zero = torch.zeros_like(fx)
    one = torch.ones_like(fx)
    return torch.stack(
        [
            torch.stack([fx, zero, cx], dim=-1),
            torch.stack([zero, fy, cy], dim=-1),
            torch.stack([zero, zero, one], dim=-1),
        ],
        dim=-2,
    )


def intrinsics_of_grid(intrinsics: torch.Tensor, image_size_hw, grid_size_hw) -> torch.Tensor:
    """K of an align-corners resampled grid of the image: the intrinsics in which a (Ho, Wo)
    output map's integer pixels are pixels.

    ``intrinsics (..., 3, 3)`` in pixels of the (H, W) image; ``image_size_hw = (H, W)``,
    ``grid_size_hw = (Ho, Wo)`` (ints, symbolic sizes or 0-d tensors; Ho, Wo >= 2) ->
    ``(..., 3, 3)``.  Align-corners bilinear resampling (every resampling of the DPT) puts grid
    pixel (j, i) at image pixel (j·αx, i·αy) with ``αx = (W−1)/(Wo−1)``, ``αy = (H−1)/(Ho−1)``,
    so ``K_s = diag(1/αx, 1/αy, 1)·K``: fx, skew and cx divided by αx, fy and cy by αy.
    :func:`unproject_depth` of a (Ho, Wo) depth map with K_s gives the points of those image
    pixels.  The identity for (Ho, Wo) = (H, W).
    """
    H, W = image_size_hw
    Ho, Wo = grid_size_hw
    K = intrinsics
    ax = (_scalar(W, K) - 1.0) / (_scalar(Wo, K) - 1.0)
    ay = (_scalar(H, K) - 1.0) / (_scalar(Ho, K) - 1.0)
    return torch.stack([K[..., 0, :] / ax, K[..., 1, :] / ay, K[..., 2, :]], dim=-2)


def pose_encoding_to_extri_intri(pose_encoding: torch.Tensor, image_size_hw) -> tuple[torch.Tensor, torch.Tensor]:
    """Decode ``[t, q xyzw, fov_h, fov_w]`` (camera-to-world) into world-to-camera extrinsics and K.

    ``pose_encoding (..., 9)``, ``image_size_hw = (H, W)`` (ints, symbolic sizes or 0-d tensors) ->
    ``(extrinsics (..., 3, 4) world-to-camera, intrinsics (..., 3, 3) pixels)`` with
    ``fy = (H/2)/tan(fov_h/2)``, ``fx = (W/2)/tan(fov_w/2)`` (tan clamped at >= 1e-6) and the
    principal point (W/2, H/2).  DA3 returns the c2w ``[R(q) | t]`` here and inverts it in
    ``DepthAnything3Net``; we return the inverse directly.
    """
    H, W = image_size_hw
    t = pose_encoding[..., :3]
    q = pose_encoding[..., 3:7]
    fov_h = pose_encoding[..., 7]
    fov_w = pose_encoding[..., 8]
    c2w = torch.cat([quat_to_mat(q), t[..., None]], dim=-1)
    Hf = _scalar(H, pose_encoding)
    Wf = _scalar(W, pose_encoding)
    fy = (Hf / 2.0) / torch.clamp(torch.tan(fov_h / 2.0), min=1e-6)
    fx = (Wf / 2.0) / torch.clamp(torch.tan(fov_w / 2.0), min=1e-6)
    K = make_intrinsics(fx, fy, Wf / 2.0, Hf / 2.0)
    return invert_se3(c2w), K


def extri_intri_to_pose_encoding(extrinsics: torch.Tensor, intrinsics: torch.Tensor, image_size_hw) -> torch.Tensor:
    """Encode world-to-camera extrinsics and K as ``[t, q xyzw, fov_h, fov_w]`` of the c2w pose.

    ``extrinsics (..., 3, 4) | (..., 4, 4)`` **world-to-camera**, ``intrinsics (..., 3, 3)``,
    ``image_size_hw = (H, W)`` -> ``(..., 9)`` fp32.  The inverse of
    :func:`pose_encoding_to_extri_intri` (exactly, for centred principal points).  This is what
    DA3's camera encoder feeds its MLP: it inverts the w2c input to c2w and then calls its
    ``extri_intri_to_pose_encoding``; here the inversion is inside.
    """
    H, W = image_size_hw
    c2w = invert_se3(extrinsics.float())
    K = intrinsics.float()
    quat = mat_to_quat(c2w[..., :3, :3])
    t = c2w[..., :3, 3]
    Hf = _scalar(H, K)
    Wf = _scalar(W, K)
    fov_h = 2.0 * torch.atan((Hf / 2.0) / K[..., 1, 1])
    fov_w = 2.0 * torch.atan((Wf / 2.0) / K[..., 0, 0])
    return torch.cat([t, quat, fov_h[..., None], fov_w[..., None]], dim=-1)


# --------------------------------------------------------------------------------------------
# Depth <-> points
# --------------------------------------------------------------------------------------------


def unproject_depth(depth: torch.Tensor, intrinsics: torch.Tensor, extrinsics: torch.Tensor) -> torch.Tensor:
    """Planar z-depth to world points, as DA3's exporters unproject it.

    ``depth (..., H, W)``, ``intrinsics (..., 3, 3)`` (upper-triangular pinhole, skew allowed,
    last row [0, 0, 1]), ``extrinsics (..., 3|4, 4)`` world-to-camera -> ``points (..., H, W, 3)``:
    ``X_cam = depth · K⁻¹ [u, v, 1]ᵀ`` with integer pixel coordinates u = 0..W-1, v = 0..H-1,
    ``X_world = Rᵀ (X_cam − t)``.  K⁻¹ is applied in closed form (export: no matrix inverse).

    Computed as one product of homogeneous rows, ``[X_camᵀ, 1] @ [R; −tᵀR]``: subtracting t
    broadcast over a last axis of 3 is ONNX Runtime's slowest elementwise pattern (0.72 vs
    0.30 ms at 196x252 on one core).
    """
    H, W = depth.shape[-2], depth.shape[-1]
    u = torch.arange(W, device=depth.device, dtype=depth.dtype)
    v = torch.arange(H, device=depth.device, dtype=depth.dtype)
    K = intrinsics.to(depth.dtype)
    fx = K[..., 0, 0, None, None]
    skew = K[..., 0, 1, None, None]
    cx = K[..., 0, 2, None, None]
    fy = K[..., 1, 1, None, None]
    cy = K[..., 1, 2, None, None]
    y = (v[:, None] - cy) / fy  # (..., H, 1)
    x = (u[None, :] - cx - skew * y) / fx  # (..., H, W)
    y = y.expand_as(x)
    cam = torch.stack([x * depth, y * depth, depth, torch.ones_like(depth)], dim=-1)  # (..., H, W, 4)
    R = extrinsics[..., :3, :3].to(depth.dtype)
    t = extrinsics[..., None, :3, 3].to(depth.dtype)  # (..., 1, 3)
    # Row vectors: (X_cam − t) @ R == (Rᵀ (X_cam − t))ᵀ.
    rows = torch.cat([R, -(t @ R)], dim=-2)  # (..., 4, 3)
    return (cam.reshape(cam.shape[:-3] + (-1, 4)) @ rows).reshape(cam.shape[:-1] + (3,))


def project_points(
    points: torch.Tensor, intrinsics: torch.Tensor, extrinsics: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """World points to pixels: ``points (..., *P, 3)`` with ``intrinsics (..., 3, 3)`` and
    w2c ``extrinsics (..., 3|4, 4)`` sharing the leading dims ``...`` -> ``(uv (..., *P, 2),
    z (..., *P))`` (z = camera-frame depth; uv in the integer-pixel-centre convention)."""
    lead = intrinsics.shape[:-2]
    pshape = points.shape
    flat = points.reshape(lead + (-1, 3))
    R = extrinsics[..., :3, :3]
    t = extrinsics[..., :3, 3]
    cam = flat @ R.transpose(-1, -2) + t[..., None, :]
    pix = cam @ intrinsics.transpose(-1, -2)
    z = cam[..., 2]
    uv = pix[..., :2] / pix[..., 2:3]
    return uv.reshape(pshape[:-1] + (2,)), z.reshape(pshape[:-1])


# --------------------------------------------------------------------------------------------
# Camera recovery from the ray map (use_ray_pose=True), as DA3 recovers it
# --------------------------------------------------------------------------------------------

RAY_RANSAC_HYPOTHESES = 100
RAY_RANSAC_SAMPLE = 8
RAY_RANSAC_TOP_RATIO = 0.3
RAY_RANSAC_INLIER_THRESHOLD = 0.2
RAY_Z_THRESHOLD = 1e-4
RAY_DEFAULT_SEED = 0


def camera_plane_ndc(h: int, w: int, device=None, dtype=torch.float32) -> torch.Tensor:
    """Pixel centres of an (h, w) map on the identity-intrinsics plane where the image spans 2 units:
    ``x = −1 + (2i+1)/w``, ``y = −1 + (2j+1)/h``.  Returns ``(h, w, 2)`` (x, y)."""
    xs = -1.0 + (2.0 * torch.arange(w, device=device, dtype=dtype) + 1.0) / w
    ys = -1.0 + (2.0 * torch.arange(h, device=device, dtype=dtype) + 1.0) / h
    yy, xx = torch.meshgrid(ys, xs, indexing="ij")
    return torch.stack([xx, yy], dim=-1)


def _dlt_rows(src: torch.Tensor, dst: torch.Tensor) -> torch.Tensor:
    """DLT design rows for ``dst ~ H src``: ``(..., N, 2) x (..., N, 2) -> (..., N, 2, 9)`` (DA3)."""
    x, y = src[..., 0], src[..., 1]
    u, v = dst[..., 0], dst[..., 1]
    one = torch.ones_like(x)
    zero = torch.zeros_like(x)
    r1 = torch.stack([-x, -y, -one, zero, zero, zero, x * u, y * u, u], dim=-1)
    r2 = torch.stack([zero, zero, zero, -x, -y, -one, x * v, y * v, v], dim=-1)
    return torch.stack([r1, r2], dim=-2)


def _weighted_homography(src: torch.Tensor, dst: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """Weighted DLT: the H (..., 3, 3), ``H[2, 2] = 1``, minimising Σ wᵢ |Aᵢ h|².

    ``src, dst (..., N, 2)``, ``weight (..., N)`` (zero weights drop points, which equals DA3's
    least squares on the selected subset).  Solved in float64 as the eigenvector of the smallest
    eigenvalue of AᵀWA, which is the right singular vector DA3 takes from the SVD of √W·A.
    """
    A = _dlt_rows(src.double(), dst.double())  # (..., N, 2, 9)
    w = weight.double()[..., None, None]
    M = torch.einsum("...nri,...nrj->...ij", A * w, A)  # (..., 9, 9)
    _, vecs = torch.linalg.eigh(M)
    Hm = vecs[..., :, 0].reshape(vecs.shape[:-2] + (3, 3))
    return Hm / Hm[..., 2:3, 2:3]


def ql_decomposition(A: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """``A = Q L`` with Q orthogonal and L lower-triangular with a positive diagonal.

    ``(..., 3, 3) -> (Q (..., 3, 3), L (..., 3, 3))``, via QR of the column-reversed matrix (DA3).
    """
    P = torch.flip(torch.eye(3, dtype=A.dtype, device=A.device), dims=[0])
    Qt, Rt = torch.linalg.qr(A @ P)
    Q = Qt @ P
    L = P @ Rt @ P
    s = torch.sign(torch.diagonal(L, dim1=-2, dim2=-1))  # (..., 3)
    return Q * s[..., None, :], L * s[..., :, None]


def recover_camera_from_rays(
    rays: torch.Tensor,
    ray_conf: torch.Tensor,
    generator: torch.Generator | None = None,
    *,
    n_hypotheses: int = RAY_RANSAC_HYPOTHESES,
    sample_size: int = RAY_RANSAC_SAMPLE,
    top_ratio: float = RAY_RANSAC_TOP_RATIO,
    inlier_threshold: float = RAY_RANSAC_INLIER_THRESHOLD,
    chunk_size: int = 2,
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
    """Camera from a ray map (DA3 ``camray_to_caminfo``), batched over frames.

    ``rays (..., h, w, 6)`` (direction 0-2 then origin 3-5, world frame), ``ray_conf (..., h, w)`` ->
    ``(R_c2w (..., 3, 3), T (..., 3) camera centre, focal_ndc (..., 2), pp_ndc (..., 2))``, where the
    NDC values refer to an image spanning 2 units (pixel intrinsics: f·W/2, pp·W/2, see
    :func:`rays_to_extri_intri`).

    Steps (DA3's):

    1. Source points: the ray-map pixel centres on the identity camera plane (:func:`camera_plane_ndc`);
       targets: directions divided by their z.  Pixels with |d_z| <= 1e-4 get weight 0.
    2. RANSAC: ``n_hypotheses`` samples of ``sample_size`` points drawn without replacement from
       the top ``top_ratio`` most confident pixels (at least ``sample_size``); the same index sets
       for every frame (as DA3), drawn from ``generator`` (default: a fresh generator seeded with 0,
       so results are reproducible).  Each is fitted with the weighted DLT; score = Σ confidence of
       the pixels whose reprojection error is < ``inlier_threshold``; the best hypothesis wins.
    3. Weighted refit on all its inliers.  DA3 randomly keeps at most 8000 inliers; we keep all
       (a deterministic, full weighted least squares).
    4. Sign fix det(H) > 0, QL decomposition H = Q L: R = Q (c2w), L /= L₃₃,
       focal_ndc = 1/diag(L)[:2], pp_ndc = L[2, :2] + 1 (exact only for a centred principal point;
       DA3's factorisation, kept for parity).
    5. T = confidence-weighted mean of the origins (weights after the z-mask, as DA3, whose in-place
       zeroing reaches the translation too).

    Frames are processed in chunks of ``chunk_size`` (2, as DA3) to bound the
    (chunk, n_hypotheses, h·w, 3) scoring tensor: ~100 MB per frame for a 288 x 288 ray map
    (504 x 504 input).
    """
    lead = rays.shape[:-3]
    h, w = rays.shape[-3], rays.shape[-2]
    n = h * w
    rays_f = rays.reshape((-1, n, 6)).float()
    conf_f = ray_conf.reshape((-1, n)).float()
    device = rays_f.device

    if generator is None:
        generator = torch.Generator().manual_seed(RAY_DEFAULT_SEED)
    n_top = max(sample_size, int(n * top_ratio))
    if n_top > n:
        raise ValueError(f"ray map has {n} pixels, fewer than the RANSAC sample size {sample_size}")
    gen_device = generator.device
    # randperm(n_top)[:sample_size] per hypothesis, vectorised: argsort of uniform noise.
    noise = torch.rand((n_hypotheses, n_top), generator=generator, device=gen_device)
    hyp_idx = noise.argsort(dim=1)[:, :sample_size].to(device)  # (n_hyp, k)

    src_plane = camera_plane_ndc(h, w, device=device).reshape(n, 2)
    R_out, T_out, f_out, pp_out = [], [], [], []
    for s0 in range(0, rays_f.shape[0], chunk_size):
        d = rays_f[s0 : s0 + chunk_size, :, :3]
        o = rays_f[s0 : s0 + chunk_size, :, 3:]
        c = conf_f[s0 : s0 + chunk_size]
        b = d.shape[0]
        dz = d[..., 2]
        valid = dz.abs() > RAY_Z_THRESHOLD
        dst = d[..., :2] / torch.where(valid, dz, torch.ones_like(dz))[..., None]
        wgt = torch.where(valid, c, torch.zeros_like(c))
        src = src_plane.expand(b, n, 2)

        # RANSAC hypotheses on the top-confidence candidates.
        cand = wgt.argsort(dim=1, descending=True)[:, :n_top]  # (b, n_top)
        pick = cand[:, hyp_idx]  # (b, n_hyp, k)
        s_h = torch.gather(src, 1, pick.reshape(b, -1, 1).expand(-1, -1, 2)).reshape(b, n_hypotheses, sample_size, 2)
        d_h = torch.gather(dst, 1, pick.reshape(b, -1, 1).expand(-1, -1, 2)).reshape(b, n_hypotheses, sample_size, 2)
        w_h = torch.gather(wgt, 1, pick.reshape(b, -1)).reshape(b, n_hypotheses, sample_size)
        Hs = _weighted_homography(s_h, d_h, w_h).to(torch.float32)  # (b, n_hyp, 3, 3)

        src_h = torch.cat([src, torch.ones_like(src[..., :1])], dim=-1)  # (b, n, 3)
        proj = torch.einsum("bhij,bnj->bhni", Hs, src_h)  # (b, n_hyp, n, 3)
        err = torch.linalg.vector_norm(proj[..., :2] / proj[..., 2:3] - dst[:, None], dim=-1)
        inlier = err < inlier_threshold  # NaN/inf errors are outliers
        score = (inlier * wgt[:, None]).sum(dim=-1)  # (b, n_hyp)
        best = score.argmax(dim=1)
        best_inlier = inlier[torch.arange(b, device=device), best]  # (b, n)

        Hb = _weighted_homography(src, dst, wgt * best_inlier)  # (b, 3, 3) float64
        Hb = torch.where((torch.linalg.det(Hb) < 0)[:, None, None], -Hb, Hb)
        Q, L = ql_decomposition(Hb)
        L = L / L[:, 2:3, 2:3]
        focal = torch.stack([L[:, 0, 0], L[:, 1, 1]], dim=-1)
        pp = torch.stack([L[:, 2, 0], L[:, 2, 1]], dim=-1)
        T = (o * wgt[..., None]).sum(dim=1) / wgt.sum(dim=1, keepdim=True)

        R_out.append(Q.to(rays_f.dtype))
        T_out.append(T)
        f_out.append((1.0 / focal).to(rays_f.dtype))
        pp_out.append((pp + 1.0).to(rays_f.dtype))

    R = torch.cat(R_out).reshape(lead + (3, 3))
    T = torch.cat(T_out).reshape(lead + (3,))
    return R, T, torch.cat(f_out).reshape(lead + (2,)), torch.cat(pp_out).reshape(lead + (2,))


def rays_to_extri_intri(
    rays: torch.Tensor,
    ray_conf: torch.Tensor,
    image_size_hw,
    generator: torch.Generator | None = None,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Ray map -> (world-to-camera extrinsics (..., 3, 4), pixel intrinsics (..., 3, 3)).

    ``rays (..., h, w, 6)``, ``ray_conf (..., h, w)``, ``image_size_hw = (H, W)`` of the processed
    image (not of the ray map): ``fx = f_ndc,x·W/2``, ``fy = f_ndc,y·H/2``, ``cx = pp_ndc,x·W/2``,
    ``cy = pp_ndc,y·H/2`` (DA3 ``_process_ray_pose_estimation``).  See
    :func:`recover_camera_from_rays`.
    """
    H, W = image_size_hw
    R, T, f, pp = recover_camera_from_rays(rays, ray_conf, generator)
    c2w = torch.cat([R, T[..., None]], dim=-1)
    Hf = _scalar(H, f)
    Wf = _scalar(W, f)
    K = make_intrinsics(f[..., 0] * Wf / 2.0, f[..., 1] * Hf / 2.0, pp[..., 0] * Wf / 2.0, pp[..., 1] * Hf / 2.0)
    return invert_se3(c2w), K
