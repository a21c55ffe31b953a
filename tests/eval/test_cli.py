"""``fourrc eval`` end to end on two tiny held-out scenes with a random-init tiny model."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fourrc.cli import main
from fourrc.eval import baselines
from fourrc.eval import metrics as M
from fourrc.eval.evaluate import COLUMNS, METHOD_LABELS, parse_seeds
from fourrc.model import save_checkpoint
from fourrc.model.default import random_model


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    model, _ = random_model("tiny", seed=3)
    d = tmp_path_factory.mktemp("ckpt") / "tiny-random"
    save_checkpoint(model, d)
    return d


def test_eval_prints_every_metric_family_and_every_baseline(checkpoint, tmp_path, capsys):
    out_json = tmp_path / "eval.json"
    rc = main(
        [
            "eval",
            "--checkpoint",
            str(checkpoint),
            "--seeds",
            "0-1",
            "--frames",
            "4",
            "--resolution",
            "56",
            "--tracks",
            "64",
            "--json",
            str(out_json),
            "--quiet",
        ]
    )
    assert rc == 0
    table = capsys.readouterr().out
    for label in METHOD_LABELS.values():
        assert label in table
    for _, col, _ in COLUMNS.values():
        assert col in table
    for protocol in (
        "worldtrack/sim3-ransac(seed=0)",
        "worldtrack/global-median",
        "cut3r/scale",
        "cut3r-evo/sim3-umeyama",
    ):
        assert protocol in table
    rows = [
        line for line in table.splitlines() if line.startswith("| ") and any(v in line for v in METHOD_LABELS.values())
    ]
    assert len(rows) == 3 and all(line.count("|") == len(COLUMNS) + 2 for line in rows)

    result = json.loads(out_json.read_text())
    assert result["settings"]["seeds"] == [0, 1] and result["settings"]["image_size"] == [42, 56]
    assert set(result["summary"]) == {"model", "zero_motion", "static_scene"}
    for method, agg in result["summary"].items():
        for key in COLUMNS:
            if key.startswith("dense_dyn"):
                continue  # NaN if no scene has moving points
            assert math.isfinite(agg[key]), (method, key)
        assert agg["num_scenes"] == 2
    assert len(result["scenes"]) == 2 and result["checkpoint"]["trained"] is True
    # the zero-motion baseline shares the model's geometry: depth and camera numbers equal
    for key in ("abs_rel", "delta_1_25", "ate", "rpe_trans", "rpe_rot"):
        assert result["summary"]["zero_motion"][key] == result["summary"]["model"][key]


def test_checkpoint_paths_below_the_working_directory_are_shown_relative(tmp_path, monkeypatch):
    from fourrc.eval.cli import display_path

    (tmp_path / "weights" / "m").mkdir(parents=True)
    monkeypatch.chdir(tmp_path)
    assert display_path(str(tmp_path / "weights" / "m")) == "weights/m"
    assert display_path("/elsewhere/m") == "/elsewhere/m" and display_path(None) is None


def test_eval_refuses_training_seeds(checkpoint, capsys):
    assert main(["eval", "--checkpoint", str(checkpoint), "--seeds", "999999-1000000"]) == 2
    assert "1000000" in capsys.readouterr().err
    assert parse_seeds("3,0-2,2") == [0, 1, 2, 3]


def test_static_identity_camera_is_scored_with_its_best_alignment():
    rng = np.random.default_rng(0)
    T = 6
    ref = np.broadcast_to(np.eye(4)[:3], (T, 3, 4)).copy()
    ref[:, :3, 3] = rng.normal(size=(T, 3))  # w2c translations; rotations identity
    est = np.broadcast_to(np.eye(4)[:3], (T, 3, 4)).copy()
    assert baselines.is_constant_trajectory(est) and not baselines.is_constant_trajectory(ref)
    with pytest.raises(ValueError):
        M.pose_metrics_w2c(est, ref)  # Umeyama is undefined for one centre (as evo)
    r = baselines.pose_metrics_constant(est, ref)
    centres = M.c2w_from_w2c(ref)[:, :3, 3]
    assert r.ate == pytest.approx(float(np.sqrt(np.mean(np.sum((centres - centres.mean(0)) ** 2, axis=1)))))
    steps = np.linalg.norm(np.diff(centres, axis=0), axis=1)
    assert r.rpe_trans == pytest.approx(float(np.sqrt(np.mean(steps**2)))) and r.rpe_rot == pytest.approx(0.0, abs=1e-9)
    # any actual Sim(3)-aligned trajectory that is not constant cannot do worse than it on ATE
    # when it is the GT itself
    assert M.pose_metrics_w2c(ref, ref).ate < 1e-9
