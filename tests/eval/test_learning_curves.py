"""scripts/plot_learning_curves.py: a two-phase run (training logs and held-out evaluations) to a
PNG of the requested size; a run without evaluations plots its losses alone."""

from __future__ import annotations

import json
import math
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "plot_learning_curves.py"
LOSS_KEYS = ("loss", "depth", "depth_grad", "ray", "cam", "motion", "motion_grad")


def _summary(rng, step: int) -> dict:
    decay = 1.0 / (1.0 + step / 100)
    model = {
        "motion_dyn_epe": 0.1 + 0.2 * decay,
        "rpe_trans": 0.2 + 0.1 * decay,
        "rpe_rot": 1.5 + decay,
        "abs_rel": 0.15 + 0.3 * decay,
        "dense_dyn_epe": float("nan"),  # NaNs pass through json as in evaluate()'s records
    }
    zero = {**model, "motion_dyn_epe": 0.25}
    static = {"motion_dyn_epe": 0.25, "rpe_trans": 0.2, "rpe_rot": 1.55, "abs_rel": 0.55}
    return {"model": model, "zero_motion": zero, "static_scene": static}


def _write_run(d: Path, steps: int, seed: int, evals: bool = True) -> None:
    rng = np.random.default_rng(seed)
    d.mkdir(parents=True)
    with open(d / "log.jsonl", "w") as f:
        for i in range(steps):
            rec = {k: float(abs(rng.normal()) + 1.0 / (1 + i)) for k in LOSS_KEYS}
            rec["motion"] = float(rng.normal())  # a confidence-weighted term can be <= 0
            rec.update(step=i + 1, sec=float(rng.uniform(1.0, 3.0)), clips=[{"frames": 4}])
            f.write(json.dumps(rec) + "\n")
        f.write('{"step": 99, "loss": ')  # a torn last line (killed while writing) is skipped
    if evals:
        with open(d / "eval.jsonl", "w") as f:
            for step in range(0, steps + 1, 40):
                for scenes in ("standard", "dynamic"):
                    rec = {
                        "step": step,
                        "clips": step,
                        "train_hours": step * 2.0 / 3600,
                        "scenes": scenes,
                        "summary": _summary(rng, step),
                    }
                    f.write(json.dumps(rec) + "\n")


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True, timeout=300)


def test_two_phases_with_evaluations_make_a_png_of_the_requested_size(tmp_path):
    _write_run(tmp_path / "s1-pos", 120, seed=0)
    _write_run(tmp_path / "s2-mot", 160, seed=1)
    out = tmp_path / "plots" / "curves.png"
    res = _run(str(tmp_path / "s1-pos"), str(tmp_path / "s2-mot"), "--out", str(out), "--size", "1234x876")
    assert res.returncode == 0, res.stderr
    assert out.is_file() and out.stat().st_size > 10_000
    assert _png_size(out) == (1234, 876)
    assert "2 phase(s), 280 steps, 18 evaluations" in res.stdout


def test_phases_are_consecutive_in_cumulative_wall_clock_hours(tmp_path):
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        import plot_learning_curves as plc
    finally:
        sys.path.remove(str(SCRIPT.parent))
    _write_run(tmp_path / "a", 30, seed=2)
    _write_run(tmp_path / "b", 20, seed=3)
    a, b = plc.load_phases([tmp_path / "a", tmp_path / "b"])
    secs = [json.loads(line)["sec"] for line in (tmp_path / "a" / "log.jsonl").read_text().splitlines()[:30]]
    assert b.start_hours == a.end_hours and math.isclose(a.end_hours, sum(secs) / 3600)
    assert b.evals[0]["hours"] == b.start_hours  # its step-0 evaluation sits at the boundary
    assert np.allclose(plc.running_mean(np.array([1.0, 3.0, 5.0, 7.0]), 2), [1.0, 2.0, 4.0, 6.0])


def test_a_run_without_evaluations_plots_its_losses(tmp_path):
    _write_run(tmp_path / "only", 60, seed=4, evals=False)
    out = tmp_path / "losses.png"
    res = _run(str(tmp_path / "only"), "--out", str(out), "--size", "640x480")
    assert res.returncode == 0, res.stderr
    assert _png_size(out) == (640, 480) and "0 evaluations" in res.stdout
    assert _run(str(tmp_path / "missing"), "--out", str(out)).returncode == 2
