"""``fourrc eval [--checkpoint DIR] [--seeds 0-19] [--scenes SET] [--frames N] [--resolution R] [--json FILE]``.

Evaluates a checkpoint (default: the default model, ``fourrc.model.load_default_model``) and the
learning-free baselines (``fourrc.eval.baselines``) on held-out synthetic scenes of one set
(``--scenes``: ``standard``, generate_scene's defaults, or ``dynamic``, six objects twice as large
and fast, ~40 % moving pixels: ``fourrc.eval.evaluate.SCENE_SETS``) and prints a markdown table;
``--json FILE`` also writes every number (summary and per scene; ``-`` = stdout
instead of the table).  Protocols and aggregation: ``fourrc.eval.evaluate``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from .evaluate import SCENE_SETS

    parser.add_argument("--checkpoint", default=None, help="checkpoint directory (default: the default model)")
    parser.add_argument(
        "--seeds", default="0-19", help="held-out scene seeds, e.g. 0-19 or 0,5,7-9 (must be < 1000000)"
    )
    sets = "; ".join(
        f"{name}: {', '.join(f'{k}={v}' for k, v in opts.items()) or 'the generate_scene defaults'}"
        for name, opts in SCENE_SETS.items()
    )
    parser.add_argument(
        "--scenes",
        default="standard",
        choices=list(SCENE_SETS),
        help=f"held-out scene set, the same seeds with other generate_scene options ({sets}; default standard)",
    )
    parser.add_argument(
        "--frames",
        type=int,
        default=8,
        help="frames per scene (consecutive, 12 fps; default 8, the longest training clip)",
    )
    parser.add_argument(
        "--resolution",
        type=int,
        default=None,
        help="long side (default: the checkpoint's default_resolution, else 112)",
    )
    parser.add_argument("--tracks", type=int, default=256, help="sparse query tracks from frame 0")
    parser.add_argument("--ransac-seed", type=int, default=0, help="seed of the Sim(3) RANSAC")
    parser.add_argument(
        "--methods",
        default=",".join(("model", "zero_motion", "static_scene")),
        help="comma-separated subset of: model, zero_motion, static_scene",
    )
    parser.add_argument(
        "--json", dest="json_path", default=None, help="write all results as JSON to this file ('-': stdout)"
    )
    parser.add_argument("--threads", type=int, default=None, help="torch threads")
    parser.add_argument("--quiet", action="store_true", help="no per-scene progress on stderr")


def display_path(path: str | None) -> str | None:
    """``path`` relative to the working directory when it lies below it (results that get
    committed, like the model card's table, must not name this machine's folders), else as is."""
    if not path:
        return path
    p = Path(path).resolve()
    try:
        return p.relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(p)


def run(args: argparse.Namespace) -> int:
    import torch

    from fourrc.model import load_checkpoint
    from fourrc.model.default import load_default_model

    from .evaluate import METHODS, EvalSettings, evaluate, markdown_table, parse_seeds, scene_set_options

    methods = tuple(m.strip() for m in args.methods.split(",") if m.strip())
    unknown = set(methods) - set(METHODS)
    if unknown or not methods:
        raise ValueError(f"unknown or no methods {sorted(unknown)}; choose from {', '.join(METHODS)}")
    if args.threads is not None and args.threads < 1:
        raise ValueError("--threads must be >= 1")
    if args.json_path and args.json_path != "-" and not Path(args.json_path).resolve().parent.is_dir():
        raise ValueError(f"--json {args.json_path}: its folder does not exist")  # refused before the run
    if args.threads:
        torch.set_num_threads(args.threads)
    seeds = parse_seeds(args.seeds)  # a ValueError: fourrc's CLI prints it as one line
    if args.frames < 2:
        raise ValueError("--frames must be >= 2")
    model, info = load_checkpoint(args.checkpoint) if args.checkpoint else load_default_model()
    resolution = args.resolution or info.config.default_resolution or 112
    settings = EvalSettings(
        seeds=seeds,
        frames=args.frames,
        resolution=resolution,
        tracks=args.tracks,
        ransac_seed=args.ransac_seed,
        methods=methods,
        scene_options=scene_set_options(getattr(args, "scenes", "standard")),
    )

    tty = sys.stderr.isatty()

    def progress(i: int, n: int, sec: float) -> None:
        if not args.quiet:
            end = "" if tty and i < n else "\n"
            print(f"{chr(13) if tty else ''}scene {i}/{n} ({sec:.0f} s)", end=end, file=sys.stderr, flush=True)

    result = evaluate(model, settings, progress)
    result["checkpoint"] = {
        "path": display_path(info.path),
        "format": info.format,
        "preset": info.preset,
        "hash": info.hash,
        "trained": info.trained,
    }
    if args.json_path == "-":
        json.dump(result, sys.stdout, indent=1)
        print()
        return 0
    print(markdown_table(result))
    if args.json_path:
        with open(args.json_path, "w") as f:
            json.dump(result, f, indent=1)
    return 0
