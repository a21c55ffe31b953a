"""``fourrc query ID --source I [--target J] --out f.npz``: one query's arrays into an ``.npz``.

    fourrc query $ID --source 3 --target 10 --out p3_at_10.npz
    fourrc query $ID --source 0 --fields depth,camera,colors --out frame0.npz
    fourrc query $ID --source 0 --scale 0.25 --out frame0_small.npz

The npz holds every field the server answered (``depth``, ``points``, ``motion``, ... as in
``GET /query``; ``fields`` defaults as there) plus ``source``, ``target`` and ``target_time``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .cli_shell import add_connection_arguments, api_errors, connect


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("video_id", metavar="ID")
    parser.add_argument("--source", type=int, required=True, help="source frame index")
    target = parser.add_mutually_exclusive_group()
    target.add_argument("--target", type=int, default=None, help="target frame index (default: the source)")
    target.add_argument("--target-time", type=float, default=None, help="target time, seconds (nearest frame)")
    parser.add_argument("--fields", default=None, help="comma-separated fields (default: as GET /query)")
    parser.add_argument(
        "--scale", type=float, default=None, help="output resolution: 1 (default), 0.5 or 0.25 of the frame"
    )
    parser.add_argument("--out", required=True, help="output .npz")
    add_connection_arguments(parser)


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    if out.suffix != ".npz":  # np.savez would add it: name the file it writes
        out = out.with_name(out.name + ".npz")
    pair = {"source": args.source, "target": args.target, "target_time": args.target_time}
    with api_errors("query"), connect(args) as client:
        (result,) = client.get_video(args.video_id).query([pair], fields=args.fields, scale=args.scale)
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez(out, source=result.source, target=result.target, target_time=result.target_time, **result.fields)
    print(f"{out}: {', '.join(result.fields)} of frame {result.source} at the time of frame {result.target}")
    return 0
