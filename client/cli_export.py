"""``fourrc export ID --format F --out PATH``: a video in another tool's format, from the SDK.

    fourrc export $ID --format glb --out scene.glb            # coloured points + camera frustums
    fourrc export $ID --format ply --target 0 --out at0.ply   # every frame's points at frame 0's time
    fourrc export $ID --format colmap --out colmap/           # a folder: cameras/images/points3D.txt
    fourrc export $ID --format rrd --out scene.rrd            # Rerun: `rerun scene.rrd`

The formats are those of ``Video.export`` (``glb`` needs ``fourrc[export]``, ``rrd``
``fourrc[rerun]``).  Exit status: 0 once written, 1 when the server refuses (its message is
printed), 2 for a bad argument or a missing optional library (one line, no traceback).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .cli_shell import add_connection_arguments, api_errors, connect
from .exports import FORMATS, check_export


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("video_id", metavar="ID")
    parser.add_argument("--format", default="glb", choices=FORMATS, help="output format (default glb)")
    parser.add_argument("--out", required=True, help="output file (glb, ply, rrd) or folder (colmap, nerfstudio)")
    parser.add_argument(
        "--target", type=int, default=None, help="every frame's points at this frame's time (default: each its own)"
    )
    parser.add_argument("--stride", type=int, default=1, help="keep every stride-th pixel of each point map")
    parser.add_argument("--min-confidence", type=float, default=None, help="drop points of lower confidence")
    add_connection_arguments(parser)


def run(args: argparse.Namespace) -> int:
    if args.stride < 1:
        raise ValueError("--stride must be >= 1")
    try:
        check_export(args.format, args.target)  # a missing extra or a bad combination: before any request
    except ImportError as exc:
        raise ValueError(str(exc)) from None
    out = Path(args.out)
    with api_errors("export"), connect(args) as client:
        path = client.get_video(args.video_id).export(
            str(out), args.format, target=args.target, stride=args.stride, min_confidence=args.min_confidence
        )
    print(path)
    return 0
