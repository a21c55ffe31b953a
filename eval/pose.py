"""Camera-pose metrics as CUT3R / MonST3R compute them with evo 1.38.1 (spec B.3).

Protocol ``cut3r-evo/sim3-umeyama``: the estimated camera-to-world trajectory is aligned to the
reference by Umeyama Sim(3) fitted on the camera centres only (estimate -> reference,
``traj_est.align(traj_ref, correct_scale=True)``), and the transform is applied to the whole
trajectory: R_i <- R R_i, c_i <- s R c_i + t.  Then

- ATE = RMSE_i ‖c_i^est - c_i^ref‖ (evo APE, translation part);
- RPE: for every pair (i, i+1) (delta = 1 frame, all pairs), E_i = (Q_i⁻¹ Q_{i+1})⁻¹ (P_i⁻¹ P_{i+1});
  RPE_trans = RMSE ‖trans(E_i)‖, RPE_rot = RMSE of the rotation angle of E_i in degrees.

Trajectories must already be associated (same length, pose i of both at the same time); evo's
timestamp association is the caller's business.  Independent re-implementation (no evo code).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fourrc.eval.align import Sim3, umeyama

PROTOCOL = "cut3r-evo/sim3-umeyama"


def as_c2w(poses: np.ndarray) -> np.ndarray:
    """Camera-to-world poses (N, 4, 4) or (N, 3, 4) -> (N, 4, 4) float64."""
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim != 3 or poses.shape[1:] not in ((3, 4), (4, 4)):
        raise ValueError(f"expected (N, 3, 4) or (N, 4, 4) poses, got {poses.shape}")
    out = np.zeros((poses.shape[0], 4, 4))
    out[:, :3, :] = poses[:, :3, :]
    out[:, 3, 3] = 1.0
    return out


def c2w_from_w2c(w2c: np.ndarray) -> np.ndarray:
    """World-to-camera extrinsics (N, 3, 4) or (N, 4, 4) -> camera-to-world (N, 4, 4)."""
    e = as_c2w(w2c)  # just homogenise
    rot_t = np.swapaxes(e[:, :3, :3], 1, 2)
    out = np.zeros_like(e)
    out[:, :3, :3] = rot_t
    out[:, :3, 3] = -np.einsum("nij,nj->ni", rot_t, e[:, :3, 3])
    out[:, 3, 3] = 1.0
    return out


def _inv_se3(p: np.ndarray) -> np.ndarray:
    """Inverse of rigid transforms (N, 4, 4) as [Rᵀ | -Rᵀ t] (evo's se3_inverse)."""
    rot_t = np.swapaxes(p[:, :3, :3], 1, 2)
    out = np.zeros_like(p)
    out[:, :3, :3] = rot_t
    out[:, :3, 3] = -np.einsum("nij,nj->ni", rot_t, p[:, :3, 3])
    out[:, 3, 3] = 1.0
    return out


def rotation_angle(rot: np.ndarray) -> np.ndarray:
    """Rotation angles in radians of rotation matrices (N, 3, 3), accurate at all angles:
    atan2(‖vee(R - Rᵀ)‖ / 2, (tr R - 1) / 2)."""
    w = np.stack([rot[:, 2, 1] - rot[:, 1, 2], rot[:, 0, 2] - rot[:, 2, 0], rot[:, 1, 0] - rot[:, 0, 1]], axis=1)
    return np.arctan2(0.5 * np.linalg.norm(w, axis=1), 0.5 * (np.trace(rot, axis1=1, axis2=2) - 1.0))


def align_trajectory(
    est_c2w: np.ndarray, ref_c2w: np.ndarray, correct_scale: bool = True, allow_rank_one: bool = False
) -> tuple[np.ndarray, Sim3]:
    """Umeyama-align est (N, 4, 4) to ref (N, 4, 4) on camera centres and apply the transform to the
    whole trajectory (evo semantics).  Returns the aligned (N, 4, 4) poses and the Sim3.
    ``allow_rank_one``: see :func:`fourrc.eval.align.umeyama` (evo raises there)."""
    est, ref = as_c2w(est_c2w), as_c2w(ref_c2w)
    if est.shape != ref.shape:
        raise ValueError("trajectories must have the same number of poses (associate them first)")
    sim = umeyama(est[:, :3, 3], ref[:, :3, 3], with_scale=correct_scale, allow_rank_one=allow_rank_one)
    out = est.copy()
    out[:, :3, :3] = sim.rotation @ est[:, :3, :3]
    out[:, :3, 3] = sim.apply(est[:, :3, 3])
    return out, sim


def ate(est_aligned: np.ndarray, ref: np.ndarray) -> float:
    """RMSE of camera-centre errors of two (already aligned) trajectories (N, 4, 4)."""
    e = np.linalg.norm(as_c2w(est_aligned)[:, :3, 3] - as_c2w(ref)[:, :3, 3], axis=1)
    return float(np.sqrt(np.mean(e**2)))


def rpe(est_aligned: np.ndarray, ref: np.ndarray, delta: int = 1) -> tuple[float, float]:
    """(RPE_trans RMSE, RPE_rot RMSE in degrees) over all pairs (i, i+delta) of two (already
    aligned) trajectories (N, 4, 4)."""
    p, q = as_c2w(est_aligned), as_c2w(ref)
    if len(p) <= delta:
        return float("nan"), float("nan")
    q_rel = _inv_se3(q[:-delta]) @ q[delta:]
    p_rel = _inv_se3(p[:-delta]) @ p[delta:]
    err = _inv_se3(q_rel) @ p_rel
    trans = np.linalg.norm(err[:, :3, 3], axis=1)
    rot = np.rad2deg(rotation_angle(err[:, :3, :3]))
    return float(np.sqrt(np.mean(trans**2))), float(np.sqrt(np.mean(rot**2)))


@dataclass(frozen=True)
class PoseResult:
    protocol: str
    ate: float
    rpe_trans: float
    rpe_rot: float  # degrees
    alignment: dict
    num_poses: int

    def to_dict(self) -> dict:
        return {
            "protocol": self.protocol,
            "ate": self.ate,
            "rpe_trans": self.rpe_trans,
            "rpe_rot": self.rpe_rot,
            "alignment": self.alignment,
            "num_poses": self.num_poses,
        }


def pose_metrics(est_c2w: np.ndarray, ref_c2w: np.ndarray, allow_rank_one: bool = False) -> PoseResult:
    """ATE, RPE_trans and RPE_rot (deg) of an estimated camera-to-world trajectory (N, 4, 4) or
    (N, 3, 4) against the reference, after Sim(3) Umeyama on camera centres (CUT3R / evo).  For
    world-to-camera inputs use :func:`pose_metrics_w2c`.  ``allow_rank_one``: score collinear
    trajectories (a synthetic camera on a straight line) where evo raises; the numbers do not
    depend on the undetermined part of the alignment (:func:`fourrc.eval.align.umeyama`)."""
    aligned, sim = align_trajectory(est_c2w, ref_c2w, correct_scale=True, allow_rank_one=allow_rank_one)
    rt, rr = rpe(aligned, ref_c2w, delta=1)
    return PoseResult(PROTOCOL, ate(aligned, ref_c2w), rt, rr, sim.to_dict(), len(aligned))


def pose_metrics_w2c(est_w2c: np.ndarray, ref_w2c: np.ndarray, allow_rank_one: bool = False) -> PoseResult:
    """:func:`pose_metrics` of world-to-camera extrinsics (N, 3, 4) or (N, 4, 4)."""
    return pose_metrics(c2w_from_w2c(est_w2c), c2w_from_w2c(ref_w2c), allow_rank_one=allow_rank_one)
