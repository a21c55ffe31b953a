"""Numerical parity of fourrc with the official 4RC code (github.com/Luo-Yihang/4RC, class ``Arc``).

    .venv/bin/python scripts/compare_4rc.py --reference DIR [--python PY] [--presets small giant]

``--reference DIR`` is a folder with the official model code and a harness that builds it
(``reference_4rc.py``: ``Arc`` with seeded random weights; ``--save-checkpoint`` writes them in the
hub layout, ``model.safetensors`` + ``config.json``; ``--out`` the official outputs).  ``--python``
is the interpreter of its virtualenv (default ``$FOURRC_4RC_REFERENCE_PYTHON``, else ``python3``).
The official code only runs in that subprocess; fourrc never imports it.

For each case (preset, views, size, source frame) the script

1. runs the official forward in the reference venv on seeded 8-bit images and saves its weights;
2. loads those weights with ``fourrc.model.load_checkpoint`` (the released layout is recognised)
   and runs ``FourRC.forward`` (encode once; geometry of every frame; motion of the source frame
   to every other frame's time) on the same pixels;
3. prints the max relative difference (max |a − b| / max |b|) of every output.

**World frame.**  The official outputs are in the world of its first view's *decoded* camera
(``pose_enc`` of view 0, generally not the identity); fourrc answers in frame 0's camera (the
paper's world).  The official outputs are mapped into frame 0's camera with view 0's official
world-to-camera E_0 = [R_0 | t_0]: points X' = R_0 X + t_0, motion ΔP' = R_0 ΔP, extrinsics
E_k' = E_k E_0⁻¹ (fourrc's ``world_frame``).  Depth, intrinsics and confidences do not move.

**Motion at τ = t_i** is zero in fourrc by definition (P_i(t_i) is the base point map, paper
§3.1); the official code runs its head there too.  Motion is compared on every target τ ≠ t_i.

Exit status 1 when a difference exceeds ``--tol`` (1e-4).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

FIELDS = ("depth", "depth_conf", "rays", "ray_conf", "intrinsics", "extrinsics", "points", "motion", "motion_conf")

# name: (preset, views, H, W, source frame)
CASES = {
    "small-2v": ("small", 2, 126, 168, 0),
    "small-4v": ("small", 4, 112, 154, 2),
    "giant-2v": ("giant", 2, 70, 98, 1),
    "giant-4v": ("giant", 4, 84, 112, 3),
}


def reference_python(arg: str | None) -> str:
    return arg or os.environ.get("FOURRC_4RC_REFERENCE_PYTHON") or "python3"


def seeded_images(views: int, height: int, width: int, seed: int) -> np.ndarray:
    """(S, 3, H, W) float32 in [0, 1], quantised to 8 bits (what a video frame can hold): smooth
    colour ramps plus noise, so that depth and motion vary over the image."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:height, 0:width] / max(height, width)
    imgs = []
    for s in range(views):
        base = np.stack([np.sin(3 * x + s * 0.3), np.cos(4 * y - s * 0.2), np.sin(2 * (x + y) + s * 0.1)])
        imgs.append(0.5 + 0.3 * base + 0.15 * rng.standard_normal((3, height, width)))
    return (np.round(np.clip(np.stack(imgs), 0, 1) * 255) / 255).astype(np.float32)


def run_reference(
    reference: Path, python: str, preset: str, images: np.ndarray, query: int, seed: int, workdir: Path
) -> tuple[Path, dict[str, np.ndarray]]:
    """The official forward on ``images`` -> (checkpoint dir, outputs)."""
    workdir.mkdir(parents=True, exist_ok=True)
    inputs, out, ckpt = workdir / "images.npz", workdir / "reference.npz", workdir / "checkpoint"
    np.savez(inputs, images=images)
    cmd = [
        python,
        str(reference / "reference_4rc.py"),
        "--preset",
        preset,
        "--seed",
        str(seed),
        "--query",
        str(query),
        "--images",
        str(inputs),
        "--save-checkpoint",
        str(ckpt),
        "--out",
        str(out),
    ]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode:
        raise RuntimeError(f"reference run failed ({' '.join(cmd)}):\n{done.stdout[-2000:]}\n{done.stderr[-4000:]}")
    with np.load(out) as z:
        return ckpt, {k: z[k] for k in z.files}


def official_in_frame0(ref: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The official outputs in fourrc's names, re-expressed in frame 0's camera (module docstring)."""
    from fourrc.model import world_frame

    w2c = np.linalg.inv(ref["extrinsics_c2w"].astype(np.float64))[:, :3]  # (S, 3, 4), official world
    first = w2c[0]
    out = {
        "depth": ref["depth"],
        "depth_conf": ref["depth_conf"],
        "ray_conf": ref["ray_conf"],
        "intrinsics": ref["intrinsics"],
        "motion_conf": ref["conf_track"],
        "extrinsics": world_frame.rebase_extrinsics(w2c, first),
        "points": world_frame.rebase_points(ref["points_world"].astype(np.float64), first),
        "rays": world_frame.rebase_rays(ref["ray"].astype(np.float64), first),
        "motion": world_frame.rebase_vectors(ref["track"].astype(np.float64), first),
    }
    return out


def run_fourrc(checkpoint: Path, images: np.ndarray, query: int) -> dict[str, np.ndarray]:
    import torch

    from fourrc.model import load_checkpoint

    model, info = load_checkpoint(checkpoint)
    if info.format != "4rc":
        raise RuntimeError(f"{checkpoint} loaded as {info.format!r}, not as the released layout")
    S = images.shape[0]
    out = model(torch.from_numpy(images), torch.arange(S, dtype=torch.float64), motion_source=query)
    return {k: v.detach().double().numpy() for k, v in out.items() if k in FIELDS}


def max_rel(a: np.ndarray, b: np.ndarray) -> float:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-12))


def compare(
    reference: Path,
    python: str,
    preset: str,
    views: int,
    height: int,
    width: int,
    query: int,
    seed: int = 0,
    workdir: Path | None = None,
) -> dict[str, float]:
    """Max relative differences per field for one case (see the module docstring)."""
    images = seeded_images(views, height, width, seed)
    with tempfile.TemporaryDirectory(prefix="fourrc-4rc-") as tmp:
        ckpt, ref = run_reference(reference, python, preset, images, query, seed, Path(workdir or tmp))
        ours = run_fourrc(ckpt, images, query)
    theirs = official_in_frame0(ref)
    moving = np.arange(views) != query  # τ ≠ t_i (module docstring)
    diffs = {}
    for k in FIELDS:
        a, b = ours[k], theirs[k]
        if k in ("motion", "motion_conf"):
            a, b = a[moving], b[moving]
        diffs[k] = max_rel(a, b)
    return diffs


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reference", required=True, type=Path, help="folder with the official code and reference_4rc.py")
    ap.add_argument("--python", help="the reference venv's python (default $FOURRC_4RC_REFERENCE_PYTHON)")
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=sorted(CASES))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--json", type=Path, help="also write the differences here")
    a = ap.parse_args(argv)
    python = reference_python(a.python)
    results, worst = {}, 0.0
    print(f"{'case':10s} {'preset':6s} {'S':>2s} {'HxW':>8s} {'src':>3s}  " + " ".join(f"{k:>11s}" for k in FIELDS))
    for name in a.cases:
        preset, views, H, W, q = CASES[name]
        d = compare(a.reference, python, preset, views, H, W, q, a.seed)
        results[name] = d
        worst = max(worst, *d.values())
        print(
            f"{name:10s} {preset:6s} {views:2d} {f'{H}x{W}':>8s} {q:3d}  " + " ".join(f"{d[k]:11.2e}" for k in FIELDS)
        )
    print(f"worst max relative difference {worst:.2e} (tolerance {a.tol:.0e})")
    if a.json:
        a.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0 if worst <= a.tol else 1


if __name__ == "__main__":
    sys.exit(main())
