"""Cross-view matching probe: how fast can the encoder + camera decoder learn a global image shift?

    python scripts/shift_probe.py [--checkpoint weights/fourrc-tiny | --random] [--samples 6000] [--batch 16] [--lr 3e-4]

Two-frame clips: frame 1 is an 84 x 112 window of a synthetic frame (``fourrc.synth``, held-out
seeds), frame 2 the same frame's window shifted by (dx, dy) pixels, uniform in [-28, 28] (up to two
patches).  The camera decoder's translation x, y of frame 2 is regressed onto (dx, dy) / 28 with L1
(AdamW, the decoder at ``--camera-lr-scale`` of the lr, as the recipe).  Predicting 0 scores 1.0;
the printed loss says how much of the shift the model has learnt after how many samples.

Why: camera pose needs cross-view correspondence, which DA3's global blocks must learn from the
tokens' content and absolute position alone (no RoPE there).  The task is the simplest such
signal, so the sample count it needs is a lower bound for the recipe's camera learning.
Measured 2026-12-15 with this script's prototype (same task and data; CPU, from the shipped
weights): batch 1 at lr 3e-4 learns nothing in 600 samples, at lr 1e-4 reaches 0.77 after 2400;
batch 4 / 16 at lr 3e-4 reach 0.61 after 4400 / 0.53 after 6000 samples and still fall.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from fourrc.model import FourRC, ModelConfig, load_checkpoint
from fourrc.synth import generate_scene
from fourrc.train.data import normalize_images
from fourrc.train.forward import init_for_training

MAX_SHIFT = 28
H, W = 84, 112


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", default="weights/fourrc-tiny")
    ap.add_argument("--random", action="store_true", help="start from the seeded random init instead")
    ap.add_argument("--samples", type=int, default=6000)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--lr", type=float, default=3e-4)
    ap.add_argument("--camera-lr-scale", type=float, default=0.1)
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)

    if args.random:
        torch.manual_seed(0)
        model = FourRC(ModelConfig(preset="tiny", camera_encoder=False))
        init_for_training(model)
    else:
        model, _ = load_checkpoint(args.checkpoint)
    model.train()
    cam = [p for n, p in model.named_parameters() if n.startswith("geometry_head.camera.")]
    rest = [p for n, p in model.named_parameters() if not n.startswith("geometry_head.camera.")]
    opt = torch.optim.AdamW([{"params": rest}, {"params": cam, "lr": args.lr * args.camera_lr_scale}], lr=args.lr, weight_decay=0.0)

    pool = [generate_scene(100_000 + s, 1, H + 2 * MAX_SHIFT, W + 2 * MAX_SHIFT).rgb[0] for s in range(64)]
    pool = [torch.from_numpy(p).permute(2, 0, 1).float() / 255.0 for p in pool]
    rng = np.random.default_rng(0)
    times = torch.tensor([[0.0, 1 / 12]]).expand(args.batch, 2)
    losses, t0 = [], time.perf_counter()
    steps = max(1, args.samples // args.batch)
    every = max(1, 400 // args.batch)
    for step in range(1, steps + 1):
        clips, target = [], []
        for _ in range(args.batch):
            img = pool[rng.integers(len(pool))]
            dx, dy = rng.integers(-MAX_SHIFT, MAX_SHIFT + 1, size=2)
            a = img[:, MAX_SHIFT : MAX_SHIFT + H, MAX_SHIFT : MAX_SHIFT + W]
            b = img[:, MAX_SHIFT + dy : MAX_SHIFT + dy + H, MAX_SHIFT + dx : MAX_SHIFT + dx + W]
            clips.append(normalize_images(torch.stack([a, b])))
            target.append([dx / MAX_SHIFT, dy / MAX_SHIFT])
        enc = model.encoder(torch.stack(clips), times, None)
        pose = model.geometry_head.camera(enc.camera_token[:, 1])
        loss = (pose[:, :2] - torch.tensor(target)).abs().sum(-1).mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        losses.append(loss.item())
        if step % every == 0 or step == steps:
            print(f"samples {step * args.batch:6d} | L1 {np.mean(losses[-every:]):.3f} (predicting 0: 1.0) | {time.perf_counter() - t0:.0f} s", flush=True)


if __name__ == "__main__":
    main()
