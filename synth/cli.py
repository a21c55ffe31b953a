"""``fourrc synth``: render one synthetic dynamic scene to a folder (rgb.mp4, scene.npz, meta.json)."""

from __future__ import annotations

import argparse
import time


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--seed", type=int, required=True, help="scene seed (deterministic)")
    parser.add_argument("--frames", type=int, required=True, help="number of frames")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--height", type=int, default=128)
    parser.add_argument("--width", type=int, default=160)
    parser.add_argument("--fps", type=float, default=12.0, help="frame rate of the timestamps and the video")
    parser.add_argument("--objects", type=int, default=None, help="movable objects, 1..6 (default: 3..6 by seed)")
    parser.add_argument("--static-objects", action="store_true", help="no object moves (fully static scene)")
    parser.add_argument("--static-camera", action="store_true", help="the camera keeps its first pose")


def run(args: argparse.Namespace) -> int:
    from fourrc.synth import generate_scene

    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0; got {args.seed}")
    from fourrc.synth.scene import MP4_FPS, MP4_MAX_SIDE

    if not MP4_FPS[0] <= args.fps <= MP4_FPS[1]:  # inf hung OpenCV's writer
        raise ValueError(f"--fps must be in [{MP4_FPS[0]}, {MP4_FPS[1]:g}] (the mp4's range); got {args.fps:g}")
    for name in ("height", "width"):
        value = getattr(args, name)
        if value < 2 or value % 2 or value > MP4_MAX_SIDE:  # the mp4 drops an odd last row/column
            raise ValueError(f"--{name} must be even, in [2, {MP4_MAX_SIDE}] (the mp4 keeps every pixel); got {value}")
    t0 = time.perf_counter()
    scene = generate_scene(
        args.seed,
        args.frames,
        args.height,
        args.width,
        num_objects=args.objects,
        static_objects=args.static_objects,
        static_camera=args.static_camera,
        fps=args.fps,
    )
    out = scene.save(args.out)
    print(
        f"wrote {out} ({scene.num_frames} frames {scene.height}x{scene.width}, "
        f"{scene.num_objects - 2} objects) in {time.perf_counter() - t0:.2f} s"
    )
    return 0
