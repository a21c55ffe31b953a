"""scripts/device_train.py: the one-call GPU training script runs where fourrc is not installed
(a namespace of links on sys.path), stops at its time limit and brings the model back in parts
small enough for the device tool (at most 16 MiB per file) that rejoin to the run's weights."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import torch

from fourrc.model import load_checkpoint
from fourrc.train.config import TrainConfig

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "device_train.py"


def test_device_train_brings_back_the_model_in_parts_that_rejoin_exactly(tmp_path):
    cfg = TrainConfig.load(ROOT / "configs" / "smoke.yaml")
    cfg.name, cfg.steps = "dev", 3
    cfg.data.frames, cfg.data.long_side, cfg.data.min_short_side = [2, 2], [28, 28], 28
    config = tmp_path / "dev.yaml"
    config.write_text(cfg.to_yaml())
    out, runs = tmp_path / "out", tmp_path / "runs"
    res = subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            "--config",
            str(config),
            "--seconds",
            "0",
            "--out",
            str(out),
            "--device",
            "cpu",
            "--workers",
            "0",
            "--run-dir",
            str(runs),
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    # imported from the link folder, not from an installed package
    assert "fourrc from " in res.stdout and "fourrc-device-" in res.stdout.split("fourrc from ", 1)[1].splitlines()[0]
    assert "time limit of 0 s reached after step 1 of 3" in res.stdout
    parts = sorted(out.glob("model.safetensors.part-*"))
    assert len(parts) >= 2 and all(p.stat().st_size <= 15 * 2**20 for p in parts)
    assert {"config.json", "train_config.yaml", "train_summary.json", "log.jsonl"} <= {p.name for p in out.iterdir()}
    assert not (out / "model.safetensors").exists()

    joined = subprocess.run(
        [sys.executable, str(SCRIPT), "--join", str(out)], capture_output=True, text=True, timeout=60
    )
    assert joined.returncode == 0, joined.stderr
    assert not list(out.glob("model.safetensors.part-*"))
    back, _ = load_checkpoint(out)
    run, _ = load_checkpoint(runs / "dev" / "final")
    a, b = back.state_dict(), run.state_dict()
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_fitted_steps_times_a_throw_away_run_and_leaves_the_config_alone(tmp_path):
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        import device_train
    finally:
        sys.path.remove(str(SCRIPT.parent))
    cfg = TrainConfig.load(ROOT / "configs" / "smoke.yaml")
    cfg.run_dir, cfg.name, cfg.steps = str(tmp_path), "fit", 500
    cfg.data.frames, cfg.data.long_side, cfg.data.min_short_side = [2, 2], [28, 28], 28
    before = cfg.to_dict()
    steps, per_step = device_train.fitted_steps(cfg, 1000.0, 4)
    assert per_step > 0 and steps == int(1000.0 / per_step)
    assert cfg.to_dict() == before and not cfg.directory.exists()
    assert (tmp_path / "fit-fit" / "log.jsonl").read_text().count("\n") == 4
