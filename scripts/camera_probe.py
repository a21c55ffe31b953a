"""Camera probe: has a checkpoint learnt ego-motion?  More sensitive than ATE / RPE at 12 fps.

    python scripts/camera_probe.py CHECKPOINT [--seeds 500-515] [--strides 1 3 5] [--frames 8] [--camera-speed 1]

CHECKPOINT is a model directory (ours) or a run's ``checkpoint.pt``.  On validation scenes (seeds
below 10^6, never trained on; 500-515 are not in the model card's evaluation 0-19), 8 frames
(``--frames``) of 84 x 112 at 12 / stride fps (camera rates x ``--camera-speed``), against the GT
in the model's reference frame (``fourrc.train.targets``):

- camera loss (``fourrc.train.losses.camera_loss``, the recipe's part weights 20 / 5 / 1) of the
  model and of the identity camera given the model's FoV: a ratio ~1 means no ego-motion;
- the mean cosine between predicted and GT steps of the camera centre (0 = unrelated);
- the mean rotation from the reference view, predicted vs GT (degrees).

Measured 2026-12-15: the shipped weights (stage 4) give ratio 0.994, cosine 0.035, rotation
0.12° vs 3-17°; with ``--frames 4 --camera-speed 3.5 --seeds 500-511`` ratio 0.994, cosine 0.070,
rotation 0.10° vs 6-27°.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from fourrc.eval.evaluate import parse_seeds
from fourrc.model import FourRC, load_checkpoint
from fourrc.model.preprocess import normalize
from fourrc.synth import generate_scene
from fourrc.train.config import TrainConfig
from fourrc.train.data import Clip
from fourrc.train.loop import model_config
from fourrc.train.losses import camera_loss
from fourrc.train.targets import build_targets

PARTS = (20.0, 5.0, 1.0)
IDENTITY = torch.tensor([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])


def load(path: str) -> FourRC:
    if path.endswith(".pt"):
        state = torch.load(path, map_location="cpu", weights_only=False)
        model = FourRC(model_config(TrainConfig.from_dict(state["config"])))  # as export_run builds it
        model.load_state_dict(state["model"])
        return model.eval()
    return load_checkpoint(path)[0].eval()


def rotation_deg(quat: np.ndarray) -> np.ndarray:
    """(S, 4) xyzw -> (S,) rotation angle in degrees."""
    q = quat / np.linalg.norm(quat, axis=1, keepdims=True)
    return 2 * np.degrees(np.arccos(np.clip(np.abs(q[:, 3]), 0, 1)))


def probe_scene(
    model, seed: int, stride: int, frames: int = 8, size=(84, 112), camera_speed: float = 1.0
) -> tuple[float, float, float, float, float]:
    H, W = size
    sc = generate_scene(seed, frames, H, W, fps=12.0 / stride, camera_speed=camera_speed)
    depth = np.where(sc.object_id >= 0, sc.depth, 0).astype(np.float32)
    clip = Clip(
        torch.from_numpy(normalize(sc.rgb)),
        torch.from_numpy(sc.times.astype(np.float64)),
        torch.from_numpy(depth),
        torch.from_numpy(sc.extrinsics.astype(np.float64)),
        torch.from_numpy(sc.intrinsics.astype(np.float64)),
        0,
        torch.zeros(frames, H, W, 3, dtype=torch.float64),
        {},
    )
    with torch.no_grad():
        enc = model.encoder(clip.images[None], clip.timestamps[None], None)
        pred = model.geometry_head.camera(enc.camera_token[0])
    gt = build_targets(clip, int(enc.reference_view[0]), (8 * (H // 14), 8 * (W // 14))).pose_enc
    ident = torch.cat([IDENTITY.expand(frames, 7), pred[:, 7:]], dim=1)
    dp, dg = np.diff(pred[:, :3].numpy(), axis=0), np.diff(gt[:, :3].numpy(), axis=0)
    cos = np.mean(np.sum(dp * dg, 1) / (np.linalg.norm(dp, axis=1) * np.linalg.norm(dg, axis=1) + 1e-9))
    return (
        float(camera_loss(pred, gt, PARTS)),
        float(camera_loss(ident, gt, PARTS)),
        float(cos),
        float(rotation_deg(pred[:, 3:7].numpy()).mean()),
        float(rotation_deg(gt[:, 3:7].numpy()).mean()),
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("--seeds", default="500-515")
    ap.add_argument("--strides", type=int, nargs="+", default=[1, 3, 5])
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--camera-speed", type=float, default=1.0, help="multiplier of the camera's angular rates (synth)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    model = load(args.checkpoint)
    rows = []
    seeds = parse_seeds(args.seeds)
    for stride in args.strides:
        r = np.array([probe_scene(model, s, stride, args.frames, camera_speed=args.camera_speed) for s in seeds])
        rows.append(r)
        m = r.mean(0)
        print(
            f"stride {stride}: camera loss model {m[0]:.3f} identity {m[1]:.3f} | step cos {m[2]:.3f} | rotation pred {m[3]:.2f}° gt {m[4]:.2f}°"
        )
    m = np.concatenate(rows).mean(0)
    print(f"all: camera loss ratio model / identity {m[0] / m[1]:.3f} | step cos {m[2]:.3f}")


if __name__ == "__main__":
    main()
