"""Motion pool probe: can a recipe's motion head fit a fixed pool of clips at all?

    python scripts/motion_pool_probe.py [--config configs/4rc-tiny-m1.yaml] [--steps 400] [--batches 4] [--seed 777]

Builds the model as the config's run would start (``init_from``, ``reinit``, ``optim.trainable``),
then trains it on ``--batches`` fixed batches of ``batch_size`` clips (from their own seed stream,
``--seed``), cycling, and every 50 steps prints the plain EPE of ΔP over the moving pixels of the
pool against zero motion's.  It separates two reasons why the held-out motion EPE stays at the
zero-motion line: a ratio that falls well below 1 here says the head can be fitted on these tokens
(the gap is samples and generalisation); a ratio that stays at 1 says the tokens, or the head's
gradient path (``motion_live``), do not carry where a pixel goes.

Measured 2026-12-25 (2 cores, configs/4rc-tiny-m1.yaml: the shipped encoder frozen, a fresh motion
head; 64 clips): ratio 1.02 at step 50, 1.00 at 100, 0.95 at 200, 0.82 at 300, 0.74 at 400 (9 min),
still falling; on the stream of fresh clips the same recipe stayed at 0.99-1.01 on held-out scenes
for 28,800 clips (docs/runs/4rc-tiny).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import torch

from fourrc.train.config import TrainConfig
from fourrc.train.data import sample_batch
from fourrc.train.forward import forward_clips
from fourrc.train.loop import apply_trainable, build_model, build_optimizer, train_step
from fourrc.train.losses import moving_epe, moving_mask
from fourrc.train.targets import build_targets

ROOT = Path(__file__).resolve().parents[1]


@torch.no_grad()
def pool_epe(model, cfg: TrainConfig, pool: list[list]) -> tuple[float, float]:
    """Mean over the pool's clips with moving pixels of (the model's EPE, zero motion's EPE)."""
    model.eval()
    ours, zero = [], []
    for clips in pool:
        outs = forward_clips(model, clips, cfg.data.ref_view_strategy, dense=False, motion=True)
        for clip, out in zip(clips, outs):
            tgt = build_targets(clip, out["reference_view"], out["ray_hw"])
            moving = moving_mask(tgt.motion, tgt.motion_valid)
            if moving.any():
                ours.append(float(moving_epe(out["motion"], tgt.motion, moving, out["targets"])))
                zero.append(float(moving_epe(torch.zeros_like(out["motion"]), tgt.motion, moving, out["targets"])))
    return float(np.mean(ours)), float(np.mean(zero))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=str(ROOT / "configs" / "4rc-tiny-m1.yaml"))
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--batches", type=int, default=4, help="fixed batches in the pool")
    ap.add_argument("--seed", type=int, default=777, help="the pool's seed stream")
    ap.add_argument("--warmup", type=int, default=20, help="lr warm-up steps (the config's is for its run)")
    args = ap.parse_args()
    cfg = TrainConfig.load(args.config)
    cfg.steps, cfg.optim.warmup_steps = args.steps, args.warmup
    torch.set_num_threads(cfg.threads)
    model = build_model(cfg)
    apply_trainable(model, cfg)
    opt, sched = build_optimizer(model, cfg)
    pool = [sample_batch(cfg.data, None, args.seed, k, cfg.batch_size) for k in range(args.batches)]
    t0 = time.perf_counter()
    rec: dict = {}
    for step in range(args.steps + 1):
        if step % 50 == 0 or step == args.steps:
            ours, zero = pool_epe(model, cfg, pool)
            live = f" motion_live {rec['motion_live']:.2f}" if "motion_live" in rec else ""
            print(
                f"step {step} {time.perf_counter() - t0:.0f}s pool EPE {ours:.4f} zero motion {zero:.4f} "
                f"ratio {ours / zero:.3f}{live}",
                flush=True,
            )
        if step < args.steps:
            rec = train_step(model, opt, sched, cfg, step, clips=pool[step % len(pool)])


if __name__ == "__main__":
    main()
