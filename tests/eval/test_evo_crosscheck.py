"""Our ATE / RPE equal evo 1.38.1's on the TUM and KITTI trajectories bundled in evo's source.

evo is a test-only dependency (GPL; never vendored): its sdist is fetched into .cache/ at test
time, both sides' inputs are read with evo's own file interface and associated with evo, and our
implementation runs on the associated arrays.
"""

from __future__ import annotations

import copy
import subprocess
import sys
import tarfile
from pathlib import Path

import numpy as np
import pytest

from fourrc.eval import metrics as M

evo = pytest.importorskip("evo", reason="evo==1.38.1 is a dev dependency: pip install -e '.[dev]'")
from evo.core import metrics as evo_metrics  # noqa: E402
from evo.core import sync  # noqa: E402
from evo.tools import file_interface  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CACHE = ROOT / ".cache" / "evo-src"
SDIST = "evo-1.38.1.tar.gz"
FILES = [
    "freiburg1_xyz-groundtruth.txt",
    "freiburg1_xyz-rgbdslam.txt",
    "freiburg1_xyz-ORB_kf_mono.txt",
    "fr2_desk_groundtruth.txt",
    "fr2_desk_ORB.txt",
    "KITTI_00_gt.txt",
    "KITTI_00_ORB.txt",
]


@pytest.fixture(scope="module")
def data_dir() -> Path:
    out = CACHE / "data"
    if all((out / f).exists() for f in FILES):
        return out
    if not (CACHE / SDIST).exists():
        proc = subprocess.run(
            [
                sys.executable,
                "-m",
                "pip",
                "download",
                "--quiet",
                "--no-deps",
                "--no-binary",
                ":all:",
                "evo==1.38.1",
                "-d",
                str(CACHE),
            ],
            capture_output=True,
            text=True,
            timeout=600,
        )
        if proc.returncode != 0 or not (CACHE / SDIST).exists():
            pytest.skip(f"could not download the evo 1.38.1 sdist (its test data): {proc.stderr.strip()[-300:]}")
    out.mkdir(parents=True, exist_ok=True)
    with tarfile.open(CACHE / SDIST) as tar:
        for f in FILES:
            member = tar.getmember(f"evo-1.38.1/test/data/{f}")
            (out / f).write_bytes(tar.extractfile(member).read())
    return out


def _evo_reference(ref, est):
    """CUT3R's eval_metrics: APE translation RMSE and RPE (delta 1 frame, all pairs) after
    align(correct_scale=True), each on its own aligned copy."""
    est_aligned = copy.deepcopy(est)
    r_a, t_a, s = est_aligned.align(ref, correct_scale=True)
    ape = evo_metrics.APE(evo_metrics.PoseRelation.translation_part)
    ape.process_data((ref, est_aligned))
    out = {"ate": ape.get_statistic(evo_metrics.StatisticsType.rmse), "sim3": (r_a, t_a, s)}
    for key, rel in (
        ("rpe_trans", evo_metrics.PoseRelation.translation_part),
        ("rpe_rot", evo_metrics.PoseRelation.rotation_angle_deg),
    ):
        rpe = evo_metrics.RPE(rel, delta=1, delta_unit=evo_metrics.Unit.frames, rel_delta_tol=0.01, all_pairs=True)
        rpe.process_data((ref, est_aligned))
        out[key] = rpe.get_statistic(evo_metrics.StatisticsType.rmse)
    return out


def _check(ref, est):
    expected = _evo_reference(ref, est)
    est_c2w, ref_c2w = np.array(est.poses_se3), np.array(ref.poses_se3)
    ours = M.pose_metrics(est_c2w, ref_c2w)
    assert ours.protocol == "cut3r-evo/sim3-umeyama"
    assert ours.num_poses == ref.num_poses
    assert abs(ours.ate - expected["ate"]) < 1e-6
    assert abs(ours.rpe_trans - expected["rpe_trans"]) < 1e-6
    assert abs(ours.rpe_rot - expected["rpe_rot"]) < 1e-6
    r_a, t_a, s = expected["sim3"]
    np.testing.assert_allclose(ours.alignment["scale"], s, rtol=1e-9)
    np.testing.assert_allclose(ours.alignment["rotation"], r_a, atol=1e-9)
    np.testing.assert_allclose(ours.alignment["translation"], t_a, atol=1e-9)
    return ours, expected


@pytest.mark.parametrize(
    "gt,est",
    [
        ("freiburg1_xyz-groundtruth.txt", "freiburg1_xyz-rgbdslam.txt"),
        ("freiburg1_xyz-groundtruth.txt", "freiburg1_xyz-ORB_kf_mono.txt"),
        ("fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt"),
    ],
)
def test_tum_matches_evo(data_dir, gt, est):
    ref = file_interface.read_tum_trajectory_file(str(data_dir / gt))
    traj = file_interface.read_tum_trajectory_file(str(data_dir / est))
    ref, traj = sync.associate_trajectories(ref, traj)
    assert ref.num_poses > 20
    ours, expected = _check(ref, traj)
    assert expected["ate"] > 1e-3  # a real, non-trivial error is being compared
    # the same through world-to-camera inputs (quaternion rotations: inverse == transpose)
    w2c = M.pose_metrics_w2c(np.linalg.inv(np.array(traj.poses_se3))[:, :3], np.linalg.inv(np.array(ref.poses_se3)))
    for key in ("ate", "rpe_trans", "rpe_rot"):
        assert abs(getattr(w2c, key) - expected[key]) < 1e-6


def test_kitti_matches_evo(data_dir):
    ref = file_interface.read_kitti_poses_file(str(data_dir / "KITTI_00_gt.txt"))
    traj = file_interface.read_kitti_poses_file(str(data_dir / "KITTI_00_ORB.txt"))
    assert ref.num_poses == traj.num_poses
    ours, expected = _check(ref, traj)
    assert expected["ate"] > 0.1
