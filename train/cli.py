"""``fourrc train --config FILE [--resume] [--steps N] [--name NAME] [--device D] [--workers N] [--time-limit S] [--export DIR]``.

Trains the model described by a YAML config (``configs/tiny.yaml``; keys: ``fourrc.train.config``)
on on-the-fly synthetic clips, writing ``runs/<name>/`` (see ``fourrc.train.loop``).  ``--resume``
continues from ``runs/<name>/checkpoint.pt`` (also on another ``--device`` / ``--workers``).
``--time-limit S`` stops after S seconds of training as if interrupted (checkpoint and ``final/``
at the step reached; ``--resume`` goes on).
``--export DIR`` writes the run's latest checkpoint as a shippable model directory (fp16
``model.safetensors`` + ``config.json``, with the training config and a log summary beside it)
without training.
"""

from __future__ import annotations

import argparse
import json


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--config", required=True, help="training config (YAML)")
    parser.add_argument("--resume", action="store_true", help="continue runs/<name>/checkpoint.pt")
    parser.add_argument("--name", default=None, help="override the run name (the run directory)")
    parser.add_argument(
        "--run-dir", default=None, help="override the parent directory of runs (default: the config's, 'runs')"
    )
    parser.add_argument("--steps", type=int, default=None, help="override the total number of steps")
    parser.add_argument("--device", default=None, help="override the device: auto (CUDA when available), cpu, cuda[:N]")
    parser.add_argument("--workers", type=int, default=None, help="override the number of data-loader worker processes")
    parser.add_argument(
        "--time-limit",
        type=float,
        default=None,
        metavar="SECONDS",
        help="stop after this many seconds, checkpointed and exported at the step reached (--resume continues)",
    )
    parser.add_argument(
        "--export", metavar="DIR", default=None, help="export the run's latest checkpoint to DIR (fp16) and exit"
    )
    parser.add_argument("--fp32", action="store_true", help="with --export: store fp32 weights instead of fp16")


def run(args: argparse.Namespace) -> int:
    import torch

    from .config import TrainConfig
    from .loop import export_run, train

    cfg = TrainConfig.load(args.config)
    if args.name:
        cfg.name = args.name
    if args.run_dir:
        cfg.run_dir = args.run_dir
    if args.steps is not None:
        cfg.steps = args.steps
    if args.device is not None:
        cfg.device = args.device
    if args.workers is not None:
        cfg.workers = args.workers
    if args.export:
        out = export_run(cfg, args.export, dtype=torch.float32 if args.fp32 else torch.float16)
        print(f"exported {cfg.directory} -> {out}")
        return 0
    summary = train(cfg, resume=args.resume, time_limit=args.time_limit)
    print(json.dumps(summary, indent=2))
    return 0
