"""The motion-only metric (``motion_dyn_epe``) and the held-out scene sets (``SCENE_SETS``)."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import numpy as np
import pytest

from fourrc.eval import baselines
from fourrc.eval import metrics as M
from fourrc.eval.evaluate import (
    SCENE_SETS,
    EvalSettings,
    Prediction,
    aggregate,
    evaluate,
    markdown_table,
    scene_ground_truth,
    scene_set_name,
    scene_set_options,
    score,
)
from fourrc.synth import generate_scene

ROOT = Path(__file__).resolve().parents[2]


def _rotation(rng) -> np.ndarray:
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def _gt_prediction(scene, scale: float, seed: int = 0) -> Prediction:
    """The GT as a prediction, in a world rotated, shifted and scaled by ``scale`` (cameras moved
    with it): every output is ``scale`` x the GT once moved to camera 0."""
    rng = np.random.default_rng(seed)
    Q, u = _rotation(rng), rng.normal(size=3)
    T = scene.num_frames
    mid = T // 2

    def world(x):
        return scale * (np.asarray(x, np.float64) @ Q.T) + u

    R, t = scene.extrinsics[:, :3, :3], scene.extrinsics[:, :3, 3]
    ext = np.concatenate([R @ Q.T, (scale * t - np.einsum("tij,j->ti", R @ Q.T, u))[..., None]], axis=-1)
    times = np.arange(T)
    return Prediction(
        depth=scale * scene.depth,
        extrinsics=ext,
        intrinsics=scene.intrinsics,
        points=world(np.stack([scene.positions(i, i, dtype=np.float64) for i in range(T)])),
        dense=world(scene.positions_multi(mid, times, dtype=np.float64)),
        from_first=world(scene.positions_multi(0, times, dtype=np.float64)),
        query_dense=mid,
    )


@pytest.fixture(scope="module")
def scene_gt():
    scene = generate_scene(0, 4, 42, 56)
    return scene, scene_ground_truth(scene, 32)


def _mean_gt_displacement(gt: dict, q: int) -> float:
    """mean ‖ΔP_gt(τ)‖ over the moving points seen at frame q and all τ ≠ q."""
    dense = gt["dense"][:, np.isfinite(gt["dense"]).all(axis=(0, 2))]
    dense = dense[:, M.worldtrack_dynamic_mask(dense)]
    others = np.arange(len(dense)) != q
    return float(np.mean(np.linalg.norm(dense[others] - dense[q][None], axis=-1)))


def test_zero_motion_scores_the_mean_gt_displacement_of_the_moving_points(scene_gt):
    scene, gt = scene_gt
    q = scene.num_frames // 2
    expected = _mean_gt_displacement(gt, q)
    assert expected > 0.01  # seed 0 has moving points
    zero = score(baselines.zero_motion(_gt_prediction(scene, 0.7)), gt)["motion_dyn"]
    static = score(baselines.static_scene(scene.num_frames, scene.height, scene.width, q), gt)["motion_dyn"]
    assert zero.protocol == "motion/global-median/dynamic"
    assert zero.epe == expected and static.epe == expected  # ΔP̂ is exactly 0: s * 0 - ΔP
    assert zero.num_tracks == M.worldtrack_dynamic_mask(gt["dense"][:, np.isfinite(gt["dense"]).all(axis=(0, 2))]).sum()
    assert zero.num_points == (scene.num_frames - 1) * zero.num_tracks


@pytest.mark.parametrize("scale", [1.0, 0.37, 2.5])
def test_the_gt_up_to_scale_and_a_rigid_world_change_scores_zero(scene_gt, scale):
    scene, gt = scene_gt
    res = score(_gt_prediction(scene, scale), gt)
    assert res["motion_dyn"].epe == pytest.approx(0.0, abs=1e-6)
    assert res["motion_dyn"].scale == pytest.approx(1.0 / scale, rel=1e-9)
    # the alignment is the dynamic dense score's, reused
    assert res["motion_dyn"].scale == pytest.approx(res["dense_dyn"].alignment["scale"], rel=1e-12)


def test_motion_error_is_measured_in_gt_metres_after_the_scale(scene_gt):
    scene, gt = scene_gt
    q = scene.num_frames // 2
    pred = _gt_prediction(scene, 2.0)
    doubled = copy.copy(pred)
    doubled.dense = pred.dense[q][None] + 2.0 * (pred.dense - pred.dense[q][None])  # twice the GT motion
    r = score(doubled, gt)["motion_dyn"]
    # the scale is fitted on the positions (still ~0.5); the error is then ~ the GT displacement
    assert r.epe == pytest.approx(_mean_gt_displacement(gt, q), rel=0.05)


def test_motion_metric_subsets_and_degenerate_inputs():
    rng = np.random.default_rng(1)
    gt = rng.normal(size=(1, 10, 3)) + [0, 0, 5] + np.zeros((5, 1, 1))
    gt[:, :4] += np.linspace(0, 1, 5)[:, None, None] * [1.0, 0.0, 0.0]  # 4 moving tracks, 1 m in all
    r = M.motion_metrics(gt, gt, query=2)
    assert r.epe == 0.0 and r.num_tracks == 4 and r.num_points == 16
    zero = M.motion_metrics(np.repeat(gt[2:3], 5, axis=0), gt, query=2)
    assert zero.epe == pytest.approx(np.mean([0.5, 0.25, 0.25, 0.5]))
    assert M.motion_metrics(gt, gt, 2, subset="all").num_tracks == 10
    static = np.repeat(gt[2:3], 5, axis=0)
    assert math.isnan(M.motion_metrics(static, static, 2).epe)  # no moving points: NaN, skipped in means
    with pytest.raises(ValueError):
        M.motion_metrics(gt, gt, 5)


def test_aggregate_has_the_motion_key_and_the_other_keys_unchanged(scene_gt):
    scene, gt = scene_gt
    res = score(baselines.zero_motion(_gt_prediction(scene, 1.0)), gt)
    agg = aggregate([res, res])
    assert agg["motion_dyn_epe"] == pytest.approx(res["motion_dyn"].epe)
    assert agg["motion_dyn_protocol"] == "motion/global-median/dynamic"
    assert agg["dense_dyn_epe"] == res["dense_dyn"].epe and agg["dense_dyn_protocol"] == res["dense_dyn"].protocol


def test_markdown_table_motion_column():
    result = json.loads((ROOT / "weights" / "fourrc-tiny" / "eval.json").read_text())
    for agg in result["summary"].values():  # a result written before the metric existed
        agg.pop("motion_dyn_epe", None), agg.pop("motion_dyn_protocol", None)
    old = markdown_table(result)  # its column shows –
    rows = [line for line in old.splitlines() if line.startswith("| fourrc") or line.startswith("| zero")]
    assert "Motion (moving pts)" in old and "Motion EPE↓" in old
    assert all(line.split(" | ")[7] == "–" for line in rows)
    assert "of the `standard` set (seeds 0..19)" in old
    new = copy.deepcopy(result)
    for m, v in (("model", 0.5), ("zero_motion", 0.25), ("static_scene", 0.25)):
        new["summary"][m]["motion_dyn_epe"], new["summary"][m]["motion_dyn_protocol"] = (
            v,
            "motion/global-median/dynamic",
        )
    cells = {line.split(" | ")[0]: line.split(" | ")[7] for line in markdown_table(new).splitlines() if " | " in line}
    # the zero-motion baselines get their value, not "= model"
    assert [v for k, v in cells.items() if k.startswith(("| fourrc", "| zero", "| static"))] == [
        "0.5000",
        "0.2500",
        "0.2500",
    ]


def test_scene_sets_are_named_in_the_settings_and_the_caption():
    assert SCENE_SETS["standard"] == {} and scene_set_name({}) == "standard"
    assert SCENE_SETS["dynamic"] == {"num_objects": 6, "object_scale": 2.0, "object_speed": 2.0}
    assert scene_set_name(scene_set_options("dynamic")) == "dynamic" and scene_set_name({"num_objects": 2}) == "custom"
    with pytest.raises(ValueError):
        scene_set_options("nope")
    settings = EvalSettings(
        seeds=[0, 1], frames=4, resolution=56, tracks=16, methods=("static_scene",), scene_options=SCENE_SETS["dynamic"]
    )
    result = evaluate(None, settings)  # the static scene needs no model
    assert result["settings"]["scenes"] == "dynamic" and result["settings"]["scene_options"] == SCENE_SETS["dynamic"]
    assert math.isfinite(result["summary"]["static_scene"]["motion_dyn_epe"])
    table = markdown_table(result)
    assert "of the `dynamic` set (num_objects=6, object_scale=2.0, object_speed=2.0) (seeds 0..1)" in table


@pytest.mark.parametrize("seed", [0, 1])
def test_the_dynamic_set_moves_a_fifth_of_the_pixels_or_more(seed):
    shares = {}
    for name in ("standard", "dynamic"):
        scene = generate_scene(seed, 8, 84, 112, **scene_set_options(name))
        dense = scene_ground_truth(scene, 8)["dense"]
        seen = np.isfinite(dense).all(axis=(0, 2))
        shares[name] = M.worldtrack_dynamic_mask(dense[:, seen]).sum() / seen.size
    assert shares["dynamic"] > 0.2 and shares["dynamic"] > 2 * shares["standard"]


def test_eval_cli_scenes_flag_selects_the_set(monkeypatch, capsys):
    from types import SimpleNamespace

    from fourrc.cli import main
    from fourrc.model import default as default_mod

    info = SimpleNamespace(
        config=SimpleNamespace(default_resolution=56), path=None, format="fourrc", preset="tiny", hash="x", trained=True
    )
    monkeypatch.setattr(default_mod, "load_default_model", lambda: (None, info))  # the static scene runs no model
    args = ["eval", "--seeds", "0", "--frames", "3", "--tracks", "8", "--methods", "static_scene", "--quiet"]
    assert main([*args, "--scenes", "dynamic", "--json", "-"]) == 0
    settings = json.loads(capsys.readouterr().out)["settings"]
    assert settings["scenes"] == "dynamic" and settings["scene_options"] == SCENE_SETS["dynamic"]
    assert main(args) == 0 and "of the `standard` set" in capsys.readouterr().out
    with pytest.raises(SystemExit):  # argparse refuses an unknown set
        main([*args, "--scenes", "nope"])
    assert "invalid choice: 'nope'" in capsys.readouterr().err
