"""Training throughput (``fourrc.train``): clips per second of full and camera-only steps, at
batch 1 and batch B, measured side by side in one run; or of whole recipes' phases.

    python bench/train_throughput.py [--config configs/tiny.yaml] [--steps 12] [--batch 4] [--device auto]
    python bench/train_throughput.py --phases configs/tiny.yaml configs/4rc-tiny-p1.yaml ... [--steps 6]

``--phases``: each config as it is (its preset, batch size, clip sizes and objective), the ratio
to the first one's clips/s (samples per hour of a recipe against another's).

Every variant trains a copy of the same model on the same steps' clips (the config's data
settings), after one warm-up step; the figures are wall-clock clips/s and their ratios to the
config's own setting (full objective, batch 1).  "camera-only" sets the depth, ray and motion
weights to 0, so ``forward_train`` runs neither the DPT nor the motion head.  On a shared machine,
rerun and compare ratios, not absolute numbers.
"""

from __future__ import annotations

import argparse
import copy
import time

import torch

from fourrc.train.config import TrainConfig
from fourrc.train.data import sample_batch
from fourrc.train.loop import build_model, build_optimizer, resolve_device, train_step

DENSE_AND_MOTION = ("depth", "depth_grad", "ray", "motion", "motion_grad")


def clips_per_second(cfg: TrainConfig, model, steps: int, first_step: int) -> float:
    model = copy.deepcopy(model)
    opt, sched = build_optimizer(model, cfg)
    batches = [
        sample_batch(cfg.data, cfg.augment, cfg.seed, k, cfg.batch_size)
        for k in range(first_step, first_step + steps + 1)
    ]
    train_step(model, opt, sched, cfg, first_step, batches[0])  # warm-up (allocations, kernels)
    if model.encoder.patch_embed.proj.weight.is_cuda:
        torch.cuda.synchronize()
    t0 = time.perf_counter()
    for i, clips in enumerate(batches[1:], 1):
        train_step(model, opt, sched, cfg, first_step + i, clips)
    if model.encoder.patch_embed.proj.weight.is_cuda:
        torch.cuda.synchronize()
    return steps * cfg.batch_size / (time.perf_counter() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="configs/tiny.yaml")
    ap.add_argument("--steps", type=int, default=12, help="timed steps per variant")
    ap.add_argument("--batch", type=int, default=4, help="the larger batch size")
    ap.add_argument("--device", default="auto")
    ap.add_argument("--threads", type=int, default=None, help="torch threads (default: the config's)")
    ap.add_argument("--phases", nargs="+", default=None, metavar="CONFIG", help="compare these configs as they are")
    args = ap.parse_args()
    if args.phases:
        return compare_phases(args)

    base = TrainConfig.load(args.config)
    base.init_from, base.camera_reinit, base.position_signal = None, False, 0.0  # a random model: same cost
    torch.set_num_threads(args.threads or base.threads)
    device = resolve_device(args.device)
    model = build_model(base).to(device)
    print(f"{args.config}: device {device}, {torch.get_num_threads()} thread(s), {args.steps} timed steps per variant")

    rows = []
    for objective in ("full", "camera-only"):
        for batch in (1, args.batch):
            cfg = copy.deepcopy(base)
            cfg.batch_size = batch
            if objective == "camera-only":
                for k in DENSE_AND_MOTION:
                    setattr(cfg.loss, k, 0.0)
            rows.append((objective, batch, clips_per_second(cfg, model, args.steps, first_step=1000)))
    ref = rows[0][2]
    print(f"{'objective':<12} {'batch':>5} {'clips/s':>8} {'x full b1':>9}")
    for objective, batch, cps in rows:
        print(f"{objective:<12} {batch:>5} {cps:8.2f} {cps / ref:9.2f}")


def compare_phases(args) -> None:
    device = resolve_device(args.device)
    rows = []
    for path in args.phases:
        cfg = TrainConfig.load(path)
        cfg.init_from, cfg.camera_reinit, cfg.position_signal = None, False, 0.0  # a random model: same cost
        torch.set_num_threads(args.threads or cfg.threads)
        model = build_model(cfg).to(device)
        rows.append((path, cfg, clips_per_second(cfg, model, args.steps, first_step=1000)))
    ref = rows[0][2]
    print(f"device {device}, {args.steps} timed steps per config (clips rendered beforehand, not timed)")
    print(f"{'config':<32} {'preset':<9} {'batch':>5} {'frames':>7} {'long side':>9} {'clips/s':>8} {'x first':>8}")
    for path, cfg, cps in rows:
        frames, side = "-".join(map(str, cfg.data.frames)), "-".join(map(str, cfg.data.long_side))
        print(f"{path:<32} {cfg.preset:<9} {cfg.batch_size:>5} {frames:>7} {side:>9} {cps:8.2f} {cps / ref:8.2f}")


if __name__ == "__main__":
    main()
