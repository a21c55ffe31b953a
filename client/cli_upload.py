"""``fourrc upload FILE [--wait]``: upload a video, print its id, optionally wait for the encode.

    fourrc upload tests/data/bikes.mp4 --wait --max-frames 16
    ID=$(fourrc upload clip.mp4)          # the id alone on stdout; progress goes to stderr

The upload and (with ``--wait``) the encode show a progress bar on stderr, driven by the server's
event stream.  Exit status: 0 once uploaded (with ``--wait``: once ready), 1 when the server
refuses the video or its encode fails (the server's message is printed), 2 for a bad argument.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .cli_shell import ProgressBar, add_connection_arguments, api_errors, connect


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", help="the video file")
    parser.add_argument("--wait", action="store_true", help="wait until it is encoded (exit 1 if it fails)")
    parser.add_argument("--timeout", type=float, default=None, help="with --wait: give up after this many seconds")
    parser.add_argument("--max-frames", type=int, default=None, help="frames to sample (default: the server's)")
    parser.add_argument("--stride", type=int, default=None, help="keep every stride-th frame instead")
    parser.add_argument("--fps", type=float, default=None, help="sample at this rate, by real timestamps")
    parser.add_argument("--start", type=float, default=None, help="first second to sample")
    parser.add_argument("--end", type=float, default=None, help="last second to sample")
    parser.add_argument("--resolution", type=int, default=None, help="long side of the processed frames (px)")
    add_connection_arguments(parser)


def run(args: argparse.Namespace) -> int:
    path = Path(args.file)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    bar = ProgressBar()
    with api_errors("upload"), connect(args) as client:
        video = client.upload(
            path,
            max_frames=args.max_frames,
            stride=args.stride,
            fps=args.fps,
            start=args.start,
            end=args.end,
            resolution=args.resolution,
            on_progress=lambda sent, total: bar.show(sent / total if total else 0.0, "uploading"),
        )
        print(video.id, flush=True)
        if args.wait:
            bar.show(video.progress, video.stage)
            try:
                video.wait(timeout=args.timeout, on_progress=lambda v: bar.show(v.progress, v.stage))
            finally:
                bar.done()
            print(
                f"{video.id}: ready, {video.frame_count} frames of {video.image_size[1]}x{video.image_size[0]}",
                file=bar.stream,
            )
        else:
            bar.done()
    return 0
